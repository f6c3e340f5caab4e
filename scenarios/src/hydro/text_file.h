#pragma once
// Private to liftsim_scenarios: line-oriented reading of the numeric text files of WAMIT and
// ShipX/VERES, with errors that name the file and the line.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "liftsim/scenarios/hydro/result.h"

namespace liftsim::scenarios::hydro::internal {

// Files larger than this are refused (the largest real databases are tens of MB).
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{512} << 20;

// A whole text file split into lines. LF, CRLF and lone CR all end a line; a final line without
// a terminator counts. Lines are numbered from 1.
class TextFile {
 public:
  static Result<TextFile> Read(const std::string& path);
  // From text in memory (`name` is used in errors).
  static TextFile FromText(std::string text, std::string name);

  const std::string& path() const { return path_; }
  int line_count() const { return static_cast<int>(lines_.size()); }
  // 1 <= number <= line_count().
  std::string_view line(int number) const;

  HydroError Error(int line, std::string message) const {
    return {path_, line, std::move(message)};
  }

 private:
  std::string path_;
  std::string text_;
  std::vector<std::pair<std::size_t, std::size_t>> lines_;  // offset, length (no terminator)
};

// Whitespace-separated tokens (spaces, tabs, and any other ASCII control characters).
std::vector<std::string_view> Tokens(std::string_view line);
bool IsBlank(std::string_view line);

// A finite number spelled as a whole token: optional sign, digits with an optional point, an
// optional exponent with E, e, D or d (Fortran). Nothing else ("nan", "inf", "1.0x", "").
std::optional<double> ParseDouble(std::string_view token);
// A decimal integer token (optional sign) that fits in an int.
std::optional<int> ParseInt(std::string_view token);

// "'tok'" clipped to a readable length, for messages.
std::string Quote(std::string_view token);
// Shortest round-trip text of a number, for messages.
std::string Num(double value);

// The numbers of one line. `expected` tokens must all be numbers; with `allow_trailing` more
// tokens may follow (WAMIT input files allow a comment after the values), otherwise the line must
// hold exactly `expected` tokens. `what` names the values in errors ("PER I J A B").
Result<std::vector<double>> NumbersOnLine(const TextFile& file, int line, int expected,
                                          std::string_view what, bool allow_trailing = false);

// As NumbersOnLine, for a line of integers.
Result<std::vector<int>> IntsOnLine(const TextFile& file, int line, int expected,
                                    std::string_view what, bool allow_trailing = false);

// Checks that `line` exists (1 <= line <= line_count()); the error says what was expected there.
std::optional<HydroError> ExpectLine(const TextFile& file, int line, std::string_view what);

}  // namespace liftsim::scenarios::hydro::internal
