#include "liftsim/scenarios/scenario.h"

namespace liftsim::scenarios {

std::string ScenarioError::ToString() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  s += message;
  return s;
}

std::string FormatErrors(const std::vector<ScenarioError>& errors) {
  std::string s;
  for (const ScenarioError& e : errors)
    s += e.ToString() + "\n";
  return s;
}

}  // namespace liftsim::scenarios
