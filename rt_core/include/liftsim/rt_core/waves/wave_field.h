#pragma once
// Wave kinematics of a SeaState, evaluated every step at many points, with no allocation, I/O or
// exceptions.
//
// Per step, AdvanceWaves() fills a cache of the time phasors (cos, sin)(omega_j t + phi_j),
// t = step * dt. A point then costs, per component, one sincos of k_j . x, one exp of k_j z'
// (below the surface only) and a few multiply-adds: with theta_j = (omega_j t + phi_j) - k_j . x,
//   cos theta = cos A cos B + sin A sin B,  sin theta = sin A cos B - cos A sin B.
//
// Linear (Airy) theory, finite depth h, component j with a = a_j, theta = theta_j, z' the
// (stretched) vertical coordinate:
//   eta             = sum a cos theta
//   deta/dt         = -sum a omega sin theta
//   u_h (along beta) = sum a omega  Ch(z') cos theta      Ch = cosh(k (z'+h)) / sinh(k h)
//   w               = -sum a omega  Sh(z') sin theta      Sh = sinh(k (z'+h)) / sinh(k h)
//   du_h/dt         = -sum a omega^2 Ch(z') sin theta
//   dw/dt           = -sum a omega^2 Sh(z') cos theta
//   p_dyn           = rho g sum a tanh(k h) Ch(z') cos theta   (= -rho dPhi/dt)
//   Phi             = -sum (g a / omega) tanh(k h) Ch(z') sin theta   (velocity potential)
// evaluated without overflow as, with E = e^{k z'} and q = e^{-2 k h},
//   Ch = (E + q / E) / (1 - q),  Sh = (E - q / E) / (1 - q);
// deep-water components (k h > kDeepWaterKh, or h = inf) use q = 0, i.e. Ch = Sh = e^{k z'}.
// The acceleration is the local one, dv/dt at the fixed point (the convective part is second
// order). The uniform current is added to the velocity; it changes neither the acceleration nor
// the pressure (no wave-current interaction).
//
// Above the mean level (SeaState::stretching):
//   kWheeler (default): for -h <= z <= eta the profile is evaluated at
//     z' = (z - eta) h / (h + eta)   (deep water: z' = z - eta),
//   so the values at the instantaneous surface equal the linear values at z = 0 (and the total
//   pressure -rho g z + p_dyn vanishes at the surface), the seabed keeps w = 0, and nothing grows
//   exponentially in crests.
//   kNone: z' = z (linear theory extrapolated up to eta; exact potential flow, for tests).
// Points above the surface (z > eta) or below the seabed (z < -h) are dry: velocity, acceleration
// and pressure are zero and in_water is false (eta is still filled).
//
// Determinism: the cache at step n is a function of (sea state, dt, n) only. The phasors are
// computed directly (deterministic sincos) at anchor steps that are multiples of kWaveAnchorSteps,
// and advanced from the anchor by the exact rotation (cos, sin)(omega_j dt) once per step:
//   P(n) = R^(n - a) P(a),  a = kWaveAnchorSteps * floor(n / kWaveAnchorSteps).
// A call for any step that is not the cached step + 1 recomputes from its anchor with the same
// rotation code, so a run restarted from a snapshot at step n produces the same bits as the run
// that went through n (the cached step is a memo, not state). Rotation drift within an anchor
// interval is below 1e-13.

#include <array>
#include <cstdint>
#include <span>
#include <type_traits>

#include "liftsim/rt_core/spatial.h"
#include "liftsim/rt_core/waves/sea_state.h"

namespace liftsim {

inline constexpr int kWaveAnchorSteps = 256;

// Scratch and cache for the wave kinematics: created from the SeaState and dt before the run;
// fixed size (no heap), trivially copyable. Holds the components in structure-of-arrays form,
// padded to a multiple of four with zero-amplitude entries.
struct WaveWorkspace {
  using Lanes = std::array<double, kMaxWaveComponents>;

  int num_components = 0;  // from the sea state (clamped to the capacity)
  int num_padded = 0;      // rounded up to a multiple of 4
  double dt_s = 0.0;
  double water_depth_m = 0.0;
  double gravity_mps2 = 0.0;
  double water_density_kgpm3 = 0.0;
  std::array<double, 3> current_W_mps{};
  bool finite_depth = false;
  bool wheeler = true;
  // Run the AVX2 build of the kernels (set by InitWaveWorkspace when the CPU has AVX2; ignored
  // on a CPU without). Both builds give identical bits: it only changes the speed.
  bool use_avx2 = false;

