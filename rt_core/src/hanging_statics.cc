#include "liftsim/rt_core/hanging_statics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "liftsim/rt_core/rigging/rigging_loads.h"

namespace liftsim {
namespace {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

// The unknowns: a hook position per listed crane, then a position and a rotation vector (applied
// to the starting orientation) per listed payload.
struct Layout {
  std::vector<int> hooks;
  std::vector<int> payloads;
  std::array<Quat, kMaxPayloads> q0{};
  int size() const { return static_cast<int>(3 * hooks.size() + 6 * payloads.size()); }
};

void Apply(const Layout& layout, const VecX& x, State* state) {
  int o = 0;
  for (int i : layout.hooks) {
    state->cranes[i].rigging.hook = {x.segment<3>(o), Vec3::Zero()};
    o += 3;
  }
  for (int j : layout.payloads) {
    PayloadState& ps = state->payloads[j];
    ps.X_WL.p_AB = x.segment<3>(o);
    const Vec3 theta = x.segment<3>(o + 3);
    const double angle = theta.norm();
    const Quat dq = angle > 0.0 ? Quat(Eigen::AngleAxisd(angle, theta / angle)) : Quat::Identity();
    ps.X_WL.q_AB = (dq * layout.q0[j]).normalized();
    ps.v_WL_W.setZero();
    ps.w_WL_L.setZero();
    o += 6;
  }
}

VecX Pack(const Layout& layout, const State& state) {
  VecX x(layout.size());
  int o = 0;
  for (int i : layout.hooks) {
    x.segment<3>(o) = state.cranes[i].rigging.hook.p_WH;
    o += 3;
  }
  for (int j : layout.payloads) {
    x.segment<3>(o) = state.payloads[j].X_WL.p_AB;
    x.segment<3>(o + 3).setZero();
    o += 6;
  }
  return x;
}

// Net force on each hook; net force and torque (about the CoG) on each payload, in W.
VecX Residual(const Model& model, const Layout& layout, const std::array<Vec3, kMaxCranes>& p_WT,
              const State& state) {
  const int nc = std::min(static_cast<int>(model.cranes.size()), kMaxCranes);
  // (Eigen's vectors are not zeroed by value-initialisation.)
  std::array<Vec6, kMaxPayloads> payload_wrench;
  payload_wrench.fill(Vec6::Zero());
  std::array<Vec3, kMaxCranes> hook_force;
  hook_force.fill(Vec3::Zero());
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    rigging::PayloadMotion payload;
    if (crane.payload_index >= 0) {
      const PayloadState& ps = state.payloads[crane.payload_index];
      payload = {ps.X_WL, Vec3::Zero(), Vec3::Zero()};
    }
    rigging::RiggingLoads loads;
    rigging::CalcRiggingLoads(crane.rigging, {p_WT[i], Vec3::Zero()}, state.cranes[i].rigging,
                              crane.payload_index >= 0 ? &payload : nullptr, model.gravity_mps2,
                              &loads);
    hook_force[i] = loads.f_hook_W;
    if (crane.payload_index >= 0) {
      payload_wrench[crane.payload_index].head<3>() += loads.f_payload_W;
      payload_wrench[crane.payload_index].tail<3>() += loads.tau_payload_W;
    }
  }
  VecX r(layout.size());
  int o = 0;
  for (int i : layout.hooks) {
    r.segment<3>(o) = hook_force[i];
    o += 3;
  }
  for (int j : layout.payloads) {
    Vec6 w = payload_wrench[j];
    w(2) -= model.payloads[j].mass_kg * model.gravity_mps2;
    r.segment<6>(o) = w;
    o += 6;
  }
  return r;
}

}  // namespace

Vec3 RiggingApex_L(const rigging::RiggingModel& rig) {
  if (!rig.has_hook || rig.num_slings <= 0) return rig.p_LA;
  const int n = std::min(rig.num_slings, rigging::kMaxSlings);
  Vec3 c = Vec3::Zero();
  for (int s = 0; s < n; ++s)
    c += rig.slings[s].p_LP;
  c /= n;
  double h = 0.0;
  for (int s = 0; s < n; ++s) {
    const Vec3& p = rig.slings[s].p_LP;
    const double r2 = (p - c).head<2>().squaredNorm();
    const double l2 = rig.slings[s].length_m * rig.slings[s].length_m;
    const double z = p.z() + std::sqrt(std::max(0.0, l2 - r2));
    h = s == 0 ? z : std::min(h, z);
  }
  return {c.x(), c.y(), h};
}

