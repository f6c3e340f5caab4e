#include "liftsim/io/candump_log.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace liftsim::io {
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool IsBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// Splits off the next blank-separated token.
std::string_view NextToken(std::string_view* rest) {
  std::size_t i = 0;
  while (i < rest->size() && IsBlank((*rest)[i]))
    ++i;
  std::size_t j = i;
  while (j < rest->size() && !IsBlank((*rest)[j]))
    ++j;
  std::string_view token = rest->substr(i, j - i);
  rest->remove_prefix(j);
  return token;
}

bool ParseDecimal(std::string_view s, std::int64_t max, std::int64_t* value) {
  if (s.empty()) return false;
  std::int64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    if (v > (max - (c - '0')) / 10) return false;
    v = v * 10 + (c - '0');
  }
  *value = v;
  return true;
}

bool ParseTime(std::string_view token, std::int64_t* time_ns, std::string* error) {
  const std::size_t dot = token.find('.');
  if (token.size() < 4 || token.front() != '(' || token.back() != ')' ||
      dot == std::string_view::npos) {
    *error = "expected a time stamp (<sec>.<usec>), got '" + std::string(token) + "'";
    return false;
  }
  const std::string_view sec_text = token.substr(1, dot - 1);
  const std::string_view usec_text = token.substr(dot + 1, token.size() - dot - 2);
  std::int64_t sec = 0;
  std::int64_t usec = 0;
  // Seconds are limited so that sec * 1e9 fits an int64 (until the year 2262).
  if (!ParseDecimal(sec_text, 9'000'000'000, &sec) || usec_text.size() != 6 ||
      !ParseDecimal(usec_text, 999'999, &usec)) {
    *error = "bad time stamp '" + std::string(token) +
             "' (expected (<sec>.<usec>) with 6 digits of microseconds)";
    return false;
  }
  *time_ns = sec * 1'000'000'000 + usec * 1'000;
  return true;
}

bool ParseId(std::string_view text, CanFrame* frame, std::string* error) {
  std::uint32_t value = 0;
  for (char c : text) {
    const int h = HexValue(c);
    if (h < 0) {
      *error = "bad CAN id '" + std::string(text) + "' (not hexadecimal)";
      return false;
    }
    value = (value << 4) | static_cast<std::uint32_t>(h);
  }
  if (text.size() == 3) {
    if (value > kCanSffMask) {
      *error = "11-bit CAN id " + std::string(text) + " is larger than 7FF";
      return false;
    }
    frame->id = value;
    return true;
  }
  if (text.size() == 8) {
    if ((value & kCanErrFlag) != 0) {
      frame->error = true;
      frame->id = value & kCanErrMask;
    } else if (value > kCanEffMask) {
      *error = "29-bit CAN id " + std::string(text) + " is larger than 1FFFFFFF";
      return false;
    } else {
      frame->extended = true;
      frame->id = value;
    }
    return true;
  }
  *error =
      "CAN id '" + std::string(text) + "' must have 3 hex digits (11-bit) or 8 hex digits (29-bit)";
  return false;
}

bool ParseData(std::string_view text, CanFrame* frame, std::string* error) {
  if (!text.empty() && (text[0] == 'R' || text[0] == 'r')) {
    frame->remote = true;
    if (text.size() == 1) return true;
    if (text.size() == 2 && text[1] >= '0' && text[1] <= '8') {
      frame->dlc = static_cast<std::uint8_t>(text[1] - '0');
      return true;
    }
    *error = "bad remote frame length '" + std::string(text) + "' (expected R or R0..R8)";
    return false;
  }
  std::uint8_t n = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '.') {
      ++i;
      continue;
    }
    if (text[i] == '_') {
      *error = "DLC code '" + std::string(text.substr(i)) +
               "' (len8_dlc above 8) is not supported (classic CAN, 0..8 bytes)";
      return false;
    }
    if (i + 1 >= text.size() || HexValue(text[i]) < 0 || HexValue(text[i + 1]) < 0) {
      *error = "bad data '" + std::string(text) + "' (expected pairs of hex digits)";
      return false;
    }
    if (n == kCanMaxDlc) {
      *error = "data '" + std::string(text) + "' is longer than 8 bytes";
      return false;
    }
    frame->data[n++] = static_cast<std::uint8_t>(HexValue(text[i]) * 16 + HexValue(text[i + 1]));
    i += 2;
  }
  frame->dlc = n;
  return true;
}

}  // namespace

