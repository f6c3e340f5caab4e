#include "liftsim/rt_core/crane/crane_builders.h"

#include <cmath>

namespace liftsim::crane {
namespace {

bool Positive(double x) {
  return std::isfinite(x) && x > 0.0;
}

std::string CheckBox(const std::string& what, const BoxPart& b, bool mass_required) {
  if (!std::isfinite(b.mass_kg) || b.mass_kg < 0.0 || (mass_required && b.mass_kg <= 0.0))
    return what + ": mass must be " + (mass_required ? "positive" : "non-negative");
  if (b.mass_kg > 0.0 &&
      !(Positive(b.size_m.x()) && Positive(b.size_m.y()) && Positive(b.size_m.z())))
    return what + ": box sizes must be positive";
  if (!b.p_center_m.allFinite()) return what + ": centre must be finite";
  return {};
}

// A massless beam is allowed (the prescribed-motion algorithms take it; ForwardDynamics needs
// mass on every moving body).
std::string CheckBeam(const std::string& what, const BeamPart& b) {
  if (!Positive(b.length_m)) return what + ": length must be positive";
  if (!std::isfinite(b.mass_kg) || b.mass_kg < 0.0) return what + ": mass must be non-negative";
  if (b.mass_kg > 0.0 && (!Positive(b.width_m) || !Positive(b.depth_m)))
    return what + ": section must be positive";
  return {};
}

SpatialTransform Placement(const Vec3& p) {
  return {Mat3::Identity(), p};
}

}  // namespace

// I = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2) about the centre.
SpatialInertia BoxInertia(const BoxPart& box) noexcept {
  const double a2 = box.size_m.x() * box.size_m.x();
  const double b2 = box.size_m.y() * box.size_m.y();
  const double c2 = box.size_m.z() * box.size_m.z();
  const double k = box.mass_kg / 12.0;
  const Vec3 diag(k * (b2 + c2), k * (a2 + c2), k * (a2 + b2));
  return {box.mass_kg, box.p_center_m, diag.asDiagonal()};
}

SpatialInertia BeamInertia(const BeamPart& beam) noexcept {
  return BoxInertia({beam.mass_kg, Vec3(beam.length_m, beam.width_m, beam.depth_m),
                     Vec3(0.5 * beam.length_m, 0.0, 0.0)});
}

std::string BuildBoomCrane(const BoomCraneParams& p, CraneTree* tree) {
  *tree = CraneTree{};
  tree->id = p.id;
  const std::string who = "boom crane '" + p.id + "': ";
  if (std::string e = CheckBox("house", p.house, false); !e.empty()) return who + e;
  if (std::string e = CheckBox("counterweight", p.counterweight, false); !e.empty()) return who + e;
  if (std::string e = CheckBeam("boom", p.boom); !e.empty()) return who + e;
  if (p.has_jib)
    if (std::string e = CheckBeam("jib", p.jib); !e.empty()) return who + e;
  if (!p.p_CF.allFinite() || !p.X_VC.p_AB.allFinite()) return who + "positions must be finite";
  if (std::abs(p.X_VC.q_AB.norm() - 1.0) > 1e-6) return who + "X_VC rotation is not unit";

  std::string error;
  const SpatialTransform X_VC{p.X_VC.q_AB.normalized().toRotationMatrix(), p.X_VC.p_AB};
  const int house = AddBody(
      tree, {"house", -1, JointType::kRevolute, Vec3::UnitZ(), X_VC, BoxInertia(p.house), -1},
      &error);
  if (house < 0) return who + error;
  if (p.counterweight.mass_kg > 0.0) {
    if (AddBody(tree,
                {"counterweight",
                 house,
                 JointType::kFixed,
                 Vec3::UnitZ(),
                 {},
                 BoxInertia(p.counterweight),
                 -1},
                &error) < 0)
      return who + error;
  }
  const int boom = AddBody(tree,
                           {"boom", house, JointType::kRevolute, -Vec3::UnitY(), Placement(p.p_CF),
                            BeamInertia(p.boom), -1},
                           &error);
  if (boom < 0) return who + error;
  const Vec3 p_boom_tip(p.boom.length_m, 0.0, 0.0);
  if (AddSite(tree, {"boom_tip", boom, p_boom_tip}, &error) < 0) return who + error;
  if (p.has_jib) {
    const int jib = AddBody(tree,
                            {"jib", boom, JointType::kRevolute, -Vec3::UnitY(),
                             Placement(p_boom_tip), BeamInertia(p.jib), -1},
                            &error);
    if (jib < 0) return who + error;
    const Vec3 p_jib_tip(p.jib.length_m, 0.0, 0.0);
    if (AddSite(tree, {"jib_tip", jib, p_jib_tip}, &error) < 0) return who + error;
    if (AddSite(tree, {"hoist", jib, p_jib_tip}, &error) < 0) return who + error;
  } else {
    if (AddSite(tree, {"hoist", boom, p_boom_tip}, &error) < 0) return who + error;
  }
  return ValidateCraneTree(*tree);
}

std::string BuildGantryCrane(const GantryCraneParams& p, CraneTree* tree) {
  *tree = CraneTree{};
  tree->id = p.id;
  const std::string who = "gantry crane '" + p.id + "': ";
  if (!Positive(p.span_m) || !Positive(p.height_m)) return who + "span and height must be positive";
  // Massless parts are allowed, as for the boom crane (prescribed motion takes them).
  if (!std::isfinite(p.girder_mass_kg) || p.girder_mass_kg < 0.0 ||
      (p.girder_mass_kg > 0.0 && (!Positive(p.girder_width_m) || !Positive(p.girder_depth_m))))
    return who + "girder mass must be non-negative and its section positive";
  if (!std::isfinite(p.leg_mass_kg) || p.leg_mass_kg < 0.0 ||
      (p.leg_mass_kg > 0.0 && !Positive(p.leg_width_m)))
    return who + "leg mass must be non-negative and leg width positive";
  if (std::string e = CheckBox("trolley", p.trolley.body, false); !e.empty()) return who + e;
  if (p.has_second_trolley)
    if (std::string e = CheckBox("trolley2", p.trolley2.body, false); !e.empty()) return who + e;
  if (!p.trolley.p_rail_m.allFinite() || !p.trolley.p_hoist_m.allFinite() ||
      !p.trolley2.p_rail_m.allFinite() || !p.trolley2.p_hoist_m.allFinite() ||
      !p.X_VC.p_AB.allFinite())
    return who + "positions must be finite";
  if (std::abs(p.X_VC.q_AB.norm() - 1.0) > 1e-6) return who + "X_VC rotation is not unit";

  // Portal = girder + two legs, summed about the gantry frame's origin.
  SpatialInertia portal =
      BoxInertia({p.girder_mass_kg, Vec3(p.girder_width_m, p.span_m, p.girder_depth_m),
                  Vec3(0.0, 0.0, p.height_m)});
  if (p.leg_mass_kg > 0.0) {
    for (double side : {-0.5, 0.5}) {
      portal = portal + BoxInertia({p.leg_mass_kg, Vec3(p.leg_width_m, p.leg_width_m, p.height_m),
                                    Vec3(0.0, side * p.span_m, 0.5 * p.height_m)});
    }
  }
  std::string error;
  const SpatialTransform X_VC{p.X_VC.q_AB.normalized().toRotationMatrix(), p.X_VC.p_AB};
  const int gantry =
      AddBody(tree, {"gantry", -1, JointType::kPrismatic, Vec3::UnitX(), X_VC, portal, -1}, &error);
  if (gantry < 0) return who + error;
  const auto add_trolley = [&](const GantryCraneParams::Trolley& t, const std::string& name,
                               const std::string& site) -> std::string {
    const int body = AddBody(tree,
                             {name, gantry, JointType::kPrismatic, Vec3::UnitY(),
                              Placement(t.p_rail_m), BoxInertia(t.body), -1},
                             &error);
    if (body < 0) return error;
    if (AddSite(tree, {site, body, t.p_hoist_m}, &error) < 0) return error;
    return {};
  };
  if (std::string e = add_trolley(p.trolley, "trolley", "hoist"); !e.empty()) return who + e;
  if (p.has_second_trolley)
    if (std::string e = add_trolley(p.trolley2, "trolley2", "hoist2"); !e.empty()) return who + e;
  return ValidateCraneTree(*tree);
}

BoomCraneParams ExampleOffshoreBoomCrane(bool with_jib) {
  BoomCraneParams p;
  p.id = with_jib ? "knuckle_boom_crane" : "boom_crane";
  // On the vessel's port side aft of midship, 12 m above the waterline.
  p.X_VC = {Quat::Identity(), Vec3(-20.0, 8.0, 12.0)};
  p.house = {60e3, Vec3(8.0, 6.0, 5.0), Vec3(-1.0, 0.0, 2.5)};
  p.counterweight = {40e3, Vec3(2.0, 5.0, 3.0), Vec3(-5.0, 0.0, 2.0)};
  p.p_CF = Vec3(2.0, 0.0, 4.0);
  p.boom = {30.0, 45e3, 2.0, 2.5};
  p.has_jib = with_jib;
  p.jib = {12.0, 12e3, 1.2, 1.5};
  return p;
}

GantryCraneParams ExampleGoliathCrane(bool second_trolley) {
  GantryCraneParams p;
  p.id = second_trolley ? "goliath_crane" : "gantry_crane";
  p.X_VC = {Quat::Identity(), Vec3(0.0, 0.0, 0.0)};
  p.span_m = 60.0;
  p.height_m = 50.0;
  p.girder_mass_kg = 600e3;
  p.girder_width_m = 6.0;
  p.girder_depth_m = 8.0;
  p.leg_mass_kg = 250e3;
  p.leg_width_m = 4.0;
  p.trolley = {Vec3(1.5, 0.0, 54.0),
               {80e3, Vec3(8.0, 10.0, 3.0), Vec3(0.0, 0.0, 1.5)},
               Vec3(0.0, 0.0, -1.0)};
  p.has_second_trolley = second_trolley;
  p.trolley2 = {Vec3(-1.5, 0.0, 46.0),
                {60e3, Vec3(6.0, 8.0, 3.0), Vec3(0.0, 0.0, -1.5)},
                Vec3(0.0, 0.0, -3.0)};
  return p;
}

}  // namespace liftsim::crane
