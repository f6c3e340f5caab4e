#pragma once
// Validation of scenario files for `liftsim validate FILE`: the loader's checks, without keeping
// the model. An empty result means the file loads.

#include <string>
#include <string_view>
#include <vector>

#include "liftsim/scenarios/scenario.h"

namespace liftsim::scenarios {

// Every error of the file at `path`, in file order; empty when it is a valid scenario.
std::vector<ScenarioError> ValidateScenarioFile(const std::string& path);

// The same for text; `file_name` is used in the errors.
std::vector<ScenarioError> ValidateScenarioText(std::string_view text, std::string_view file_name);

}  // namespace liftsim::scenarios
