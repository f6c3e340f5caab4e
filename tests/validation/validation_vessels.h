#pragma once
// Vessels shared by the validation tests: the default scenario's 82.8 m box OSV
// (scenarios/osv_lift_in_air.yaml's hull, CoG 1.3 m above the waterline: box GMt 0.82 m).

#include "liftsim/rt_core/box_hull.h"

namespace liftsim::validation {

// The box OSV with the same damping ratio in every DOF and soft moorings.
inline BoxVesselSpec BoxOsv(double damping_ratio) {
  BoxVesselSpec s;
  s.id = "osv";
  s.hull = {82.8, 19.2, 6.0, 8.0};
  s.p_VG = Vec3(0.0, 0.0, 1.3);
  s.radii_of_gyration_m = Vec3(6.72, 20.7, 20.7);
  s.damping_ratio = Vec6::Constant(damping_ratio);
  s.mooring_stiffness = Vec3(5e4, 5e4, 5e8);
  return s;
}

}  // namespace liftsim::validation
