#include "liftsim/rt_core/payload/splash_zone_loads.h"

#include <cmath>
#include <span>

#include "liftsim/rt_core/payload/slamming.h"
#include "liftsim/rt_core/payload/submerged_volume.h"

namespace liftsim {
namespace {

Vec6 WrenchAt(const Vec3& r_W, const Vec3& f_W) noexcept {
  Vec6 w;
  w.head<3>() = f_W;
  w.tail<3>() = r_W.cross(f_W);
  return w;
}

}  // namespace

// Least squares through (c, c +- r e1, c +- r e2): eta0 = mean, slopes = central differences.
LocalSurface FitLocalSurface(const WaveWorkspace& waves, double cx_m, double cy_m, const Vec3& e1_W,
                             double radius_m) noexcept {
  LocalSurface s;
  s.cx_m = cx_m;
  s.cy_m = cy_m;
  const WaveSurface c = WaveSurfaceAt(waves, cx_m, cy_m);
  if (!(radius_m > 0.0)) {
    s.eta_m = c.eta_m;
    s.deta_dt_mps = c.deta_dt_mps;
    return s;
  }
  const double e1x = e1_W.x(), e1y = e1_W.y();
  const double e2x = -e1y, e2y = e1x;
  const double r = radius_m;
  const WaveSurface p1 = WaveSurfaceAt(waves, cx_m + r * e1x, cy_m + r * e1y);
  const WaveSurface m1 = WaveSurfaceAt(waves, cx_m - r * e1x, cy_m - r * e1y);
  const WaveSurface p2 = WaveSurfaceAt(waves, cx_m + r * e2x, cy_m + r * e2y);
  const WaveSurface m2 = WaveSurfaceAt(waves, cx_m - r * e2x, cy_m - r * e2y);
  s.eta_m = (c.eta_m + p1.eta_m + m1.eta_m + p2.eta_m + m2.eta_m) / 5.0;
  s.deta_dt_mps =
      (c.deta_dt_mps + p1.deta_dt_mps + m1.deta_dt_mps + p2.deta_dt_mps + m2.deta_dt_mps) / 5.0;
  const double g1 = (p1.eta_m - m1.eta_m) / (2.0 * r);
  const double g2 = (p2.eta_m - m2.eta_m) / (2.0 * r);
  const double r1 = (p1.deta_dt_mps - m1.deta_dt_mps) / (2.0 * r);
  const double r2 = (p2.deta_dt_mps - m2.deta_dt_mps) / (2.0 * r);
  s.slope_x = g1 * e1x + g2 * e2x;
  s.slope_y = g1 * e1y + g2 * e2y;
  s.slope_x_rate = r1 * e1x + r2 * e2x;
  s.slope_y_rate = r1 * e1y + r2 * e2y;
  return s;
}

void ComputeSplashZoneLoads(const SplashZoneModel& model, const WaveWorkspace& waves,
                            const PayloadState& state, double dt_s, SplashZoneLoads* out) noexcept {
  SplashZoneLoads& o = *out;
  o = SplashZoneLoads{};
  const double rho = waves.water_density_kgpm3;
  const double g = waves.gravity_mps2;
  const RigidTransform& X_WL = state.X_WL;
  const RigidTransform X_WS = X_WL * model.X_LS;
  const Mat3 R_WL = X_WL.rotation();
  const Mat3 R_WS = X_WS.rotation();
  const Mat3 R_LS = model.X_LS.rotation();
  const Vec3& p_WL = X_WL.p_AB;
  const Vec3 w_W = R_WL * state.w_WL_L;

  // 1. Local surface over the footprint (unless the body is clear of any crest or trough; the
  // level plane eta = 0 then stands in: it cuts nothing either way).
  const Vec3 p_WC = X_WS * model.volume_S.p_LC;
  double eta_bound = 0.0;
  for (int j = 0; j < waves.num_components; ++j)
    eta_bound += std::abs(waves.a[j]);
  const double clear =
      std::abs(p_WC.z()) - model.bounding_radius_m - eta_bound - 0.5 - state.v_WL_W.norm() * dt_s;
  if (!(clear > 0.0)) {
    Vec3 e1(R_WS(0, 0), R_WS(1, 0), 0.0);
    if (e1.norm() < 1e-6) e1 = Vec3(R_WS(0, 1), R_WS(1, 1), 0.0);
    e1 = e1.norm() < 1e-6 ? Vec3::UnitX() : Vec3(e1.normalized());
    o.surface = FitLocalSurface(waves, p_WC.x(), p_WC.y(), e1, model.footprint_radius_m);
    o.surface_evaluated = true;
  } else {
    o.surface.cx_m = p_WC.x();
    o.surface.cy_m = p_WC.y();
  }
  const LocalSurface& surf = o.surface;

  // 2. Submerged part under the plane n . p = d (n up).
  const Vec3 n_W = Vec3(-surf.slope_x, -surf.slope_y, 1.0).normalized();
  const double d_W = n_W.dot(Vec3(surf.cx_m, surf.cy_m, surf.eta_m));
  Plane plane_S;
  plane_S.n = R_WS.transpose() * n_W;
  plane_S.d = d_W - n_W.dot(X_WS.p_AB);
  const SubmergedPart sub = ComputeSubmergedPart(model.mesh_S, model.volume_S, plane_S);
  const double f = sub.dry ? 0.0 : sub.volume_m3 / model.volume_S.volume_m3;
  o.submerged_volume_m3 = sub.volume_m3;
  o.submerged_fraction = f;
  o.waterplane_area_m2 = sub.waterplane_area_m2;
  o.p_WB = sub.dry ? p_WL : Vec3(X_WS * sub.p_B);
  const Vec3 r_WB = o.p_WB - p_WL;
  const Vec3 v_B = state.v_WL_W + w_W.cross(r_WB);

  if (!sub.dry) {
    // 3. Buoyancy.
    o.buoyancy_W = WrenchAt(r_WB, Vec3(0.0, 0.0, rho * g * sub.volume_m3));

    // Water kinematics at B (at the actual surface above it if B is dry there).
    WaveKinematics kin = WaveKinematicsAt(waves, o.p_WB);
    if (!kin.in_water && o.p_WB.z() > kin.eta_m) {
      kin = WaveKinematicsAt(waves, Vec3(o.p_WB.x(), o.p_WB.y(), kin.eta_m));
    }
    o.water_at_B = kin;

    // 4. Added mass A(f) = f A_full.
    const Vec3 a_S = f * model.added_mass_S_kg;
    const Vec3 j_S = f * model.rotational_added_inertia_S_kgm2;
    o.added_mass_W = R_WS * a_S.asDiagonal() * R_WS.transpose();
    const Mat3 A_L = R_LS * a_S.asDiagonal() * R_LS.transpose();
    const Mat3 J_L = R_LS * j_S.asDiagonal() * R_LS.transpose();
    const Mat3 S = Skew(R_WL.transpose() * r_WB);
    o.added_mass_L.topLeftCorner<3, 3>() = A_L;
    o.added_mass_L.topRightCorner<3, 3>() = -A_L * S;
    o.added_mass_L.bottomLeftCorner<3, 3>() = S * A_L;
    o.added_mass_L.bottomRightCorner<3, 3>() = -S * A_L * S + J_L;

    // 5. Froude-Krylov + added-mass inertia.
    const Vec3 f_I = rho * sub.volume_m3 * kin.a_WF_W + o.added_mass_W * kin.a_WF_W;
    o.inertia_W = WrenchAt(r_WB, f_I);

    // 6. Drag per S axis on the relative velocity, and the rotational damping.
    const Vec3 v_r_S = R_WS.transpose() * (kin.v_WF_W - v_B);
    o.v_rel_S = v_r_S;
    Vec3 f_S;
    for (int i = 0; i < 3; ++i) {
      f_S[i] = 0.5 * rho * model.drag_coefficient_S[i] * sub.projected_area_m2[i] *
               std::abs(v_r_S[i]) * v_r_S[i];
    }
    o.drag_W = WrenchAt(r_WB, R_WS * f_S);
    const Vec3 w_S = R_WS.transpose() * w_W;
    Vec3 tau_S;
    for (int i = 0; i < 3; ++i) {
      tau_S[i] = -rho * f * model.rotational_drag_S_m5[i] * std::abs(w_S[i]) * w_S[i];
    }
    o.drag_W.tail<3>() += R_WS * tau_S;
  }

  // 7. Slamming of the lowest point crossing the surface.
  const Vec3 p_WP = X_WS * model.mesh_S.p_LV[sub.lowest_vertex];
  const Vec3 v_P = state.v_WL_W + w_W.cross(p_WP - p_WL);
  o.bottom_submergence_m = -sub.lowest_height_m;
  o.slam_velocity_mps = n_W.z() * surf.RateAt(p_WP.x(), p_WP.y()) - n_W.dot(v_P);
  if (model.slamming) {
    SlammingInput si;
    si.rho_kgpm3 = rho;
    si.coefficient = model.slamming_coefficient;
    si.area_m2 = model.slamming_area_m2;
    si.rise_depth_m = model.slam_rise_depth_m;
    // Extent of the S-bottom along the plane's normal (plane_S.n is that normal in S).
    const Vec3& n_S = plane_S.n;
    si.spread_depth_m = model.bottom_round ? model.bottom_size_m.x() * std::hypot(n_S.x(), n_S.y())
                                           : std::abs(n_S.x()) * model.bottom_size_m.x() +
                                                 std::abs(n_S.y()) * model.bottom_size_m.y();
    si.submergence_m = o.bottom_submergence_m;
    si.entry_velocity_mps = o.slam_velocity_mps;
    si.dt_s = dt_s;
    o.slamming_force_N = SlammingForce(si);
    if (o.slamming_force_N > 0.0) {
      o.slamming_W = WrenchAt(sub.dry ? Vec3(p_WP - p_WL) : r_WB, o.slamming_force_N * n_W);
    }
  }

  // 8. Seabed.
  if (model.seabed_contact && std::isfinite(waves.water_depth_m) && waves.water_depth_m > 0.0) {
    const SeabedContactResult c = SeabedContactWrench(
        model.seabed, std::span<const Vec3>(model.p_LP.data(), model.num_contact_points), X_WL,
        state.v_WL_W, w_W, -waves.water_depth_m);
    o.seabed_W = c.wrench_W;
    o.seabed_contacts = c.num_contacts;
  }

  o.total_W = o.buoyancy_W + o.inertia_W + o.drag_W + o.slamming_W + o.seabed_W;
}

}  // namespace liftsim
