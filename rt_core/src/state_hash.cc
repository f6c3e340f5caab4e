#include "liftsim/rt_core/state_hash.h"

#include <bit>
#include <cstring>

namespace liftsim {
namespace {

class Fnv1a {
 public:
  void Add(std::uint64_t v) noexcept {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFFu;
      h_ *= 0x100000001B3ull;
    }
  }
  void Add(double d) noexcept { Add(std::bit_cast<std::uint64_t>(d)); }
  void Add(const Vec3& v) noexcept {
    for (int i = 0; i < 3; ++i)
      Add(v(i));
  }
  void Add(const Quat& q) noexcept {
    Add(q.w());
    Add(q.x());
    Add(q.y());
    Add(q.z());
  }
  void Add(const RigidTransform& x) noexcept {
    Add(x.q_AB);
    Add(x.p_AB);
  }
  void Add(const DriveState& d) noexcept {
    Add(d.position);
    Add(d.speed);
  }
  std::uint64_t value() const noexcept { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace

std::uint64_t StateHash(const State& state) noexcept {
  Fnv1a h;
  h.Add(static_cast<std::uint64_t>(state.step));
  for (const VesselState& v : state.vessels) {
    h.Add(v.X_WV);
    for (int i = 0; i < 6; ++i)
      h.Add(v.V_WV_V(i));
    for (double x : v.radiation.x)
      h.Add(x);
    const DpState& dp = v.dp;
    h.Add(static_cast<std::uint64_t>(dp.initialized));
    for (const Vec3* a :
         {&dp.eta_f_W, &dp.nu_f, &dp.reference.eta_d_W, &dp.reference.eta_d_dot_W,
          &dp.reference.eta_d_ddot_W, &dp.integral_W, &dp.thrust, &dp.observer.xi1,
          &dp.observer.xi2, &dp.observer.eta_W, &dp.observer.nu, &dp.observer.bias_W})
      h.Add(*a);
  }
  for (const CraneState& c : state.cranes) {
    h.Add(c.slew);
    h.Add(c.luff);
    h.Add(c.jib);
    h.Add(c.travel);
    h.Add(c.trolley);
    const rigging::WinchState& w = c.rigging.winch;
    h.Add(w.paid_out_m);
    h.Add(w.speed_mps);
    h.Add(static_cast<std::uint64_t>(w.brake_engaged | w.slipping << 1 | w.rendering << 2 |
                                     w.emergency_stop << 3));
    h.Add(c.rigging.hook.p_WH);
    h.Add(c.rigging.hook.v_WH_W);
    for (const rigging::ElementMonitorState& m : c.rigging.monitor) {
      h.Add(m.tension_N);
      h.Add(m.max_tension_N);
      h.Add(static_cast<std::uint64_t>(m.taut | m.snap_armed << 1));
      h.Add(static_cast<std::uint64_t>(m.taut_since_step));
      h.Add(static_cast<std::uint64_t>(m.slack_events) << 32 |
            static_cast<std::uint32_t>(m.snap_events));
      h.Add(m.max_snap_tension_N);
    }
    const crane_control::CraneControlState& k = c.control;
    for (bool a : k.lmi.alarm)
      h.Add(static_cast<std::uint64_t>(a));
    h.Add(static_cast<std::uint64_t>(k.ahc.engaged | k.constant_tension.engaged << 1));
    for (double x : {k.ahc.centre_m, k.ahc.tip_z0_m, k.ahc.prev_tip_vz_mps, k.ahc.tip_az_mps2,
                     k.constant_tension.set_point_N, k.constant_tension.integral_mps})
      h.Add(x);
  }
  for (const PayloadState& p : state.payloads) {
    h.Add(p.X_WL);
    h.Add(p.v_WL_W);
    h.Add(p.w_WL_L);
  }
  const contact::ContactMemory& cm = state.contacts;
  h.Add(static_cast<std::uint64_t>(cm.count));
  for (int i = 0; i < cm.count; ++i) {
    const contact::ContactMemory::Point& p = cm.points[i];
    h.Add(static_cast<std::uint64_t>(p.pair));
    h.Add(p.p_A);
    h.Add(p.impulse_n_Ns);
    h.Add(p.impulse_t_W);
  }
  for (bool b : cm.pair_in_contact)
    h.Add(static_cast<std::uint64_t>(b));
  return h.value();
}

}  // namespace liftsim
