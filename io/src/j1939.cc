#include "liftsim/io/j1939.h"

namespace liftsim::io {

const char* JoystickPgnName(std::uint32_t pgn) {
  switch (pgn) {
    case kPgnBjm1:
      return "BJM1";
    case kPgnEjm1:
      return "EJM1";
    case kPgnBjm2:
      return "BJM2";
    case kPgnBjm3:
      return "BJM3";
    default:
      return nullptr;
  }
}

}  // namespace liftsim::io
