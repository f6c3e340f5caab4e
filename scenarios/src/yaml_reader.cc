#include "yaml_reader.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>
#include <utility>

namespace liftsim::scenarios::internal {

namespace {

char Lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool IsPlain(const YAML::Node& node) {
  // yaml-cpp tags plain scalars "?" and quoted ones "!"; explicit !!float / !!int are accepted.
  const std::string& tag = node.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
}

bool IsQuoted(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() == "!";
}

std::string Truncated(const std::string& s) {
  constexpr std::size_t kMax = 40;
  return s.size() <= kMax ? s : s.substr(0, kMax) + "...";
}

// Strips one leading '+' (std::from_chars does not accept it).
std::string_view WithoutPlus(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  return s;
}

// Records where documents start; ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

DocumentScan ScanDocuments(std::string_view text, std::size_t max_documents) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentStarts handler;
  DocumentScan scan;
  while (handler.starts.size() < max_documents && parser.HandleNextDocument(handler)) {
    const std::size_t n = handler.starts.size();
    if (n >= 2 && handler.starts[n - 1].pos == handler.starts[n - 2].pos) {
      scan.stuck = true;
      break;
    }
  }
  scan.starts = std::move(handler.starts);
  return scan;
}

void ErrorSink::Add(const YAML::Mark& mark, std::string key, std::string message) {
  ScenarioError e;
  e.file = file_;
  if (!mark.is_null() && mark.line >= 0) {
    e.line = mark.line + 1;
    e.column = mark.column + 1;
  }
  e.key = std::move(key);
  e.message = std::move(message);
  errors_.push_back(std::move(e));
}

void ErrorSink::AddWithoutPosition(std::string key, std::string message) {
  Add(YAML::Mark::null_mark(), std::move(key), std::move(message));
}

std::vector<ScenarioError> ErrorSink::TakeSorted() {
  std::stable_sort(errors_.begin(), errors_.end(),
                   [](const ScenarioError& a, const ScenarioError& b) {
                     return std::pair(a.line, a.column) < std::pair(b.line, b.column);
                   });
  return std::move(errors_);
}

int EditDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // d[i][j]: distance between a[0, i) and b[0, j).
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i)
    d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j)
    d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = Lower(a[i - 1]) == Lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && Lower(a[i - 1]) == Lower(b[j - 2]) &&
          Lower(a[i - 2]) == Lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 0;
  for (const std::string& c : candidates) {
    const int d = EditDistance(word, c);
    const std::size_t longer = std::max(word.size(), c.size());
    const int allowed = static_cast<int>(std::clamp<std::size_t>(longer / 3, 1, 3));
    bool prefix = word.size() >= 2 && word.size() < c.size();
    for (std::size_t i = 0; prefix && i < word.size(); ++i)
      prefix = Lower(word[i]) == Lower(c[i]);
    if (d > allowed && !prefix) continue;
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "no value";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  if (IsQuoted(node)) return "the quoted string \"" + Truncated(node.Scalar()) + "\"";
  return "'" + Truncated(node.Scalar()) + "'";
}

std::string FormatNumber(double value) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), r.ptr);
}

std::optional<double> ParseNumberText(std::string_view text) {
  const std::string_view s = WithoutPlus(text);
  if (s.empty()) return std::nullopt;
  // from_chars also reads "inf", "nan" and hexadecimal floats with a format flag; only plain
  // decimals start with a digit, a sign or a point.
  const char c = s.front() == '-' && s.size() > 1 ? s[1] : s.front();
  if (!((c >= '0' && c <= '9') || c == '.')) return std::nullopt;
  double value = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<double> ParseNumber(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar() || !IsPlain(node)) return std::nullopt;
  return ParseNumberText(node.Scalar());
}

std::optional<long long> ParseInteger(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar() || !IsPlain(node)) return std::nullopt;
  const std::string_view s = WithoutPlus(node.Scalar());
  long long value = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return value;
}

YAML::Mark MarkOr(const YAML::Node& node, const YAML::Mark& fallback) {
  if (!node.IsDefined() || node.IsNull()) return fallback;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? fallback : m;
}

