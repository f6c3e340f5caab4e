#pragma once

#include <string>

namespace liftsim::app {

// `liftsim validate FILE`: prints every error (file:line:column: key: message) and returns 2, or
// prints a one-line summary of the model and returns 0.
int ValidateCommand(const std::string& path);

}  // namespace liftsim::app
