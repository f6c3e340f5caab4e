#include "liftsim/scenarios/validator.h"

#include "liftsim/scenarios/loader.h"

namespace liftsim::scenarios {

std::vector<ScenarioError> ValidateScenarioFile(const std::string& path) {
  return LoadScenarioFile(path).errors;
}

std::vector<ScenarioError> ValidateScenarioText(std::string_view text, std::string_view file_name) {
  return LoadScenarioText(text, file_name).errors;
}

}  // namespace liftsim::scenarios
