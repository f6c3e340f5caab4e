#pragma once
// Tension-only elastic wire ("incompressible spring" of the source papers: force only when
// extended).

#include "liftsim/rt_core/model.h"

namespace liftsim {

// T = max(0, EA/L0 (l - L0) + CA/L0 (dl/dt - dL0/dt)) for l > L0, else 0.
// l: distance between the wire's ends [m]; L0: unstretched (paid-out) length [m].
double WireTension(const WireModel& wire, double length_m, double length_rate_mps,
                   double unstretched_m, double unstretched_rate_mps) noexcept;

// Axial stiffness EA / L0 [N/m].
inline double WireStiffness(const WireModel& wire, double unstretched_m) noexcept {
  return wire.ea_N / unstretched_m;
}

}  // namespace liftsim
