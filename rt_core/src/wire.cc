#include "liftsim/rt_core/wire.h"

#include <algorithm>

namespace liftsim {

double WireTension(const WireModel& wire, double length_m, double length_rate_mps,
                   double unstretched_m, double unstretched_rate_mps) noexcept {
  const double stretch = length_m - unstretched_m;
  if (stretch <= 0.0) return 0.0;
  const double elastic = wire.ea_N / unstretched_m * stretch;
  const double damping = wire.ca_Ns / unstretched_m * (length_rate_mps - unstretched_rate_mps);
  return std::max(0.0, elastic + damping);
}

}  // namespace liftsim