  // Constants per component.
  alignas(64) Lanes kx{};   // k cos beta
  alignas(64) Lanes ky{};   // k sin beta
  alignas(64) Lanes k{};    // k
  alignas(64) Lanes a{};    // a
  alignas(64) Lanes aw{};   // a omega
  alignas(64) Lanes awc{};  // a omega cos beta
  alignas(64) Lanes aws{};  // a omega sin beta
  alignas(64) Lanes aw2{};  // a omega^2
  alignas(64) Lanes aw2c{};
  alignas(64) Lanes aw2s{};
  alignas(64) Lanes agt{};     // a g tanh(k h)
  alignas(64) Lanes q{};       // e^{-2 k h}, 0 in deep water
  alignas(64) Lanes inv1mq{};  // 1 / (1 - q)
  alignas(64) Lanes omega{};
  alignas(64) Lanes phase{};
  alignas(64) Lanes rot_c{};  // cos(omega dt)
  alignas(64) Lanes rot_s{};  // sin(omega dt)

  // Per-step cache: (cos, sin)(omega t + phi) at step `step` when `cache_valid`.
  std::int64_t step = 0;
  bool cache_valid = false;
  alignas(64) Lanes cos_a{};
  alignas(64) Lanes sin_a{};
};
static_assert(std::is_trivially_copyable_v<WaveWorkspace>,
              "WaveWorkspace must be plain fixed-size data (no heap)");

// Fills *ws from the sea state and step size without allocating (usable on the real-time thread,
// e.g. for an instructor's weather change between steps). Components beyond kMaxWaveComponents
// are ignored (ValidateSeaState rejects such sea states). Invalidates the cache.
void InitWaveWorkspace(const SeaState& sea, double dt_s, WaveWorkspace* ws) noexcept;
WaveWorkspace MakeWaveWorkspace(const SeaState& sea, double dt_s);

// Sets the cache to step `step` (time step * dt). Cost: one rotation per component when `step` is
// the cached step + 1, a direct sincos per component at anchor steps, and up to
// kWaveAnchorSteps - 1 rotations after a jump (restart, rewind).
void AdvanceWaves(std::int64_t step, WaveWorkspace* ws) noexcept;

// The time of the cached step [s].
inline double WaveTime(const WaveWorkspace& ws) noexcept {
  return static_cast<double>(ws.step) * ws.dt_s;
}

struct WaveSurface {
  double eta_m = 0.0;        // elevation above the still water level
  double deta_dt_mps = 0.0;  // its rate at the fixed (x, y)
};

struct WaveKinematics {
  double eta_m = 0.0;          // surface elevation at the point's (x, y)
  double deta_dt_mps = 0.0;    // its rate
  bool in_water = false;       // -h <= z <= eta
  Vec3 v_WF_W = Vec3::Zero();  // velocity of the fluid F at the point, waves + current [m/s]
  Vec3 a_WF_W = Vec3::Zero();  // local acceleration dv/dt of the fluid [m/s^2]
  double p_dyn_Pa = 0.0;       // dynamic pressure; total = p_atm - rho g z + p_dyn
};

// All evaluation functions read the cache set by AdvanceWaves (call it first for the step).
WaveSurface WaveSurfaceAt(const WaveWorkspace& ws, double x_m, double y_m) noexcept;
WaveKinematics WaveKinematicsAt(const WaveWorkspace& ws, const Vec3& p_WQ) noexcept;
// Batch form: out[i] for p_WQ[i], i < min(sizes).
void WaveKinematicsAt(const WaveWorkspace& ws, std::span<const Vec3> p_WQ,
                      std::span<WaveKinematics> out) noexcept;
// Velocity potential Phi at the point (0 when dry) [m^2/s], with the same stretching.
double WaveVelocityPotentialAt(const WaveWorkspace& ws, const Vec3& p_WQ) noexcept;
// cos and sin of theta_j at (x, y) for every component j < num_components (for excitation
// forces from force RAOs: F = sum_j a_j (Re X_j cos theta_j - Im X_j sin theta_j)).
// Writes min(span sizes, num_components) entries.
void WaveComponentPhasesAt(const WaveWorkspace& ws, double x_m, double y_m,
                           std::span<double> cos_theta, std::span<double> sin_theta) noexcept;

}  // namespace liftsim
