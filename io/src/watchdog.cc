#include "liftsim/io/watchdog.h"

namespace liftsim::io {

void Watchdog::Feed(std::int64_t now_ns) noexcept {
  last_feed_ns_ = now_ns;
  state_ = State::kLive;
}

bool Watchdog::Update(std::int64_t now_ns) noexcept {
  if (state_ == State::kLive && now_ns - last_feed_ns_ >= timeout_ns_) {
    state_ = State::kTripped;
    ++trip_count_;
  }
  return live();
}

}  // namespace liftsim::io
