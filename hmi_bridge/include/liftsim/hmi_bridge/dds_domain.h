#pragma once
// A DomainParticipant on a Cyclone DDS domain created with an explicit configuration
// (dds_create_domain with the text of DdsConfigText(): the loopback default unless the caller
// names a file), never with whatever CYCLONEDDS_URI or Cyclone's defaults (multicast on every
// interface) would give.
//
// Cyclone allows one domain object per domain id per process, so the participants of this process
// on one id share it: the first creates the domain, the last one destroyed deletes it. A
// participant on an id that is already open with a different configuration, or that code outside
// hmi_bridge opened (an implicit dds_create_participant), is refused with std::runtime_error.

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <string>

#include "liftsim/hmi_bridge/dds_config.h"

namespace liftsim::hmi_bridge {

namespace detail {
struct SharedDomain;  // defined in dds_domain.cc
}  // namespace detail

class DdsParticipant {
 public:
  // Throws std::runtime_error naming the domain id and Cyclone's return code on failure.
  explicit DdsParticipant(const DdsDomainConfig& config);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  dds_entity_t handle() const noexcept { return participant_; }
  std::uint32_t domain_id() const noexcept { return domain_id_; }

 private:
  std::shared_ptr<detail::SharedDomain> domain_;
  std::uint32_t domain_id_ = 0;
  dds_entity_t participant_ = 0;
};

// "<what>: <Cyclone's name of the return code>", for exception messages.
std::string DdsErrorMessage(const std::string& what, dds_return_t ret);

}  // namespace liftsim::hmi_bridge
