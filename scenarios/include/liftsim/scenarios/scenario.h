#pragma once
// A loaded scenario: the rt_core Model built from a scenario file, and the file's text (recorded
// with every session, so that a recording can be re-simulated from exactly the same input).

#include <optional>
#include <string>
#include <vector>

#include "liftsim/rt_core/model.h"

namespace liftsim::scenarios {

// The scenario file format version this build reads (`liftsim_scenario: 1`).
inline constexpr int kScenarioFormatVersion = 1;
// Ids of vessels, cranes and payloads: 1..kMaxIdLength characters of [A-Za-z0-9_-].
inline constexpr int kMaxIdLength = 31;

struct Scenario {
  liftsim::Model model;  // finalised (FinalizeModel succeeded)
  std::string path;      // the file it was loaded from (the file name given for text)
  std::string text;      // the file's full text, byte for byte
  std::string description;
};

// One problem found in a scenario file. line and column are 1-based; 0 when the problem has no
// position (the file cannot be read, or the built model is inconsistent as a whole).
struct ScenarioError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  // dotted path of the offending key, e.g. "cranes[0].wire.ea_N"; may be empty
  std::string message;

  // "file:line:column: key: message"; the position is left out when line is 0 and the key when
  // it is empty ("file: message").
  std::string ToString() const;
};

// Either a scenario or every error found in the file (never both).
struct LoadResult {
  std::optional<Scenario> scenario;
  std::vector<ScenarioError> errors;

  bool ok() const { return scenario.has_value(); }
};

// One ToString() line per error, each ending in '\n'.
std::string FormatErrors(const std::vector<ScenarioError>& errors);

}  // namespace liftsim::scenarios
