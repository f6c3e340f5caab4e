#pragma once
// CanCommandInput: the InputProvider that turns joystick CAN frames into one crane's command.
//
// Poll() runs on the real-time loop thread and does not allocate, lock, block or throw. Each step:
//  1. Drain: it takes at most max_frames_per_step frames from the frame source (a flood never
//     starves the loop; the rest wait for the next step). Each frame is matched against the
//     messages the mapping uses (profile, PGN or DBC id, source address): a frame of a used
//     message with the wrong DLC is counted (bad_length) and ignored; a frame of a used PGN from
//     a source address the mapping does not list is counted (unexpected_source) and ignored;
//     other frames are counted (frames_ignored). A valid frame feeds its message's watchdog and
//     replaces the message's payload: the newest frame per message wins, a frame replaced
//     before it was used is counted (frames_superseded). Only the payloads are copied here.
//  2. Decode: once per step, every bound function is decoded from its message's latest payload.
//  3. Safety rules (docs/can.md "Safety"):
//     - watchdog: an axis whose message is not live is 0; when any used message's watchdog has
//       tripped (it was live, then silent for watchdog_timeout_ns), all axes are 0 and the alarm
//       (watchdog_tripped) is on until that message is live again;
//     - neutral before resume: an axis drives only once it has been seen at neutral (valid and
//       |stick| <= its deadband) since the last start-up, watchdog trip, invalid reading
//       (error / not available / both directions), deadman release or e-stop;
//     - deadman (deadman_required): axes are 0 while the deadman button is not held;
//     - e-stop: a press of the e-stop button latches CraneCommand::emergency_stop (the step stops
//       every drive at once); it is released only when the e-stop button is seen released and
//       every bound axis is seen valid at neutral.
//  4. Write: slew, luff and hoist of inputs->cranes[crane_index] always; jib, travel, trolley,
//     emergency_stop, deadman, ahc_enabled, constant_tension_enabled and mops_triggered only
//     when their function is bound (so other providers may own them). The other cranes are left
//     as they are.
//
// Time: the step's simulation time is step * step_period_ns when step_period_ns > 0 (exact, the
// project's "time is step * dt" rule; pass llround(model dt * 1e9)); otherwise llround(time_s *
// 1e9) from the executive's time_s.

#include <array>
#include <atomic>
#include <cstdint>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/frame_source.h"
#include "liftsim/io/joystick_mapping.h"
#include "liftsim/io/watchdog.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/latency_histogram.h"
#include "liftsim/rt_core/spsc_ring.h"

namespace liftsim::io {

// A frame as the loop consumed it, for the recorder: the frame (with its reception or log time)
// and the step at which it was consumed.
struct ConsumedCanFrame {
  TimedCanFrame frame;
  std::int64_t step = 0;
};
using ConsumedCanRing = SpscRing<ConsumedCanFrame, 8192>;

inline constexpr int kDefaultMaxFramesPerStep = 256;

struct CanCommandInputConfig {
  JoystickMapping mapping;  // checked with CheckJoystickMapping (DBC bindings resolved) first
  std::int64_t watchdog_timeout_ns = kDefaultWatchdogTimeoutNs;
  int crane_index = 0;                                 // 0 .. kMaxCranes - 1
  int max_frames_per_step = kDefaultMaxFramesPerStep;  // >= 1
  std::int64_t step_period_ns = 0;  // > 0: time = step * step_period_ns; 0: from time_s
  // Live transports (UDP tunnel, SocketCAN): measure each frame's latency from its arrival to
  // the step that consumes it. The arrival is the kernel's receive stamp where the transport has
  // one (SocketCAN, CLOCK_REALTIME), else the receiver thread's CLOCK_MONOTONIC stamp. Not for
  // logs, whose frame times are simulation times.
  bool measure_latency = false;
};

struct CanCommandInputCounters {
  std::uint64_t frames_consumed = 0;    // taken from the source
  std::uint64_t frames_decoded = 0;     // frames of a used message, listed source, right DLC
  std::uint64_t frames_ignored = 0;     // other PGNs or ids, remote/error frames
  std::uint64_t unexpected_source = 0;  // a used PGN from a source address the mapping lacks
  std::uint64_t bad_length = 0;         // a used message with the wrong DLC
  std::uint64_t frames_superseded = 0;  // replaced by a newer frame of the message in one step
  std::uint64_t watchdog_trips = 0;     // live -> tripped transitions, all messages
  std::uint64_t emergency_stops = 0;    // e-stop latches
  bool watchdog_tripped = false;        // any used message's watchdog is tripped now (the alarm)
  bool neutral_hold = false;            // tripped, e-stop latched, or a deflected axis held at 0
                                        // until it is seen at neutral
  bool emergency_stop_latched = false;
  bool deadman_held = false;
  std::uint64_t recorder_overflows = 0;  // frames the consumed-frame ring had no room for
};

class CanCommandInput final : public InputProvider {
 public:
  // `source` and `consumed` (optional, may be null) must outlive this object. Unbound functions
  // and bindings that fail CheckJoystickMapping are not checked here: check first.
  CanCommandInput(FrameSource* source, CanCommandInputConfig config,
                  ConsumedCanRing* consumed = nullptr);

