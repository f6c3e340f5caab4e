#pragma once
// HIL feedback frames: the crane's sensor values as the simulator sends them to a control console
// under hardware-in-the-loop test. Four J1939 messages with proprietary PGNs (Proprietary B,
// PDU2 format, 0xFF00..0xFFFF, broadcast), DLC 8, all signals little-endian (Intel). Crane i sends
// from source address `source_address + i` (default 0x80, 0x81, ...). io/dbc/liftsim.dbc
// describes every frame; docs/can.md has the table.
//
//   FbAngles   PGN 0xFF50 prio 3  20 ms: slew angle, slew rate, boom angle, boom rate
//   FbHoist    PGN 0xFF51 prio 3  20 ms: paid-out length, hook height, paid-out rate
//   FbLoad     PGN 0xFF52 prio 3  20 ms: wire tension (load cell), max tension, DAF
//   FbStatus   PGN 0xFF53 prio 6 100 ms: alarm statuses, crane index, simulation time
//
// Numeric signals: physical = raw * factor. Each keeps one raw value for "not available" (an
// unsigned signal's all-ones value, a signed signal's most negative value); NaN encodes as that
// value and finite values are rounded to the nearest raw value and clamped to the rest of the raw
// range. Alarm statuses are 2 bits as in J1939: 00 off, 01 on, 10 error, 11 not available.

#include <array>
#include <cstdint>

#include "liftsim/io/bjm.h"
#include "liftsim/io/can_frame.h"
#include "liftsim/rt_core/outputs.h"

namespace liftsim::io {

inline constexpr std::uint32_t kPgnFeedbackAngles = 0xFF50;  // 65360
inline constexpr std::uint32_t kPgnFeedbackHoist = 0xFF51;   // 65361
inline constexpr std::uint32_t kPgnFeedbackLoad = 0xFF52;    // 65362
inline constexpr std::uint32_t kPgnFeedbackStatus = 0xFF53;  // 65363

inline constexpr std::uint8_t kDefaultFeedbackSourceAddress = 0x80;
// Largest source address a crane may send from (254 is the J1939 null address, 255 global).
inline constexpr std::uint8_t kMaxFeedbackSourceAddress = 253;

enum class FeedbackFrame : int { kAngles = 0, kHoist = 1, kLoad = 2, kStatus = 3 };
inline constexpr int kFeedbackFrameCount = 4;
inline constexpr std::array<FeedbackFrame, kFeedbackFrameCount> kAllFeedbackFrames{
    FeedbackFrame::kAngles, FeedbackFrame::kHoist, FeedbackFrame::kLoad, FeedbackFrame::kStatus};

std::uint32_t FeedbackPgn(FeedbackFrame frame);
// The DBC message name: "FbAngles", "FbHoist", "FbLoad", "FbStatus".
const char* FeedbackFrameName(FeedbackFrame frame);
// Defaults: priority 3 and 20 ms (50 Hz) for angles, hoist and load; priority 6 and 100 ms
// (10 Hz) for the status.
std::uint8_t DefaultFeedbackPriority(FeedbackFrame frame);
std::int64_t DefaultFeedbackPeriodNs(FeedbackFrame frame);
// The frame kind of a J1939 id (matched on the PGN), false for other ids.
bool FeedbackFrameOfId(std::uint32_t id, FeedbackFrame* frame);

// The alarm statuses of FbStatus (kStatusOff, kStatusOn, kStatusError, kStatusNotAvailable).
struct FeedbackAlarms {
  // A joystick message's watchdog has tripped (it was live and went silent). Not available when
  // the crane has no CAN joystick input.
  std::uint8_t joystick_lost = kStatusNotAvailable;
  // The joystick commands are held at neutral (after a loss: until the joystick is live again
  // and, where the input requires it, seen at neutral). Not available without a CAN input.
  std::uint8_t neutral_hold = kStatusNotAvailable;
  std::uint8_t slack_wire = kStatusOff;      // the hoist wire is slack (tension 0)
  std::uint8_t emergency_stop = kStatusOff;  // the e-stop of the applied command is on
  // Placeholder for an SWL / load-moment limiter: not available until the model has one.
  std::uint8_t overload = kStatusNotAvailable;

  friend bool operator==(const FeedbackAlarms&, const FeedbackAlarms&) = default;
};

// What one crane's feedback frames carry, in SI units (the encoder converts to the frames'
// degrees and kilonewtons). NaN means "not available".
struct CraneFeedback {
  double slew_rad = 0.0;  // sent wrapped to [-180, 180) deg
  double slew_rate_radps = 0.0;
  double luff_rad = 0.0;  // boom angle above horizontal
  double luff_rate_radps = 0.0;
  double paid_out_m = 0.0;
  double paid_out_rate_mps = 0.0;
  double hook_height_m = 0.0;  // z of the hook (wire end) in W: above still water level
  double tension_N = 0.0;      // hoist wire tension: the load cell
  double max_tension_N = 0.0;  // since the start of the run
  double daf = 0.0;            // dynamic amplification factor; NaN while there is no static load
  FeedbackAlarms alarms;
  std::uint8_t crane_index = 0;
  std::int64_t sim_time_ns = 0;  // simulation time of the values (step * dt)
};

// The feedback of one crane's outputs. `alarms` supplies the joystick statuses; slack and e-stop
// are taken from the outputs (`slack`, `command.emergency_stop`), overload stays not available.
CraneFeedback CraneFeedbackFromOutputs(const CraneOutputs& crane, int crane_index,
                                       std::int64_t sim_time_ns, const FeedbackAlarms& alarms);

// One frame of a crane's feedback: extended data frame, DLC 8, id
// (priority << 26) | (pgn << 8) | source_address.
CanFrame EncodeFeedbackFrame(FeedbackFrame frame, const CraneFeedback& values,
                             std::uint8_t source_address, std::uint8_t priority);

// Signal scaling, exposed for the tests and the docs. physical = raw * factor.
struct FeedbackScaling {
  int start_bit;
  int length;
  bool is_signed;
  double factor;
};
// The raw value `physical` encodes to for a signal of this scaling (NaN: not available).
std::int64_t EncodeFeedbackRaw(double physical, const FeedbackScaling& scaling);
// The raw "not available" value of a signal.
std::int64_t FeedbackNotAvailableRaw(const FeedbackScaling& scaling);

}  // namespace liftsim::io
