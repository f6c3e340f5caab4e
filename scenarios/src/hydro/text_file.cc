#include "text_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

namespace liftsim::scenarios::hydro {

std::string HydroError::ToString() const {
  if (file.empty()) return message;
  if (line <= 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

namespace internal {

Result<TextFile> TextFile::Read(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return HydroError{path, 0, "no such file"};
  if (!std::filesystem::is_regular_file(status)) return HydroError{path, 0, "not a regular file"};
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return HydroError{path, 0, "cannot read the file size: " + ec.message()};
  if (size > kMaxFileBytes) {
    return HydroError{path, 0,
                      "file too large (" + std::to_string(size) + " bytes, the limit is " +
                          std::to_string(kMaxFileBytes) + ")"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return HydroError{path, 0, "cannot open the file"};
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    return HydroError{path, 0, "cannot read the whole file"};
  }
  return FromText(std::move(text), path);
}

TextFile TextFile::FromText(std::string text, std::string name) {
  TextFile file;
  file.path_ = std::move(name);
  file.text_ = std::move(text);
  const std::string& t = file.text_;
  std::size_t start = 0;
  std::size_t i = 0;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '\n' || c == '\r') {
      file.lines_.emplace_back(start, i - start);
      if (c == '\r' && i + 1 < t.size() && t[i + 1] == '\n') ++i;
      ++i;
      start = i;
    } else {
      ++i;
    }
  }
  if (start < t.size()) file.lines_.emplace_back(start, t.size() - start);
  return file;
}

std::string_view TextFile::line(int number) const {
  const auto& [offset, length] = lines_[static_cast<std::size_t>(number - 1)];
  return std::string_view(text_).substr(offset, length);
}

namespace {
bool IsSpace(char c) {
  return static_cast<unsigned char>(c) <= 32;
}
}  // namespace

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsSpace(line[i]))
      ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool IsBlank(std::string_view line) {
  for (char c : line) {
    if (!IsSpace(c)) return false;
  }
  return true;
}

std::optional<double> ParseDouble(std::string_view token) {
  if (token.empty() || token.size() > 64) return std::nullopt;
  // Validate the shape first: [+-] digits [. digits] [(E|e|D|d) [+-] digits], at least one digit
  // in the mantissa. from_chars would accept "inf", "nan" and hexadecimal forms otherwise.
  char buffer[65];
  std::size_t n = 0;
  std::size_t i = 0;
  if (token[i] == '+' || token[i] == '-') {
    if (token[i] == '-') buffer[n++] = '-';
    ++i;
  }
  int mantissa_digits = 0;
  while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
    buffer[n++] = token[i++];
    ++mantissa_digits;
  }
  if (i < token.size() && token[i] == '.') {
    buffer[n++] = token[i++];
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
      buffer[n++] = token[i++];
      ++mantissa_digits;
    }
  }
  if (mantissa_digits == 0) return std::nullopt;
  if (i < token.size()) {
    const char e = token[i];
    if (e != 'E' && e != 'e' && e != 'D' && e != 'd') return std::nullopt;
    buffer[n++] = 'e';
    ++i;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) buffer[n++] = token[i++];
    int exponent_digits = 0;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
      buffer[n++] = token[i++];
      ++exponent_digits;
    }
    if (exponent_digits == 0 || i != token.size()) return std::nullopt;
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(buffer, buffer + n, value);
  if (ec != std::errc() || ptr != buffer + n || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> ParseInt(std::string_view token) {
  if (token.empty() || token.size() > 12) return std::nullopt;
  std::size_t start = 0;
  if (token[0] == '+') start = 1;
  int value = 0;
  const char* first = token.data() + start;
  const char* last = token.data() + token.size();
  if (first == last) return std::nullopt;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::string Quote(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  if (token.size() > kMax) {
    out += std::string(token.substr(0, kMax));
    out += "...";
  } else {
    out += std::string(token);
  }
  out += "'";
  return out;
}

std::string Num(double value) {
  char buffer[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

namespace {

std::string Ordinal(std::size_t i) {
  return std::to_string(i + 1);
}

template <typename T, typename Parse>
Result<std::vector<T>> ValuesOnLine(const TextFile& file, int line, int expected,
                                    std::string_view what, bool allow_trailing, Parse parse,
                                    const char* kind) {
  if (auto missing = ExpectLine(file, line, what)) return *missing;
  const auto tokens = Tokens(file.line(line));
  const auto want = static_cast<std::size_t>(expected);
  if (tokens.size() < want || (!allow_trailing && tokens.size() != want)) {
    return file.Error(line, "expected " + std::to_string(expected) + " " + kind + " (" +
                                std::string(what) + "), found " + std::to_string(tokens.size()) +
                                (tokens.size() == 1 ? " token" : " tokens"));
  }
  std::vector<T> values;
  values.reserve(want);
  for (std::size_t i = 0; i < want; ++i) {
    const auto v = parse(tokens[i]);
    if (!v) {
      return file.Error(line, Quote(tokens[i]) + " (token " + Ordinal(i) + " of " +
                                  std::string(what) + ") is not " +
                                  (kind[0] == 'n' ? "a finite number" : "an integer"));
    }
    values.push_back(*v);
  }
  return values;
}

}  // namespace

Result<std::vector<double>> NumbersOnLine(const TextFile& file, int line, int expected,
                                          std::string_view what, bool allow_trailing) {
  return ValuesOnLine<double>(file, line, expected, what, allow_trailing, ParseDouble, "numbers");
}

Result<std::vector<int>> IntsOnLine(const TextFile& file, int line, int expected,
                                    std::string_view what, bool allow_trailing) {
  return ValuesOnLine<int>(file, line, expected, what, allow_trailing, ParseInt, "integers");
}

std::optional<HydroError> ExpectLine(const TextFile& file, int line, std::string_view what) {
  if (line >= 1 && line <= file.line_count()) return std::nullopt;
  return file.Error(line, "unexpected end of file (the file has " +
                              std::to_string(file.line_count()) + " lines): expected " +
                              std::string(what));
}

}  // namespace internal
}  // namespace liftsim::scenarios::hydro
