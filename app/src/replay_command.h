#pragma once

#include <string>

namespace liftsim::app {

// `liftsim replay info FILE [--json]`: channels, schemas, message counts and time range.
// Returns 0, or 2 with a one-line reason when the file cannot be read.
int ReplayInfoCommand(const std::string& path, bool json);

}  // namespace liftsim::app
