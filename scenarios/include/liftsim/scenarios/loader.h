#pragma once
// Loads a scenario file (YAML, format version 1, described in docs/scenarios.md) into an rt_core
// Model. Every error of the file is reported, not only the first: YAML syntax, unknown keys (with
// the closest known key suggested), wrong types, missing required keys, out-of-range values,
// duplicate ids, dangling references, capacity limits and physical sanity checks.

#include <string>
#include <string_view>

#include "liftsim/scenarios/scenario.h"

namespace liftsim::scenarios {

// Reads the file at `path` and loads it; `Scenario::path` is `path`.
LoadResult LoadScenarioFile(const std::string& path);

// Loads scenario text; `file_name` is used in errors and as `Scenario::path`.
LoadResult LoadScenarioText(std::string_view text, std::string_view file_name);

}  // namespace liftsim::scenarios
