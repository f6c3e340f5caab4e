#include "liftsim/hmi_bridge/conversions.h"

#include <algorithm>
#include <cstring>

namespace liftsim::hmi_bridge {

namespace {

liftsim_Vec3 ToVec3(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

liftsim_Quaternion ToQuaternion(const Quat& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

std::uint8_t ClampCount(int n) {
  return static_cast<std::uint8_t>(std::clamp(n, 0, 255));
}

// VesselState and PayloadState share their layout after the id.
template <typename Sample>
void FillBodyState(std::int64_t step, double time_s, const RigidTransform& X_WB,
                   const RollPitchYaw& rpy, const Vec3& v_W, const Vec3& w_W, Sample* out) {
  out->step = step;
  out->time_s = time_s;
  out->position_m = ToVec3(X_WB.p_AB);
  out->orientation = ToQuaternion(X_WB.q_AB);
  out->roll_rad = rpy.roll_rad;
  out->pitch_rad = rpy.pitch_rad;
  out->yaw_rad = rpy.yaw_rad;
  out->velocity_mps = ToVec3(v_W);
  out->angular_velocity_radps = ToVec3(w_W);
}

}  // namespace

std::size_t CopyBoundedString(std::string_view text, char* dst, std::size_t size) noexcept {
  if (size == 0) return 0;
  std::size_t n = std::min(text.size(), size - 1);
  if (n < text.size()) {
    // Do not split a multi-byte character: back up while the first byte left out continues one.
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0u) == 0x80u)
      --n;
  }
  std::memcpy(dst, text.data(), n);
  std::memset(dst + n, 0, size - n);
  return n;
}

void FillSimStatus(const Snapshot& snapshot, const SimStatusInfo& info, liftsim_SimStatus* out) {
  const Outputs& o = snapshot.outputs;
  out->sim_id = info.sim_id;
  out->step = o.step;
  out->time_s = o.time_s;
  out->dt_s = info.dt_s;
  out->mode = info.mode == RunMode::kFast ? kModeFast : kModeRealtime;
  out->num_vessels = ClampCount(o.num_vessels);
  out->num_cranes = ClampCount(o.num_cranes);
  out->num_payloads = ClampCount(o.num_payloads);
  out->overruns = snapshot.overruns;
  out->dropped_snapshots = info.dropped_snapshots;
  out->step_cost_us = snapshot.step_cost_ns * 1e-3;
  CopyBoundedString(info.scenario, out->scenario);
}

void FillVesselState(const Outputs& outputs, int index, std::string_view id,
                     liftsim_VesselState* out) {
  const VesselOutputs& v = outputs.vessels[static_cast<std::size_t>(index)];
  CopyBoundedString(id, out->id);
  FillBodyState(outputs.step, outputs.time_s, v.X_WV, v.rpy_WV, v.v_WV_W, v.w_WV_W, out);
}

void FillCraneState(const Outputs& outputs, int index, std::string_view id,
                    liftsim_CraneState* out) {
  const CraneOutputs& c = outputs.cranes[static_cast<std::size_t>(index)];
  CopyBoundedString(id, out->id);
  out->step = outputs.step;
  out->time_s = outputs.time_s;
  out->slew_rad = c.slew_rad;
  out->slew_rate_radps = c.slew_rate_radps;
  out->luff_rad = c.luff_rad;
  out->luff_rate_radps = c.luff_rate_radps;
  out->paid_out_m = c.paid_out_m;
  out->paid_out_rate_mps = c.paid_out_rate_mps;
  out->tension_N = c.tension_N;
  out->max_tension_N = c.max_tension_N;
  out->static_load_N = c.static_load_N;
  out->daf = c.daf;
  out->slack = c.slack;
  out->boom_tip_m = ToVec3(c.p_WT);
  out->hook_m = ToVec3(c.p_WA);
  out->slew_cmd = c.command.slew;
  out->luff_cmd = c.command.luff;
  out->hoist_cmd = c.command.hoist;
  out->emergency_stop = c.command.emergency_stop;
}

void FillPayloadState(const Outputs& outputs, int index, std::string_view id,
                      liftsim_PayloadState* out) {
  const PayloadOutputs& p = outputs.payloads[static_cast<std::size_t>(index)];
  CopyBoundedString(id, out->id);
  FillBodyState(outputs.step, outputs.time_s, p.X_WL, p.rpy_WL, p.v_WL_W, p.w_WL_W, out);
}

}  // namespace liftsim::hmi_bridge