  void Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept override;

  // Readable from any thread.
  CanCommandInputCounters counters() const noexcept;
  // With config.measure_latency: arrival-to-step latency of the frames consumed [ns]. Read it
  // after the loop has stopped (the histogram is the loop thread's, not synchronised).
  LatencyStats frame_latency() const noexcept { return latency_.Stats(); }

  // The simulation time used for a step [ns] (see the file comment).
  std::int64_t StepTimeNs(std::int64_t step, double time_s) const noexcept;

  // The number of distinct messages (profile, id, source address) the mapping uses.
  int message_count() const noexcept { return message_count_; }

 private:
  static constexpr int kAxes = 6;     // slew, luff, hoist, jib, travel, trolley
  static constexpr int kButtons = 5;  // e-stop, deadman, AHC, constant tension, MOPS
  static constexpr int kMaxMessages = kAxes + kButtons;

  struct Message {
    JoystickProfile profile = JoystickProfile::kBjm;
    bool extended = true;
    std::uint32_t pgn = 0;     // extended: the PGN matched
    std::uint32_t std_id = 0;  // 11-bit DBC message
    int dlc = 8;
    int source_address = kAnySourceAddress;
    Watchdog watchdog;
    std::int64_t trips_seen = 0;
    std::array<std::uint8_t, 8> data{};
    bool fresh = false;  // a frame arrived since the last decode
  };
  enum class ButtonRead { kUnknown, kReleased, kPressed };

  int AddMessage(JoystickProfile profile, std::uint32_t pgn, const DbcBinding& dbc,
                 int source_address);
  void Consume(const TimedCanFrame& timed, std::int64_t now_ns) noexcept;
  // The stick value of a bound axis from its message's payload; false when not live or invalid.
  bool ReadAxis(int i, double* stick) const noexcept;
  ButtonRead ReadButton(int i) const noexcept;

  FrameSource* source_;
  CanCommandInputConfig config_;
  ConsumedCanRing* consumed_;
  std::array<Message, kMaxMessages> messages_;
  int message_count_ = 0;
  std::array<const AxisBinding*, kAxes> axes_{};  // into config_.mapping; null: unbound
  std::array<int, kAxes> axis_message_{};
  std::array<const ButtonBinding*, kButtons> buttons_{};  // e-stop, deadman, AHC, CT, MOPS
  std::array<int, kButtons> button_message_{};

  // Loop-thread state.
  std::array<bool, kAxes> armed_{};  // seen at neutral since the last loss or fault
  std::array<ButtonRead, kButtons> previous_button_{};
  bool estop_latched_ = false;
  bool ahc_enabled_ = false;
  bool mops_triggered_ = false;
  bool constant_tension_enabled_ = false;

  std::atomic<std::uint64_t> frames_consumed_{0};
  std::atomic<std::uint64_t> frames_decoded_{0};
  std::atomic<std::uint64_t> frames_ignored_{0};
  std::atomic<std::uint64_t> unexpected_source_{0};
  std::atomic<std::uint64_t> bad_length_{0};
  std::atomic<std::uint64_t> frames_superseded_{0};
  std::atomic<std::uint64_t> watchdog_trips_{0};
  std::atomic<std::uint64_t> emergency_stops_{0};
  LatencyHistogram latency_;
  std::atomic<bool> watchdog_tripped_{false};
  std::atomic<bool> neutral_hold_{false};
  std::atomic<bool> estop_latched_flag_{false};
  std::atomic<bool> deadman_held_{false};
  std::atomic<std::uint64_t> recorder_overflows_{0};
};

}  // namespace liftsim::io
