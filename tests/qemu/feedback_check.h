#pragma once
// The evaluation shared by the SocketCAN VM test and the candump CLI test: a candump capture of
// the bus (joystick frames sent to liftsim and the HIL feedback frames it sent back), decoded
// through io/dbc/liftsim.dbc, and checked against the joystick phases and liftsim's own CSV and
// summary output.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/dbc.h"

namespace liftsim::qemu_test {

// Text between a line "BEGIN-<name>" and a line "END-<name>" (serial console output: '\r' and
// kernel noise outside the markers are dropped). Empty with *found false when not there.
std::string Section(std::string_view text, std::string_view name, bool* found);

// One decoded feedback frame: the capture time stamp and every signal's physical and raw value.
struct FeedbackFrameValues {
  std::int64_t time_ns = 0;  // candump time stamp
  // Simulation time of the values: the k-th frame of a message is sent at k * its cycle time (the
  // DBC's GenMsgCycleTime; the scheduler sends one frame per slot from time 0). Batches() and
  // the tests check this against the FbSimTime of the status frames.
  std::int64_t sim_time_ns = 0;
  std::string message;  // DBC message name (FbAngles, FbHoist, FbLoad, FbStatus)
  std::uint32_t id = 0;
  std::uint8_t dlc = 0;
  std::map<std::string, double> physical;
  std::map<std::string, std::int64_t> raw;
};

// A feedback sample: the frames of one batch (angles, hoist, load and the status that closes
// it, in capture order) with the simulation time the status frame carries.
struct FeedbackBatch {
  std::int64_t sim_time_ms = 0;
  std::map<std::string, const FeedbackFrameValues*> frames;  // by message name
};

struct DecodedCapture {
  std::vector<FeedbackFrameValues> feedback;  // from `source_address`, in capture order
  std::vector<io::TimedCanFrame> joystick;    // BJM1 / BJM2 frames, capture time stamps
  std::size_t other_frames = 0;               // anything else
  std::string error;                          // a line that did not parse, or a DBC problem
};

// Decodes a capture: frames whose PGN is one of the DBC's Fb* messages and whose source address
// is `source_address` are decoded through the DBC; BJM1/BJM2 frames are kept as they are.
DecodedCapture DecodeCapture(std::string_view candump_text, const io::DbcDatabase& db,
                             std::uint8_t source_address = 0x80);

// The simulation time at capture time t_ns: from the last feedback frame captured at or before
// t (its simulation time plus the capture time since, at most one cycle time of FbAngles).
// Before the first feedback frame: the first one's simulation time.
std::int64_t SimTimeAt(const DecodedCapture& capture, std::int64_t t_ns);
// The joystick frames with simulation time stamps (SimTimeAt).
std::vector<io::TimedCanFrame> JoystickInSimTime(const DecodedCapture& capture);

// Batches ending in a status frame (whose FbSimTime gives the batch's time).
std::vector<FeedbackBatch> Batches(const DecodedCapture& capture);

// Capture time stamps of one message's frames.
std::vector<std::int64_t> FrameTimes(const DecodedCapture& capture, std::string_view message);
// Their simulation times.
std::vector<std::int64_t> FrameSimTimes(const DecodedCapture& capture, std::string_view message);

// A signal as a time series (simulation time, physical value).
struct Point {
  std::int64_t time_ns;
  double value;
};
std::vector<Point> Series(const DecodedCapture& capture, std::string_view message,
                          std::string_view signal);
// The last value at or before t (NaN when there is none).
double ValueAt(const std::vector<Point>& series, std::int64_t t_ns);

struct IntervalStats {
  std::size_t intervals = 0;
  double median_ms = 0.0;
  double mean_rate_hz = 0.0;      // (count - 1) / (last - first)
  double within_half_period = 0;  // fraction of intervals within period * [0.5, 1.5]
};
IntervalStats Intervals(const std::vector<std::int64_t>& times_ns, double period_ms);

// The command of the joystick frames, classified with the default mapping (docs/can.md).
enum class Command { kNeutral, kSlewRight, kBoomUp, kLower, kOther };
const char* CommandName(Command command);

struct Phase {
  Command command = Command::kNeutral;
  std::int64_t begin_ns = 0;  // the first frame of the phase
  std::int64_t end_ns = 0;    // the first frame of the next phase (last phase: last frame + 20 ms)
  int frames = 0;
};
// Consecutive joystick frames with the same command (the latest BJM1 and BJM2 readings taken
// together); phases shorter than min_duration_ns (a transition seen between BJM1 and BJM2) are
// merged into the next.
std::vector<Phase> JoystickPhases(const std::vector<io::TimedCanFrame>& joystick,
                                  std::int64_t min_duration_ns = 100'000'000);

// liftsim's CSV output (docs/outputs.md): rows by step, columns by name.
struct Csv {
  std::vector<std::string> columns;
  std::map<std::int64_t, std::vector<double>> rows;  // by the "step" column
  std::string error;
  int Column(std::string_view name) const;  // -1 when missing
};
Csv ParseCsv(std::string_view text);

}  // namespace liftsim::qemu_test
