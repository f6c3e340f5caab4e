#pragma once
// candump log files (`candump -L`, replayed by `canplayer`), one frame a line:
//   (<sec>.<usec>) <iface> <id>#<hexdata>     e.g. (1699999999.123456) vcan0
//   0CFDD633#107D0100FF400000
// <id> is 3 hex digits for an 11-bit id, 8 for a 29-bit id (8 digits with the CAN_ERR_FLAG bit,
// 0x20000000, for an error frame). <hexdata> is 0..8 bytes, two hex digits each, optionally
// separated by '.'. `<id>#R` is a remote frame, `<id>#R<n>` one requesting n bytes. CAN FD
// (`<id>##<flags><data>`) and DLCs above 8 (`_<dlc>`) are rejected. An optional trailing `R`
// or `T` (direction, `candump -x`) is accepted and ignored. Empty lines and lines starting with
// '#' (comments in hand-written logs) are skipped.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "liftsim/io/can_frame.h"

namespace liftsim::io {

// Parses one line (without the newline); time_ns = sec * 1e9 + usec * 1e3. On failure returns
// false and a one-line reason in *error (without file or line). iface may be null.
bool ParseCandumpLine(std::string_view line, TimedCanFrame* frame, std::string* iface,
                      std::string* error);

struct CandumpLog {
  std::vector<TimedCanFrame> frames;  // in file order
  std::string error;                  // empty on success: "FILE:LINE: what is wrong"
  bool ok() const { return error.empty(); }
};

// Parses a whole log held in memory; `name` prefixes error messages (the file name).
CandumpLog ParseCandumpText(std::string_view text, std::string_view name);
// Reads and parses a log file. Stops at the first bad line.
CandumpLog LoadCandumpLog(const std::string& path);

// One log line as `candump -L` writes it, without a newline: time as (%010lld.%06lld) with the
// nanoseconds truncated to microseconds (negative times are written as 0), ids as 3 or 8
// uppercase hex digits, data as uppercase hex.
std::string FormatCandumpLine(const TimedCanFrame& frame, std::string_view iface);

}  // namespace liftsim::io
