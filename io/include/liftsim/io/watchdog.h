#pragma once
// Joystick watchdog: pure logic on simulation time in integer nanoseconds. Commands are live only
// while valid frames keep arriving; after `timeout_ns` without one the watchdog trips and the
// commands go to neutral.
//
// Boundary: with the last valid frame fed at t_f, the watchdog is live for now - t_f < timeout
// and tripped for now - t_f >= timeout: at exactly t_f + 200 ms it HAS tripped.
//
// States: never fed (commands neutral, no alarm: nothing was lost yet), live, tripped (commands
// neutral, alarm on). A trip is counted on each live -> tripped transition; a new valid frame
// clears the alarm (it is not latched) and makes the commands live again.

#include <cstdint>

namespace liftsim::io {

inline constexpr std::int64_t kDefaultWatchdogTimeoutNs = 200'000'000;  // 200 ms

class Watchdog {
 public:
  explicit Watchdog(std::int64_t timeout_ns = kDefaultWatchdogTimeoutNs) noexcept
      : timeout_ns_(timeout_ns) {}

  // A valid frame was consumed at now_ns.
  void Feed(std::int64_t now_ns) noexcept;
  // Advances to now_ns (non-decreasing across calls) and returns live().
  bool Update(std::int64_t now_ns) noexcept;

  bool live() const noexcept { return state_ == State::kLive; }
  bool tripped() const noexcept { return state_ == State::kTripped; }  // the alarm
  bool ever_fed() const noexcept { return state_ != State::kNeverFed; }
  std::int64_t trip_count() const noexcept { return trip_count_; }
  std::int64_t last_feed_ns() const noexcept { return last_feed_ns_; }
  std::int64_t timeout_ns() const noexcept { return timeout_ns_; }

 private:
  enum class State { kNeverFed, kLive, kTripped };
  std::int64_t timeout_ns_;
  State state_ = State::kNeverFed;
  std::int64_t last_feed_ns_ = 0;
  std::int64_t trip_count_ = 0;
};

}  // namespace liftsim::io
