#include "feedback_check.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "liftsim/io/bjm.h"
#include "liftsim/io/candump_log.h"
#include "liftsim/io/j1939.h"

namespace liftsim::qemu_test {
namespace {

std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.remove_suffix(1);
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

std::string Section(std::string_view text, std::string_view name, bool* found) {
  const std::string begin = "BEGIN-" + std::string(name);
  const std::string end = "END-" + std::string(name);
  std::string out;
  bool inside = false;
  *found = false;
  for (std::string_view line : Lines(text)) {
    if (!inside) {
      if (line == begin) inside = true;
      continue;
    }
    if (line == end) {
      *found = true;
      return out;
    }
    out.append(line);
    out.push_back('\n');
  }
  return std::string();
}

DecodedCapture DecodeCapture(std::string_view candump_text, const io::DbcDatabase& db,
                             std::uint8_t source_address) {
  DecodedCapture capture;
  std::map<std::uint32_t, const io::DbcMessage*> feedback_by_pgn;
  std::map<std::string, std::int64_t> count_by_message;
  for (const io::DbcMessage& m : db.messages) {
    if (m.extended() && m.name.starts_with("Fb")) feedback_by_pgn[io::J1939Pgn(m.can_id())] = &m;
  }
  if (feedback_by_pgn.empty()) capture.error = "the DBC has no Fb* messages";
  std::size_t line_number = 0;
  for (std::string_view line : Lines(candump_text)) {
    ++line_number;
    // Kernel messages on the serial console ("[   12.345678] ...") may come between the lines.
    if (line.empty() || line.front() == '[') continue;
    io::TimedCanFrame timed;
    std::string error;
    if (!io::ParseCandumpLine(line, &timed, nullptr, &error)) {
      if (capture.error.empty()) {
        capture.error = "capture line " + std::to_string(line_number) + ": " + error;
      }
      continue;
    }
    const io::CanFrame& f = timed.frame;
    if (!io::IsJ1939Frame(f)) {
      ++capture.other_frames;
      continue;
    }
    const std::uint32_t pgn = io::J1939Pgn(f.id);
    if (pgn == io::kPgnBjm1 || pgn == io::kPgnBjm2) {
      capture.joystick.push_back(timed);
      continue;
    }
    const auto it = feedback_by_pgn.find(pgn);
    if (it == feedback_by_pgn.end() || io::J1939SourceAddress(f.id) != source_address) {
      ++capture.other_frames;
      continue;
    }
    FeedbackFrameValues v;
    v.time_ns = timed.time_ns;
    v.message = it->second->name;
    v.sim_time_ns = count_by_message[v.message]++ * it->second->cycle_time_ms * 1'000'000;
    v.id = f.id;
    v.dlc = f.dlc;
    for (const io::DbcSignal& s : it->second->signals) {
      v.physical[s.name] = io::DecodePhysical(s, f.data);
      v.raw[s.name] = io::DecodeRaw(s, f.data);
    }
    capture.feedback.push_back(std::move(v));
  }
  return capture;
}

std::vector<FeedbackBatch> Batches(const DecodedCapture& capture) {
  std::vector<FeedbackBatch> batches;
  FeedbackBatch current;
  for (const FeedbackFrameValues& v : capture.feedback) {
    current.frames[v.message] = &v;
    if (v.message != "FbStatus") continue;
    current.sim_time_ms = v.raw.at("FbSimTime");
    batches.push_back(current);
    current = FeedbackBatch{};
  }
  return batches;
}

std::vector<std::int64_t> FrameTimes(const DecodedCapture& capture, std::string_view message) {
  std::vector<std::int64_t> t;
  for (const FeedbackFrameValues& v : capture.feedback) {
    if (v.message == message) t.push_back(v.time_ns);
  }
  return t;
}

std::vector<std::int64_t> FrameSimTimes(const DecodedCapture& capture, std::string_view message) {
  std::vector<std::int64_t> t;
  for (const FeedbackFrameValues& v : capture.feedback) {
    if (v.message == message) t.push_back(v.sim_time_ns);
  }
  return t;
}

std::int64_t SimTimeAt(const DecodedCapture& capture, std::int64_t t_ns) {
  const FeedbackFrameValues* last = nullptr;
  for (const FeedbackFrameValues& v : capture.feedback) {
    if (v.message != "FbAngles") continue;
    if (v.time_ns > t_ns) {
      if (last == nullptr) return v.sim_time_ns;
      break;
    }
    last = &v;
  }
  if (last == nullptr) return 0;
  return last->sim_time_ns + std::min<std::int64_t>(t_ns - last->time_ns, 20'000'000);
}

std::vector<io::TimedCanFrame> JoystickInSimTime(const DecodedCapture& capture) {
  std::vector<io::TimedCanFrame> frames = capture.joystick;
  for (io::TimedCanFrame& f : frames)
    f.time_ns = SimTimeAt(capture, f.time_ns);
  return frames;
}

std::vector<Point> Series(const DecodedCapture& capture, std::string_view message,
                          std::string_view signal) {
  std::vector<Point> series;
  for (const FeedbackFrameValues& v : capture.feedback) {
    if (v.message != message) continue;
    const auto it = v.physical.find(std::string(signal));
    if (it != v.physical.end()) series.push_back({v.sim_time_ns, it->second});
  }
  return series;
}

double ValueAt(const std::vector<Point>& series, std::int64_t t_ns) {
  double value = std::nan("");
  for (const Point& p : series) {
    if (p.time_ns > t_ns) break;
    value = p.value;
  }
  return value;
}

IntervalStats Intervals(const std::vector<std::int64_t>& t, double period_ms) {
  IntervalStats s;
  if (t.size() < 2) return s;
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i)
    d.push_back(static_cast<double>(t[i] - t[i - 1]) * 1e-6);
  s.intervals = d.size();
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  s.median_ms = sorted[sorted.size() / 2];
  const double span_s = static_cast<double>(t.back() - t.front()) * 1e-9;
  s.mean_rate_hz = span_s > 0 ? static_cast<double>(d.size()) / span_s : 0.0;
  std::size_t ok = 0;
  for (double x : d) {
    if (x >= 0.5 * period_ms && x <= 1.5 * period_ms) ++ok;
  }
  s.within_half_period = static_cast<double>(ok) / static_cast<double>(d.size());
  return s;
}

const char* CommandName(Command command) {
  switch (command) {
    case Command::kNeutral:
      return "neutral";
    case Command::kSlewRight:
      return "slew right";
    case Command::kBoomUp:
      return "boom up";
    case Command::kLower:
      return "lower the hook";
    case Command::kOther:
      return "other";
  }
  return "?";
}

std::vector<Phase> JoystickPhases(const std::vector<io::TimedCanFrame>& joystick,
                                  std::int64_t min_duration_ns) {
  io::JoystickReading bjm1;
  io::JoystickReading bjm2;
  std::vector<Phase> raw;
  for (const io::TimedCanFrame& timed : joystick) {
    io::JoystickReading r;
    io::DecodeBjm(timed.frame, &r);
    if (io::J1939Pgn(timed.frame.id) == io::kPgnBjm1) {
      bjm1 = r;
    } else {
      bjm2 = r;
    }
    Command c = Command::kOther;
    const auto zero = [](double v) { return std::abs(v) < 0.02; };
    if (bjm1.x > 0.5 && zero(bjm1.y) && zero(bjm2.y)) {
      c = Command::kSlewRight;  // X right: slew clockwise, the slew angle decreases
    } else if (bjm1.y < -0.5 && zero(bjm1.x) && zero(bjm2.y)) {
      c = Command::kBoomUp;  // Y back on BJM1: luff up
    } else if (bjm2.y > 0.5 && zero(bjm1.x) && zero(bjm1.y)) {
      c = Command::kLower;  // Y forward on BJM2: lower the hook, pay out
    } else if (zero(bjm1.x) && zero(bjm1.y) && zero(bjm2.y)) {
      c = Command::kNeutral;
    }
    if (raw.empty() || raw.back().command != c) {
      if (!raw.empty()) raw.back().end_ns = timed.time_ns;
      raw.push_back(Phase{c, timed.time_ns, timed.time_ns, 0});
    }
    ++raw.back().frames;
  }
  if (!raw.empty()) raw.back().end_ns = joystick.back().time_ns + 20'000'000;
  // Merge short transitions into the following phase.
  std::vector<Phase> phases;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Phase p = raw[i];
    if (p.end_ns - p.begin_ns < min_duration_ns && i + 1 < raw.size()) {
      raw[i + 1].begin_ns = p.begin_ns;
      raw[i + 1].frames += p.frames;
      continue;
    }
    if (!phases.empty() && phases.back().command == p.command) {
      phases.back().end_ns = p.end_ns;
      phases.back().frames += p.frames;
      continue;
    }
    phases.push_back(p);
  }
  return phases;
}

