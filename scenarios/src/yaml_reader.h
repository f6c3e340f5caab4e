#pragma once
// Private to liftsim_scenarios (yaml-cpp stays out of the public headers): strict, error-collecting
// access to a parsed YAML document. Nothing here throws or stops at the first problem: every
// reader reports what is wrong to an ErrorSink and returns std::nullopt (or a default), so a
// whole file is checked in one pass.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "liftsim/scenarios/scenario.h"

namespace liftsim::scenarios::internal {

// Collects the errors of one file. yaml-cpp marks are 0-based; errors are 1-based.
class ErrorSink {
 public:
  explicit ErrorSink(std::string file) : file_(std::move(file)) {}

  // A null mark (yaml-cpp's Mark::null_mark()) gives an error without position.
  void Add(const YAML::Mark& mark, std::string key, std::string message);
  void AddWithoutPosition(std::string key, std::string message);

  std::size_t count() const { return errors_.size(); }
  const std::string& file() const { return file_; }
  // The errors in file order (stable sort by line, then column; errors without position first).
  std::vector<ScenarioError> TakeSorted();

 private:
  std::string file_;
  std::vector<ScenarioError> errors_;
};

// Optimal string alignment distance (insertions, deletions, substitutions and transpositions of
// adjacent characters count 1), ignoring ASCII case.
int EditDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a likely typo (a small edit
// distance, or `word` is a prefix of the candidate, as in `dt` for `dt_s`); empty if none is.
std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

// What a node is, for "expected X, got Y" messages: "a mapping", "a list", "no value",
// "'abc'", "the quoted string \"30\"".
std::string Describe(const YAML::Node& node);

// Shortest text that reads back as the same double ("0.001", "2.6e+08").
std::string FormatNumber(double value);

// A finite number from a plain (unquoted) scalar: YAML 1.2 core schema decimal or exponent
// notation with an optional sign. Empty for anything else (quoted strings, `.inf`, `0x10`, ...).
std::optional<double> ParseNumber(const YAML::Node& node);
// The same for text.
std::optional<double> ParseNumberText(std::string_view text);
// A decimal integer from a plain scalar.
std::optional<long long> ParseInteger(const YAML::Node& node);

// The start of each YAML document of `text`, at most `max_documents` of them, found by a parse
// that builds no nodes. Throws YAML::ParserException on syntax errors. `stuck` is set when the
// parser stops advancing: yaml-cpp 0.7 returns the same empty document forever for a stray flow
// indicator such as "," at the top level (YAML::LoadAll never returns on such text); the
// position is then in `starts.back()`.
struct DocumentScan {
  std::vector<YAML::Mark> starts;
  bool stuck = false;
};
DocumentScan ScanDocuments(std::string_view text, std::size_t max_documents);

enum class Need { kRequired, kOptional };

// A mapping with a fixed set of known keys. Construction reports a node that is not a mapping,
// non-scalar and duplicate keys, and unknown keys (suggesting the closest known key). The typed
// readers report missing required keys and wrong types. Errors name the dotted key path.
class MapReader {
 public:
  // `path` is the dotted path of the mapping itself ("" for the document, "cranes[0]", ...);
  // `where` is the position to report when `node` has none (an absent or empty value).
  MapReader(ErrorSink* sink, const YAML::Node& node, std::string path, const YAML::Mark& where,
            std::vector<std::string> known_keys);

  bool valid() const { return valid_; }
  bool Has(std::string_view key) const;
  const std::string& path() const { return path_; }
  ErrorSink* sink() const { return sink_; }
  YAML::Mark mark() const { return mark_; }

  // "path.key", or "key" at the top.
  std::string PathOf(std::string_view key) const;
  // Position of the key's value when it is a scalar, else of the key itself (empty values, and
  // mappings and lists, which usually start on the next line); of the mapping when the key is
  // absent.
  YAML::Mark MarkOf(std::string_view key) const;
  // The value (an undefined node when absent).
  YAML::Node Get(std::string_view key) const;

  // Reports `message` at the key's value with the key's path.
  void Error(std::string_view key, std::string message) const;

  // Typed readers. A required key that is absent is reported as missing. An optional key that
  // is absent returns std::nullopt without error. A value of the wrong type is reported and
  // returns std::nullopt.
  std::optional<double> Number(std::string_view key, Need need) const;
  std::optional<long long> Integer(std::string_view key, Need need) const;
  std::optional<std::string> String(std::string_view key, Need need) const;
  // A list of exactly `size` numbers.
  std::optional<std::vector<double>> Numbers(std::string_view key, Need need,
                                             std::size_t size) const;
  // A nested mapping with its own known keys.
  std::optional<MapReader> Map(std::string_view key, Need need,
                               std::vector<std::string> known_keys) const;
  // A list (sequence) node.
  std::optional<YAML::Node> List(std::string_view key, Need need) const;

  // Reports the key as missing (for keys required only in some combinations).
  void Missing(std::string_view key, std::string_view why = {}) const;

 private:
  struct Entry {
    YAML::Node key;
    YAML::Node value;
  };
  const Entry* Find(std::string_view key) const;
  // The entry if present, reporting it as missing when required.
  const Entry* Lookup(std::string_view key, Need need) const;
  void TypeError(std::string_view key, const YAML::Node& value, std::string_view expected) const;

  ErrorSink* sink_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<std::string> known_;
  std::map<std::string, Entry, std::less<>> entries_;
  bool valid_ = false;
};

// Position of a node, or `fallback` when the node has none (empty values).
YAML::Mark MarkOr(const YAML::Node& node, const YAML::Mark& fallback);

}  // namespace liftsim::scenarios::internal
