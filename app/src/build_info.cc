#include "build_info.h"

#include "build_id.h"

namespace liftsim::app {

std::string BuildId() {
  return LIFTSIM_BUILD_ID;
}

}  // namespace liftsim::app
