#pragma once
// Results of the hydrodynamic database readers: a value or an error that names the file and the
// line. Nothing in liftsim::scenarios::hydro throws to its callers or stops the process on bad
// input; every reader checks what it reads (counts are bounded, numbers must be finite, grids
// complete and consistent) and returns the first problem it finds.

#include <optional>
#include <string>
#include <utility>

namespace liftsim::scenarios::hydro {

struct HydroError {
  std::string file;  // the file the problem is in (may be empty for problems of no one file)
  int line = 0;      // 1-based; 0 when the problem has no single line (missing file, a whole grid)
  std::string message;

  // "file:line: message", "file: message" when line is 0, "message" when file is empty too.
  std::string ToString() const;
};

// Either a value or an error (never both).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}           // NOLINT(google-explicit-constructor)
  Result(HydroError error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }

  // Only when ok().
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

  // Only when !ok().
  const HydroError& error() const { return error_; }

 private:
  std::optional<T> value_;
  HydroError error_;
};

}  // namespace liftsim::scenarios::hydro