bool ParseCandumpLine(std::string_view line, TimedCanFrame* frame, std::string* iface,
                      std::string* error) {
  std::string_view rest = line;
  const std::string_view time_token = NextToken(&rest);
  const std::string_view iface_token = NextToken(&rest);
  const std::string_view frame_token = NextToken(&rest);
  const std::string_view extra = NextToken(&rest);
  const std::string_view more = NextToken(&rest);
  TimedCanFrame parsed;
  if (!ParseTime(time_token, &parsed.time_ns, error)) return false;
  if (iface_token.empty() || frame_token.empty()) {
    *error = "expected '(<sec>.<usec>) <iface> <id>#<data>'";
    return false;
  }
  if (!more.empty() || !(extra.empty() || extra == "R" || extra == "T")) {
    *error = "unexpected text after the frame: '" + std::string(extra) + "'";
    return false;
  }
  const std::size_t hash = frame_token.find('#');
  if (hash == std::string_view::npos) {
    *error = "expected <id>#<data>, got '" + std::string(frame_token) + "'";
    return false;
  }
  if (frame_token.substr(hash).starts_with("##")) {
    *error = "CAN FD frame '" + std::string(frame_token) +
             "' is not supported (liftsim handles classic CAN only)";
    return false;
  }
  if (!ParseId(frame_token.substr(0, hash), &parsed.frame, error)) return false;
  if (!ParseData(frame_token.substr(hash + 1), &parsed.frame, error)) return false;
  *frame = parsed;
  if (iface != nullptr) *iface = std::string(iface_token);
  return true;
}

CandumpLog ParseCandumpText(std::string_view text, std::string_view name) {
  CandumpLog log;
  std::size_t line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    std::size_t first = 0;
    while (first < line.size() && IsBlank(line[first]))
      ++first;
    if (first == line.size() || line[first] == '#') continue;
    TimedCanFrame frame;
    std::string error;
    if (!ParseCandumpLine(line, &frame, nullptr, &error)) {
      log.frames.clear();
      log.error = std::string(name) + ":" + std::to_string(line_number) + ": " + error;
      return log;
    }
    log.frames.push_back(frame);
  }
  return log;
}

CandumpLog LoadCandumpLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CandumpLog log;
    log.error = path + ": cannot open the candump log";
    return log;
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) {
    CandumpLog log;
    log.error = path + ": read error";
    return log;
  }
  return ParseCandumpText(content.str(), path);
}

std::string FormatCandumpLine(const TimedCanFrame& timed, std::string_view iface) {
  const CanFrame& frame = timed.frame;
  const std::int64_t t_us = timed.time_ns > 0 ? timed.time_ns / 1000 : 0;
  char buf[96];
  int n =
      std::snprintf(buf, sizeof buf, "(%010lld.%06lld) ", static_cast<long long>(t_us / 1'000'000),
                    static_cast<long long>(t_us % 1'000'000));
  std::string line(buf, static_cast<std::size_t>(n));
  line.append(iface);
  if (frame.extended || frame.error) {
    n = std::snprintf(
        buf, sizeof buf, " %08X#",
        static_cast<unsigned>((frame.id & kCanEffMask) | (frame.error ? kCanErrFlag : 0U)));
  } else {
    n = std::snprintf(buf, sizeof buf, " %03X#", static_cast<unsigned>(frame.id & kCanSffMask));
  }
  line.append(buf, static_cast<std::size_t>(n));
  const std::uint8_t dlc = frame.dlc > kCanMaxDlc ? kCanMaxDlc : frame.dlc;
  if (frame.remote) {
    line.push_back('R');
    if (dlc > 0) line.push_back(static_cast<char>('0' + dlc));
    return line;
  }
  for (std::uint8_t i = 0; i < dlc; ++i) {
    n = std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(frame.data[i]));
    line.append(buf, static_cast<std::size_t>(n));
  }
  return line;
}

}  // namespace liftsim::io
