#pragma once
// CanCommandInput: the InputProvider that turns joystick CAN frames into one crane's command.
//
// Poll() runs on the real-time loop thread and does not allocate, lock, block or throw. Each step
// it takes at most max_frames_per_step frames from the frame source (a flood never starves the
// loop; the rest wait for the next step), decodes the BJM messages the mapping uses, feeds one
// watchdog per used message and writes slew, luff and hoist of inputs->cranes[crane_index]
// (emergency_stop and the other cranes are left as they are).
//
// Time: the step's simulation time is step * step_period_ns when step_period_ns > 0 (exact, the
// project's "time is step * dt" rule; pass llround(model dt * 1e9)); otherwise llround(time_s *
// 1e9) from the executive's time_s.
//
// Watchdog: a message is "live" while valid frames of it (DLC 8, accepted source address) keep
// arriving (see watchdog.h for the boundary: tripped at exactly timeout after the last frame).
// An axis bound to a message that is not live is 0. When any used message's watchdog has tripped
// (it was live and went silent), all three axes are 0 until that message is live again.

#include <array>
#include <atomic>
#include <cstdint>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/frame_source.h"
#include "liftsim/io/joystick_mapping.h"
#include "liftsim/io/watchdog.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/spsc_ring.h"

namespace liftsim::io {

// A frame as the loop consumed it, for the recorder: the frame (with its reception or log time)
// and the step at which it was consumed.
struct ConsumedCanFrame {
  TimedCanFrame frame;
  std::int64_t step = 0;
};
using ConsumedCanRing = SpscRing<ConsumedCanFrame, 8192>;

struct CanCommandInputConfig {
  JoystickMapping mapping;
  std::int64_t watchdog_timeout_ns = kDefaultWatchdogTimeoutNs;
  int crane_index = 0;              // 0 .. kMaxCranes - 1
  int max_frames_per_step = 256;    // >= 1
  std::int64_t step_period_ns = 0;  // > 0: time = step * step_period_ns; 0: from time_s
};

struct CanCommandInputCounters {
  std::uint64_t frames_consumed = 0;     // taken from the source
  std::uint64_t frames_decoded = 0;      // BJM frames of a used PGN from an accepted source, DLC 8
  std::uint64_t frames_ignored = 0;      // other PGNs or ids, other source addresses, remote/error
  std::uint64_t wrong_length = 0;        // BJM frames of a used PGN with DLC != 8
  std::uint64_t watchdog_trips = 0;      // live -> tripped transitions, all messages
  bool watchdog_tripped = false;         // any used message's watchdog is tripped now (the alarm)
  std::uint64_t recorder_overflows = 0;  // frames the consumed-frame ring had no room for
};

class CanCommandInput final : public InputProvider {
 public:
  // `source` and `consumed` (optional, may be null) must outlive this object. Invalid mapping
  // fields are not checked here; use CheckJoystickMapping() when reading configuration.
  CanCommandInput(FrameSource* source, CanCommandInputConfig config,
                  ConsumedCanRing* consumed = nullptr);

  void Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept override;

  // Readable from any thread.
  CanCommandInputCounters counters() const noexcept;

  // The simulation time used for a step [ns] (see the file comment).
  std::int64_t StepTimeNs(std::int64_t step, double time_s) const noexcept;

 private:
  // BJM1, BJM2, BJM3: the messages a mapping can bind.
  static constexpr int kMessages = 3;
  struct Message {
    std::uint32_t pgn = 0;
    bool used = false;
    Watchdog watchdog;
    JoystickReading reading;
  };
  void Consume(const TimedCanFrame& timed, std::int64_t now_ns) noexcept;
  double Axis(const AxisBinding& binding, bool all_neutral) const noexcept;

  FrameSource* source_;
  CanCommandInputConfig config_;
  ConsumedCanRing* consumed_;
  std::array<Message, kMessages> messages_;

  std::atomic<std::uint64_t> frames_consumed_{0};
  std::atomic<std::uint64_t> frames_decoded_{0};
  std::atomic<std::uint64_t> frames_ignored_{0};
  std::atomic<std::uint64_t> wrong_length_{0};
  std::atomic<std::uint64_t> watchdog_trips_{0};
  std::atomic<bool> watchdog_tripped_{false};
  std::atomic<std::uint64_t> recorder_overflows_{0};
};

}  // namespace liftsim::io