int Csv::Column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Csv ParseCsv(std::string_view text) {
  Csv csv;
  const auto split = [](std::string_view line) {
    std::vector<std::string> cells;
    while (true) {
      const std::size_t comma = line.find(',');
      cells.emplace_back(line.substr(0, comma));
      if (comma == std::string_view::npos) break;
      line.remove_prefix(comma + 1);
    }
    return cells;
  };
  bool header = true;
  int step_column = -1;
  for (std::string_view line : Lines(text)) {
    if (line.empty() || line.front() == '[') continue;  // a kernel message (serial console)
    std::vector<std::string> cells = split(line);
    if (header) {
      csv.columns = cells;
      step_column = csv.Column("step");
      header = false;
      if (step_column < 0) {
        csv.error = "no step column";
        return csv;
      }
      continue;
    }
    if (cells.size() != csv.columns.size()) {
      csv.error = "row with " + std::to_string(cells.size()) + " cells, header has " +
                  std::to_string(csv.columns.size());
      return csv;
    }
    std::vector<double> values;
    for (const std::string& c : cells)
      values.push_back(std::strtod(c.c_str(), nullptr));
    csv.rows[std::llround(values[static_cast<std::size_t>(step_column)])] = std::move(values);
  }
  if (header) csv.error = "empty CSV";
  return csv;
}

}  // namespace liftsim::qemu_test
