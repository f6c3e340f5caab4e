#pragma once
// DdsReader<T>: a small typed reader of one liftsim topic, for tests and tools (an integration
// test reading CraneState from a separate `liftsim run` process, a console monitor). Reliable,
// keep-last `history_depth` per instance, with the durability of the topic's writers
// (transient-local for SimStatus, so the latest status arrives at once).
//
// It joins the domain with its own participant (the same loopback default configuration unless
// the config names a file) or shares one. T is an idlc-generated type of idl/liftsim.idl with a
// DdsTopicTraits specialisation (dds_types.h); these are flat (bounded strings are arrays), so
// samples are taken into caller memory and copied out by value.

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "liftsim/hmi_bridge/dds_config.h"
#include "liftsim/hmi_bridge/dds_domain.h"
#include "liftsim/hmi_bridge/dds_types.h"
#include "liftsim/hmi_bridge/qos.h"
#include "liftsim/hmi_bridge/topics.h"

namespace liftsim::hmi_bridge {

struct DdsReaderOptions {
  std::int32_t history_depth = 1024;  // samples kept per instance until taken
};

// The untyped part: entities, waiting.
class DdsReaderBase {
 public:
  DdsReaderBase(const DdsReaderBase&) = delete;
  DdsReaderBase& operator=(const DdsReaderBase&) = delete;

  // Waits until samples (or instance state changes) are available; false on timeout.
  bool WaitForData(std::chrono::nanoseconds timeout);
  // Waits until at least `count` writers are matched (discovery across processes takes a
  // moment; a volatile reader misses what was written before the match); false on timeout.
  bool WaitForWriters(std::uint32_t count, std::chrono::nanoseconds timeout);
  std::uint32_t matched_writers();

  dds_entity_t reader() const noexcept { return reader_; }
  const DdsParticipant& participant() const noexcept { return *participant_; }

 protected:
  // Throws std::runtime_error when an entity cannot be created.
  DdsReaderBase(std::shared_ptr<DdsParticipant> participant,
                const dds_topic_descriptor_t* descriptor, const TopicInfo& topic,
                QosProfile profile, const DdsReaderOptions& options);
  ~DdsReaderBase();

  // dds_take() into caller samples; returns the count (throws std::runtime_error on error).
  std::size_t TakeBatch(void** samples, dds_sample_info_t* infos, std::size_t capacity);

 private:
  void DeleteEntities() noexcept;

  std::shared_ptr<DdsParticipant> participant_;
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t condition_ = 0;
  dds_entity_t waitset_ = 0;
};

template <typename T>
class DdsReader : public DdsReaderBase {
  static_assert(std::is_trivially_copyable_v<T>, "liftsim's DDS types are flat C structs");

 public:
  using Traits = DdsTopicTraits<T>;

  explicit DdsReader(const DdsDomainConfig& domain, const DdsReaderOptions& options = {})
      : DdsReader(std::make_shared<DdsParticipant>(domain), options) {}
  explicit DdsReader(std::shared_ptr<DdsParticipant> participant,
                     const DdsReaderOptions& options = {})
      : DdsReaderBase(std::move(participant), Traits::descriptor(), Traits::kTopic,
                      Traits::kProfile, options) {}

  // Takes every sample available now (valid data only), oldest first per instance.
  std::vector<T> Take() {
    std::vector<T> out;
    std::array<T, kBatch> samples{};
    std::array<void*, kBatch> pointers{};
    std::array<dds_sample_info_t, kBatch> infos{};
    for (;;) {
      for (std::size_t i = 0; i < kBatch; ++i)
        pointers[i] = &samples[i];
      const std::size_t n = TakeBatch(pointers.data(), infos.data(), kBatch);
      for (std::size_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) out.push_back(samples[i]);
      }
      if (n < kBatch) return out;
    }
  }

  // Takes samples until at least `min_samples` have arrived or `timeout` has passed; returns what
  // it took (fewer than min_samples on timeout).
  std::vector<T> TakeAtLeast(std::size_t min_samples, std::chrono::nanoseconds timeout) {
    return TakeAtLeast(min_samples, timeout, [](const T&) { return true; });
  }

  // The same, keeping (and counting) only the samples for which keep(sample) is true, e.g. those
  // of one entity id when other simulators publish on the domain.
  template <typename Keep>
  std::vector<T> TakeAtLeast(std::size_t min_samples, std::chrono::nanoseconds timeout, Keep keep) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::vector<T> out;
    for (;;) {
      for (const T& sample : Take()) {
        if (keep(sample)) out.push_back(sample);
      }
      if (out.size() >= min_samples) return out;
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::nanoseconds::zero()) return out;
      WaitForData(left);
    }
  }

 private:
  static constexpr std::size_t kBatch = 64;
};

}  // namespace liftsim::hmi_bridge
