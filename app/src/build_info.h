#pragma once

#include <string>

namespace liftsim::app {

// "liftsim <version> (<git describe>)", fixed at configure time.
std::string BuildId();

}  // namespace liftsim::app
