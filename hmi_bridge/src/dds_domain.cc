#include "liftsim/hmi_bridge/dds_domain.h"

#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace liftsim::hmi_bridge {

namespace detail {

struct SharedDomain {
  dds_entity_t domain;
  std::uint32_t id;
};

}  // namespace detail

namespace {

using detail::SharedDomain;

// The domains hmi_bridge created in this process. An entry whose weak_ptr has expired is being
// deleted by its last owner, which erases it and notifies `deleted` when done.
struct DomainRegistry {
  struct Entry {
    std::weak_ptr<SharedDomain> domain;
    std::string config;
  };
  std::mutex mutex;
  std::condition_variable deleted;
  std::map<std::uint32_t, Entry> entries;
};

DomainRegistry& Registry() {
  // Never destroyed: participants in static objects may outlive a function-local static.
  static DomainRegistry* registry = new DomainRegistry;
  return *registry;
}

void DeleteSharedDomain(SharedDomain* domain) {
  DomainRegistry& registry = Registry();
  {
    std::lock_guard lock(registry.mutex);
    dds_delete(domain->domain);
    registry.entries.erase(domain->id);
  }
  registry.deleted.notify_all();
  delete domain;
}

std::shared_ptr<SharedDomain> AcquireDomain(std::uint32_t id, const std::string& config) {
  DomainRegistry& registry = Registry();
  std::shared_ptr<SharedDomain> existing;
  {
    std::unique_lock lock(registry.mutex);
    for (;;) {
      auto it = registry.entries.find(id);
      if (it == registry.entries.end()) break;
      existing = it->second.domain.lock();
      if (existing) {
        if (it->second.config == config) return existing;
        break;  // mismatch: drop `existing` outside the lock (it may be the last owner)
      }
      registry.deleted.wait(lock);
    }
    if (!existing) {
      const dds_entity_t domain = dds_create_domain(id, config.c_str());
      if (domain < 0) {
        std::string what = "cannot create DDS domain " + std::to_string(id);
        if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) {
          what += " (it already exists in this process, created outside hmi_bridge)";
        }
        throw std::runtime_error(DdsErrorMessage(what, domain));
      }
      std::shared_ptr<SharedDomain> created(new SharedDomain{domain, id}, DeleteSharedDomain);
      registry.entries[id] = DomainRegistry::Entry{created, config};
      return created;
    }
  }
  existing.reset();
  throw std::runtime_error("cannot create DDS domain " + std::to_string(id) +
                           ": it is already open in this process with a different configuration");
}

}  // namespace

std::string DdsErrorMessage(const std::string& what, dds_return_t ret) {
  return what + ": " + dds_strretcode(ret);
}

DdsParticipant::DdsParticipant(const DdsDomainConfig& config)
    : domain_(AcquireDomain(config.domain_id, DdsConfigText(config))),
      domain_id_(config.domain_id) {
  participant_ = dds_create_participant(domain_id_, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t ret = participant_;
    participant_ = 0;
    throw std::runtime_error(DdsErrorMessage(
        "cannot create a DDS participant on domain " + std::to_string(domain_id_), ret));
  }
}

DdsParticipant::~DdsParticipant() {
  if (participant_ > 0) dds_delete(participant_);
}

}  // namespace liftsim::hmi_bridge
