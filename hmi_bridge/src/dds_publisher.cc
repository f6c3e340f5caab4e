#include "liftsim/hmi_bridge/dds_publisher.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "liftsim/hmi_bridge/conversions.h"
#include "liftsim/hmi_bridge/dds_types.h"
#include "liftsim/hmi_bridge/qos.h"
#include "liftsim/rt_core/capacity.h"

namespace liftsim::hmi_bridge {

namespace {

constexpr std::size_t kSimStatus = 0;
constexpr std::size_t kVesselState = 1;
constexpr std::size_t kCraneState = 2;
constexpr std::size_t kPayloadState = 3;

template <typename T>
std::vector<std::string> IdsOf(const std::vector<T>& entities) {
  std::vector<std::string> ids;
  ids.reserve(entities.size());
  for (const T& e : entities)
    ids.push_back(e.id);
  return ids;
}

// How many entities of a kind to publish: what the outputs say, within the model and capacity.
std::size_t Count(int from_outputs, const std::vector<std::string>& ids, int capacity) {
  const int n = std::min({from_outputs, static_cast<int>(ids.size()), capacity});
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void Check(dds_entity_t handle, const std::string& what) {
  if (handle < 0) throw std::runtime_error(DdsErrorMessage(what, handle));
}

}  // namespace

DdsPublisher::DdsPublisher(const Model& model, const DdsPublisherOptions& options)
    : DdsPublisher(std::make_shared<DdsParticipant>(options.domain), model, options) {}

DdsPublisher::DdsPublisher(std::shared_ptr<DdsParticipant> participant, const Model& model,
                           const DdsPublisherOptions& options)
    : participant_(std::move(participant)),
      sim_id_(options.sim_id),
      scenario_(model.name),
      dt_s_(model.dt_s),
      vessel_ids_(IdsOf(model.vessels)),
      crane_ids_(IdsOf(model.cranes)),
      payload_ids_(IdsOf(model.payloads)),
      tap_(options.cdr_tap) {
  static_assert(kPublishedTopics[kSimStatus].type_name == kSimStatusTopic.type_name);
  static_assert(kPublishedTopics[kVesselState].type_name == kVesselStateTopic.type_name);
  static_assert(kPublishedTopics[kCraneState].type_name == kCraneStateTopic.type_name);
  static_assert(kPublishedTopics[kPayloadState].type_name == kPayloadStateTopic.type_name);
  try {
    CreateChannel<liftsim_SimStatus>(kSimStatus);
    CreateChannel<liftsim_VesselState>(kVesselState);
    CreateChannel<liftsim_CraneState>(kCraneState);
    CreateChannel<liftsim_PayloadState>(kPayloadState);
  } catch (...) {
    DeleteEntities();
    throw;
  }
}

DdsPublisher::~DdsPublisher() {
  DeleteEntities();
}

void DdsPublisher::DeleteEntities() noexcept {
  // The participant may be shared: delete what this publisher created, writers first.
  for (Channel& c : channels_) {
    for (dds_entity_t* e : {&c.writer, &c.tap_reader, &c.topic}) {
      if (*e > 0) dds_delete(*e);
      *e = 0;
    }
  }
}

template <typename T>
void DdsPublisher::CreateChannel(std::size_t index) {
  using Traits = DdsTopicTraits<T>;
  Channel& c = channels_[index];
  c.info = kPublishedTopics[index];
  if (c.info.topic != Traits::kTopic.topic) throw std::logic_error("DdsPublisher: topic order");
  const dds_topic_descriptor_t* descriptor = Traits::descriptor();
  const std::string topic_name(c.info.topic);
  c.topic =
      dds_create_topic(participant_->handle(), descriptor, topic_name.c_str(), nullptr, nullptr);
  Check(c.topic, "cannot create DDS topic '" + topic_name + "'");
  const QosPtr qos = MakeWriterQos(index == kSimStatus ? QosProfile::kStatus : QosProfile::kState);
  c.writer = dds_create_writer(participant_->handle(), c.topic, qos.get(), nullptr);
  Check(c.writer, "cannot create a DDS writer on '" + topic_name + "'");
  const dds_return_t ret = dds_get_instance_handle(c.writer, &c.writer_handle);
  if (ret != DDS_RETCODE_OK) {
    throw std::runtime_error(
        DdsErrorMessage("cannot get the writer handle of '" + topic_name + "'", ret));
  }
  if (tap_) {
    // Volatile (it must not see the history of other transient-local writers), keep-last: it
    // never makes the writer wait.
    QosPtr tap_qos(dds_create_qos());
    dds_qset_reliability(tap_qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(tap_qos.get(), DDS_DURABILITY_VOLATILE);
    dds_qset_history(tap_qos.get(), DDS_HISTORY_KEEP_LAST, 4);
    c.tap_reader = dds_create_reader(participant_->handle(), c.topic, tap_qos.get(), nullptr);
    Check(c.tap_reader, "cannot create the CDR tap reader on '" + topic_name + "'");
  }
}

std::uint64_t DdsPublisher::LogTimeNs(std::int64_t step, double dt_s) noexcept {
  const double ns = std::round(static_cast<double>(step) * dt_s * 1e9);
  return ns > 0.0 ? static_cast<std::uint64_t>(ns) : 0;
}

bool DdsPublisher::Publish(const Snapshot& snapshot, RunMode mode, std::int64_t dropped_snapshots) {
  const Outputs& o = snapshot.outputs;
  const std::uint64_t log_time_ns = LogTimeNs(o.step, dt_s_);
  bool ok = true;

  liftsim_SimStatus status{};
  FillSimStatus(snapshot, {sim_id_, dt_s_, mode, dropped_snapshots, scenario_}, &status);
  ok &= Write(channels_[kSimStatus], &status, log_time_ns);

  const std::size_t vessels = Count(o.num_vessels, vessel_ids_, kMaxVessels);
  for (std::size_t i = 0; i < vessels; ++i) {
    liftsim_VesselState s{};
    FillVesselState(o, static_cast<int>(i), vessel_ids_[i], &s);
    ok &= Write(channels_[kVesselState], &s, log_time_ns);
  }
  const std::size_t cranes = Count(o.num_cranes, crane_ids_, kMaxCranes);
  for (std::size_t i = 0; i < cranes; ++i) {
    liftsim_CraneState s{};
    FillCraneState(o, static_cast<int>(i), crane_ids_[i], &s);
    ok &= Write(channels_[kCraneState], &s, log_time_ns);
  }
  const std::size_t payloads = Count(o.num_payloads, payload_ids_, kMaxPayloads);
  for (std::size_t i = 0; i < payloads; ++i) {
    liftsim_PayloadState s{};
    FillPayloadState(o, static_cast<int>(i), payload_ids_[i], &s);
    ok &= Write(channels_[kPayloadState], &s, log_time_ns);
  }
  return ok;
}

bool DdsPublisher::Write(Channel& channel, const void* sample, std::uint64_t log_time_ns) {
  if (dds_write(channel.writer, sample) != DDS_RETCODE_OK) {
    ++write_errors_;
    return false;
  }
  ++samples_written_;
  if (tap_) Tap(channel, log_time_ns);
  return true;
}

void DdsPublisher::Tap(Channel& channel, std::uint64_t log_time_ns) {
  // One sample per take, so that an exception from the tap leaks no serdata reference.
  for (;;) {
    ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(channel.tap_reader, &serdata, 1, &info, DDS_ANY_STATE) <= 0) return;
    bool ours = false;
    if (serdata != nullptr) {
      ours = info.valid_data && info.publication_handle == channel.writer_handle;
      if (ours) {
        tap_buffer_.resize(ddsi_serdata_size(serdata));
        ddsi_serdata_to_ser(serdata, 0, tap_buffer_.size(), tap_buffer_.data());
      }
      ddsi_serdata_unref(serdata);
    }
    if (ours) {
      tap_(channel.info.topic, channel.info.type_name, log_time_ns, tap_buffer_.data(),
           tap_buffer_.size());
    }
  }
}

}  // namespace liftsim::hmi_bridge
