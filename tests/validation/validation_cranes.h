#pragma once
// Cranes shared by the validation tests: the default scenario's 30 m pedestal boom crane
// (scenarios/osv_lift_in_air.yaml) and a shipyard goliath crane, each holding payload 0 on 64 mm
// wire rope (EA 2.6e8 N, strain damping 0.02 s).

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/rigging/rigging_builders.h"

namespace liftsim::validation {

// vessel_index -1: on a fixed base at base_p (in W); else on that vessel at base_p (in V).
inline CraneModel PedestalCrane(int vessel_index, const Vec3& base_p) {
  CraneModel c;
  c.id = "crane";
  c.vessel_index = vessel_index;
  c.X_VC.p_AB = base_p;
  c.p_CF = Vec3(1.5, 0.0, 4.0);
  c.boom_length_m = 30.0;
  c.slew = {0.1, 0.1, 0.0, 0.0, false};
  c.luff = {0.05, 0.05, 0.1, 1.5, true};
  // The single wire to the top centre of a 2 m high payload.
  c.rigging = rigging::MakeSingleWireRigging(rigging::MakeWinch(0.5, 0.5, 2.0, 200.0), 2.6e8,
                                             0.02 * 2.6e8, Vec3(0.0, 0.0, 1.0));
  c.payload_index = 0;
  return c;
}

// A goliath (gantry) crane on rails along x at base_p (fixed, or on that vessel): span 60 m,
// trolley 50 m above the rails, a 400 t girder (6 x 8 m section) on two 150 t legs, a 60 t
// trolley whose hoist rope leaves 1.5 m below its frame; the same single wire to payload 0.
inline CraneModel GoliathCrane(int vessel_index, const Vec3& base_p) {
  CraneModel c;
  c.id = "goliath";
  c.kind = CraneKind::kGantry;
  c.vessel_index = vessel_index;
  c.X_VC.p_AB = base_p;
  GantryGeometry& g = c.gantry;
  g.span_m = 60.0;
  g.height_m = 50.0;
  g.girder_mass_kg = 400e3;
  g.girder_width_m = 6.0;
  g.girder_depth_m = 8.0;
  g.leg_mass_kg = 150e3;
  g.leg_width_m = 4.0;
  g.trolley = {60e3, Vec3(10.0, 8.0, 4.0), Vec3(0.0, 0.0, 2.0)};
  g.p_hoist_m = Vec3(0.0, 0.0, -1.5);
  c.travel = {0.5, 0.2, -100.0, 100.0, true};
  c.trolley = {0.5, 0.2, -25.0, 25.0, true};
  c.rigging = rigging::MakeSingleWireRigging(rigging::MakeWinch(0.5, 0.5, 2.0, 200.0), 2.6e8,
                                             0.02 * 2.6e8, Vec3(0.0, 0.0, 1.0));
  c.payload_index = 0;
  return c;
}

}  // namespace liftsim::validation
