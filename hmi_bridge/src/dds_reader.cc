#include "liftsim/hmi_bridge/dds_reader.h"

#include <string>
#include <thread>
#include <utility>

namespace liftsim::hmi_bridge {

namespace {

void Check(dds_entity_t handle, const std::string& what) {
  if (handle < 0) throw std::runtime_error(DdsErrorMessage(what, handle));
}

}  // namespace

DdsReaderBase::DdsReaderBase(std::shared_ptr<DdsParticipant> participant,
                             const dds_topic_descriptor_t* descriptor, const TopicInfo& topic,
                             QosProfile profile, const DdsReaderOptions& options)
    : participant_(std::move(participant)) {
  const std::string name(topic.topic);
  try {
    topic_ = dds_create_topic(participant_->handle(), descriptor, name.c_str(), nullptr, nullptr);
    Check(topic_, "cannot create DDS topic '" + name + "'");
    const QosPtr qos = MakeReaderQos(profile, options.history_depth);
    reader_ = dds_create_reader(participant_->handle(), topic_, qos.get(), nullptr);
    Check(reader_, "cannot create a DDS reader on '" + name + "'");
    condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
    Check(condition_, "cannot create a read condition on '" + name + "'");
    waitset_ = dds_create_waitset(participant_->handle());
    Check(waitset_, "cannot create a DDS waitset");
    const dds_return_t ret = dds_waitset_attach(waitset_, condition_, 0);
    if (ret != DDS_RETCODE_OK) throw std::runtime_error(DdsErrorMessage("cannot attach", ret));
  } catch (...) {
    DeleteEntities();
    throw;
  }
}

DdsReaderBase::~DdsReaderBase() {
  DeleteEntities();
}

void DdsReaderBase::DeleteEntities() noexcept {
  for (dds_entity_t* e : {&waitset_, &condition_, &reader_, &topic_}) {
    if (*e > 0) dds_delete(*e);
    *e = 0;
  }
}

bool DdsReaderBase::WaitForData(std::chrono::nanoseconds timeout) {
  const dds_return_t n =
      dds_waitset_wait(waitset_, nullptr, 0, static_cast<dds_duration_t>(timeout.count()));
  if (n < 0) throw std::runtime_error(DdsErrorMessage("dds_waitset_wait failed", n));
  return n > 0;
}

std::uint32_t DdsReaderBase::matched_writers() {
  dds_subscription_matched_status_t status{};
  const dds_return_t ret = dds_get_subscription_matched_status(reader_, &status);
  if (ret != DDS_RETCODE_OK) {
    throw std::runtime_error(DdsErrorMessage("cannot get the matched status", ret));
  }
  return status.current_count;
}

bool DdsReaderBase::WaitForWriters(std::uint32_t count, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (matched_writers() >= count) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::size_t DdsReaderBase::TakeBatch(void** samples, dds_sample_info_t* infos,
                                     std::size_t capacity) {
  const auto max = static_cast<std::uint32_t>(capacity);
  const dds_return_t n = dds_take(reader_, samples, infos, max, max);
  if (n < 0) throw std::runtime_error(DdsErrorMessage("dds_take failed", n));
  return static_cast<std::size_t>(n);
}

}  // namespace liftsim::hmi_bridge