HangingStaticsResult SolveHangingStatics(const Model& model,
                                         const std::array<Vec3, kMaxCranes>& p_WT,
                                         const std::array<bool, kMaxPayloads>& hanging,
                                         State* state) {
  const int nc = std::min(static_cast<int>(model.cranes.size()), kMaxCranes);
  const int np = std::min(static_cast<int>(model.payloads.size()), kMaxPayloads);
  const double g = model.gravity_mps2;
  Layout layout;
  std::array<int, kMaxPayloads> cranes_on{};
  for (int i = 0; i < nc; ++i) {
    const int j = model.cranes[i].payload_index;
    if (j >= 0) ++cranes_on[j];
  }
  // The starting guess: straight down, each crane carrying its share of its payload.
  std::array<Vec3, kMaxPayloads> guess_sum;
  guess_sum.fill(Vec3::Zero());
  double weight_scale = 0.0;
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    const rigging::RiggingModel& rig = crane.rigging;
    const int j = crane.payload_index;
    if (j >= 0 && !hanging[j]) continue;
    const double share = j >= 0 ? model.payloads[j].mass_kg / cranes_on[j] : 0.0;
    const double hook_mass = rig.has_hook ? rig.hook_mass_kg : 0.0;
    const double n = std::max(rig.wire.n_falls, 1);
    const double p = state->cranes[i].rigging.winch.paid_out_m;
    const double rope = p + rig.wire.fixed_length_m;
    const double stretch = (share + hook_mass) * g * rope / (n * rig.wire.ea_N);
    const Vec3 p_W_end = p_WT[i] - Vec3(0.0, 0.0, (p + stretch) / n);
    if (rig.has_hook) {
      layout.hooks.push_back(i);
      state->cranes[i].rigging.hook = {p_W_end, Vec3::Zero()};
    }
    weight_scale += (share + hook_mass) * g;
    if (j >= 0) {
      const Quat& q = state->payloads[j].X_WL.q_AB;
      guess_sum[j] += p_W_end - q * RiggingApex_L(rig);
    }
  }
  for (int j = 0; j < np; ++j) {
    if (!hanging[j] || cranes_on[j] == 0) continue;
    layout.payloads.push_back(j);
    layout.q0[j] = state->payloads[j].X_WL.q_AB.normalized();
    state->payloads[j].X_WL.p_AB = guess_sum[j] / cranes_on[j];
  }
  HangingStaticsResult result;
  const int n = layout.size();
  if (n == 0) {
    result.converged = true;
    return result;
  }
  const double tol = 1e-10 * std::max(weight_scale, 1.0);
  VecX x = Pack(layout, *state);
  VecX r = Residual(model, layout, p_WT, *state);
  double lambda = 1e-6;
  for (int it = 0; it < 200; ++it) {
    result.iterations = it;
    result.residual_N = r.lpNorm<Eigen::Infinity>();
    if (result.residual_N <= tol) {
      result.converged = true;
      break;
    }
    MatX J(n, n);
    for (int c = 0; c < n; ++c) {
      const double h = 1e-7 * std::max(1.0, std::abs(x(c)));
      VecX xp = x, xm = x;
      xp(c) += h;
      xm(c) -= h;
      Apply(layout, xp, state);
      const VecX rp = Residual(model, layout, p_WT, *state);
      Apply(layout, xm, state);
      const VecX rm = Residual(model, layout, p_WT, *state);
      J.col(c) = (rp - rm) / (2.0 * h);
    }
    const MatX JtJ = J.transpose() * J;
    const VecX Jtr = J.transpose() * r;
    const double diag_max = std::max(JtJ.diagonal().maxCoeff(), 1e-300);
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      MatX A = JtJ;
      for (int c = 0; c < n; ++c)
        A(c, c) += lambda * (JtJ(c, c) + 1e-12 * diag_max);
      const VecX dx = -A.ldlt().solve(Jtr);
      const VecX x_new = x + dx;
      Apply(layout, x_new, state);
      const VecX r_new = Residual(model, layout, p_WT, *state);
      if (r_new.squaredNorm() < r.squaredNorm()) {
        // Re-base the rotations on the new orientations (the rotation vectors restart at 0).
        for (int j : layout.payloads)
          layout.q0[j] = state->payloads[j].X_WL.q_AB;
        x = Pack(layout, *state);
        r = r_new;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  Apply(layout, x, state);
  result.residual_N = r.lpNorm<Eigen::Infinity>();
  result.converged = result.residual_N <= tol;
  return result;
}

Vec3 HookAboveRestingPayload(const rigging::RiggingModel& rig, const RigidTransform& X_WL,
                             const Vec3& p_WT) {
  constexpr double kSlingSlack_m = 0.01;
  double z = p_WT.z();
  for (int s = 0; s < std::min(rig.num_slings, rigging::kMaxSlings); ++s) {
    const Vec3 p_WP = X_WL * rig.slings[s].p_LP;
    const double r2 = (p_WP - p_WT).head<2>().squaredNorm();
    const double l2 = rig.slings[s].length_m * rig.slings[s].length_m;
    z = std::min(z, p_WP.z() + std::sqrt(std::max(0.0, l2 - r2)));
  }
  return {p_WT.x(), p_WT.y(), z - kSlingSlack_m};
}

double JustTautPaidOut(const rigging::RiggingModel& rig, const Vec3& p_WT, const Vec3& p_W_end,
                       double gravity_mps2) {
  const double n = std::max(rig.wire.n_falls, 1);
  const double l = (p_W_end - p_WT).norm();
  const double c =
      rig.has_hook ? rigging::HookMass(rig, l) * gravity_mps2 / (n * rig.wire.ea_N) : 0.0;
  return (n * l - c * rig.wire.fixed_length_m) / (1.0 + c);
}

}  // namespace liftsim