MapReader::MapReader(ErrorSink* sink, const YAML::Node& node, std::string path,
                     const YAML::Mark& where, std::vector<std::string> known_keys)
    : sink_(sink),
      path_(std::move(path)),
      mark_(MarkOr(node, where)),
      known_(std::move(known_keys)) {
  if (!node.IsDefined() || !node.IsMap()) {
    sink_->Add(mark_, path_, "expected a mapping (key: value lines), got " + Describe(node));
    return;
  }
  valid_ = true;
  for (const auto& pair : node) {
    // Copies: yaml-cpp's iterator hands out proxies, so references into them would dangle.
    const YAML::Node k = pair.first;
    const YAML::Node v = pair.second;
    const YAML::Mark key_mark = MarkOr(k, mark_);
    if (!k.IsScalar()) {
      sink_->Add(key_mark, path_, "keys must be plain names, got " + Describe(k));
      continue;
    }
    const std::string name = k.Scalar();
    if (const auto found = entries_.find(name); found != entries_.end()) {
      const YAML::Mark first = MarkOr(found->second.key, mark_);
      sink_->Add(key_mark, PathOf(name),
                 "duplicate key '" + name + "' (first given at line " +
                     std::to_string(first.line + 1) + ")");
      continue;
    }
    entries_.emplace(name, Entry{k, v});
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      std::string message = "unknown key '" + name + "'";
      const std::string suggestion = ClosestMatch(name, known_);
      if (!suggestion.empty()) {
        message += "; did you mean '" + suggestion + "'?";
      } else {
        message += " (expected one of: ";
        for (std::size_t i = 0; i < known_.size(); ++i) {
          message += (i == 0 ? "" : ", ") + known_[i];
        }
        message += ")";
      }
      sink_->Add(key_mark, PathOf(name), std::move(message));
    }
  }
}

bool MapReader::Has(std::string_view key) const {
  return Find(key) != nullptr;
}

std::string MapReader::PathOf(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const MapReader::Entry* MapReader::Find(std::string_view key) const {
  const auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

YAML::Mark MapReader::MarkOf(std::string_view key) const {
  const Entry* e = Find(key);
  if (e == nullptr) return mark_;
  const YAML::Mark key_mark = MarkOr(e->key, mark_);
  // A mapping or list value usually starts on the next line: point at its key instead.
  if (e->value.IsMap() || e->value.IsSequence()) return key_mark;
  return MarkOr(e->value, key_mark);
}

YAML::Node MapReader::Get(std::string_view key) const {
  const Entry* e = Find(key);
  return e == nullptr ? YAML::Node(YAML::NodeType::Undefined) : e->value;
}

void MapReader::Error(std::string_view key, std::string message) const {
  sink_->Add(MarkOf(key), PathOf(key), std::move(message));
}

void MapReader::Missing(std::string_view key, std::string_view why) const {
  std::string message = "missing required key '" + std::string(key) + "'";
  if (!why.empty()) message += " (" + std::string(why) + ")";
  sink_->Add(mark_, PathOf(key), std::move(message));
}

const MapReader::Entry* MapReader::Lookup(std::string_view key, Need need) const {
  if (!valid_) return nullptr;
  const Entry* e = Find(key);
  if (e == nullptr && need == Need::kRequired) Missing(key);
  return e;
}

void MapReader::TypeError(std::string_view key, const YAML::Node& value,
                          std::string_view expected) const {
  std::string message = "expected " + std::string(expected) + ", got " + Describe(value);
  if (IsQuoted(value) && ParseNumberText(value.Scalar())) {
    message += " (numbers are written without quotes)";
  }
  Error(key, std::move(message));
}

std::optional<double> MapReader::Number(std::string_view key, Need need) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  const auto v = ParseNumber(e->value);
  if (!v) TypeError(key, e->value, "a finite number");
  return v;
}

std::optional<long long> MapReader::Integer(std::string_view key, Need need) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  const auto v = ParseInteger(e->value);
  if (!v) TypeError(key, e->value, "an integer");
  return v;
}

std::optional<std::string> MapReader::String(std::string_view key, Need need) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  if (!e->value.IsScalar()) {
    TypeError(key, e->value, "a string");
    return std::nullopt;
  }
  return e->value.Scalar();
}

std::optional<std::vector<double>> MapReader::Numbers(std::string_view key, Need need,
                                                      std::size_t size) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  const std::string expected = "a list of " + std::to_string(size) + " numbers";
  if (!e->value.IsSequence()) {
    TypeError(key, e->value, expected);
    return std::nullopt;
  }
  if (e->value.size() != size) {
    Error(key, "expected " + expected + ", got " + std::to_string(e->value.size()) +
                   (e->value.size() == 1 ? " item" : " items"));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < size; ++i) {
    const YAML::Node item = e->value[i];
    const auto v = ParseNumber(item);
    if (!v) {
      sink_->Add(MarkOr(item, MarkOf(key)), PathOf(key) + "[" + std::to_string(i) + "]",
                 "expected a finite number, got " + Describe(item));
      ok = false;
      continue;
    }
    out.push_back(*v);
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<MapReader> MapReader::Map(std::string_view key, Need need,
                                        std::vector<std::string> known_keys) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  MapReader child(sink_, e->value, PathOf(key), MarkOf(key), std::move(known_keys));
  if (!child.valid()) return std::nullopt;
  return child;
}

std::optional<YAML::Node> MapReader::List(std::string_view key, Need need) const {
  const Entry* e = Lookup(key, need);
  if (e == nullptr) return std::nullopt;
  if (!e->value.IsSequence()) {
    TypeError(key, e->value, "a list");
    return std::nullopt;
  }
  return e->value;
}

}  // namespace liftsim::scenarios::internal
