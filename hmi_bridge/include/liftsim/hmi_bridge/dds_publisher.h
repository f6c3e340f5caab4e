#pragma once
// DdsPublisher: writes the simulator's state to DDS (topics.h, docs/dds.md): per snapshot one
// SimStatus, then one VesselState, CraneState and PayloadState per entity of the model.
//
// CDR tap: an optional callback that receives, for every sample written, the bytes Cyclone DDS
// serialised for it (the payload of the RTPS DATA message, starting with the 4-byte encapsulation
// header, 00 01 00 00 for the XCDR1 little-endian encoding of these @final types). The MCAP
// recorder stores them as `cdr` messages. Cyclone 0.10.2 has no public call that returns a
// writer's sertype (dds_get_entity_sertype came later), so the tap reads the serdata back from a
// reader on the same topic and participant: Cyclone delivers a sample to local readers inside
// dds_write(), by reference to the very serdata it sends, so when dds_write() returns the tap
// reader holds exactly those bytes. Samples from other writers reaching the tap reader are
// discarded by publication handle.
//
// Not thread-safe: use one DdsPublisher from one thread (DdsWriterThread). Not for the real-time
// thread: DDS writes lock, allocate and send.

#include <dds/dds.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "liftsim/hmi_bridge/dds_config.h"
#include "liftsim/hmi_bridge/dds_domain.h"
#include "liftsim/hmi_bridge/topics.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/model.h"

namespace liftsim::hmi_bridge {

// topic and type_name as in topics.h; log_time_ns = simulation time (step * dt) in ns; `cdr`
// points to `size` bytes valid during the call only.
using CdrTap =
    std::function<void(std::string_view topic, std::string_view type_name,
                       std::uint64_t log_time_ns, const std::uint8_t* cdr, std::size_t size)>;

struct DdsPublisherOptions {
  DdsDomainConfig domain;  // used when the publisher creates its own participant
  std::uint32_t sim_id = 0;
  CdrTap cdr_tap;  // optional; called on the publishing thread after each successful write
};

class DdsPublisher {
 public:
  // Creates a participant on options.domain, the four topics and their writers. Keeps the
  // model's entity ids, name and step size (not a reference to the model). Throws
  // std::runtime_error when a DDS entity cannot be created.
  DdsPublisher(const Model& model, const DdsPublisherOptions& options);
  // The same on an existing participant (options.domain is ignored).
  DdsPublisher(std::shared_ptr<DdsParticipant> participant, const Model& model,
               const DdsPublisherOptions& options);
  ~DdsPublisher();
  DdsPublisher(const DdsPublisher&) = delete;
  DdsPublisher& operator=(const DdsPublisher&) = delete;

  // Writes SimStatus (with `dropped_snapshots`, the snapshots lost before reaching this
  // publisher) and the state of every vessel, crane and payload. Returns false if a write failed
  // (counted in write_errors(); the other samples are still written). Exceptions thrown by the CDR
  // tap propagate.
  bool Publish(const Snapshot& snapshot, RunMode mode, std::int64_t dropped_snapshots = 0);

  std::uint64_t samples_written() const noexcept { return samples_written_; }
  std::uint64_t write_errors() const noexcept { return write_errors_; }

  const DdsParticipant& participant() const noexcept { return *participant_; }
  // The writer of kPublishedTopics[index].
  dds_entity_t writer(std::size_t index) const noexcept { return channels_[index].writer; }

  // Simulation time of a step in integer nanoseconds (the CDR tap's log time).
  static std::uint64_t LogTimeNs(std::int64_t step, double dt_s) noexcept;

 private:
  struct Channel {
    TopicInfo info;
    dds_entity_t topic = 0;
    dds_entity_t writer = 0;
    dds_entity_t tap_reader = 0;
    dds_instance_handle_t writer_handle = 0;
  };

  void DeleteEntities() noexcept;
  template <typename T>
  void CreateChannel(std::size_t index);
  bool Write(Channel& channel, const void* sample, std::uint64_t log_time_ns);
  void Tap(Channel& channel, std::uint64_t log_time_ns);

  std::shared_ptr<DdsParticipant> participant_;
  std::uint32_t sim_id_ = 0;
  std::string scenario_;
  double dt_s_ = 0.0;
  std::vector<std::string> vessel_ids_;
  std::vector<std::string> crane_ids_;
  std::vector<std::string> payload_ids_;
  CdrTap tap_;
  std::vector<std::uint8_t> tap_buffer_;
  std::array<Channel, kPublishedTopics.size()> channels_{};
  std::uint64_t samples_written_ = 0;
  std::uint64_t write_errors_ = 0;
};

}  // namespace liftsim::hmi_bridge
