#include "liftsim/io/frame_source.h"

#include <utility>

namespace liftsim::io {

bool RingFrameSource::Next(std::int64_t /*sim_time_ns*/, TimedCanFrame* frame) noexcept {
  return ring_->TryPop(frame);
}

LogFrameSource::LogFrameSource(std::vector<TimedCanFrame> frames) : frames_(std::move(frames)) {
  if (!frames_.empty()) first_time_ns_ = frames_.front().time_ns;
  for (const TimedCanFrame& f : frames_) {
    if (f.time_ns - first_time_ns_ > duration_ns_) duration_ns_ = f.time_ns - first_time_ns_;
  }
}

bool LogFrameSource::Next(std::int64_t sim_time_ns, TimedCanFrame* frame) noexcept {
  if (next_ == frames_.size()) return false;
  const TimedCanFrame& candidate = frames_[next_];
  if (candidate.time_ns - first_time_ns_ > sim_time_ns) return false;
  *frame = candidate;
  ++next_;
  return true;
}

}  // namespace liftsim::io
