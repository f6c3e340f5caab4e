#include "liftsim/rt_core/waves/wave_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "liftsim/rt_core/waves/det_math.h"
#include "liftsim/rt_core/waves/dispersion.h"
#include "wave_simd.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define LIFTSIM_WAVES_X86_DISPATCH 1
#else
#define LIFTSIM_WAVES_X86_DISPATCH 0
#endif

namespace liftsim {
namespace {

using wave_simd::kLanes;
using wave_simd::Load;
using wave_simd::Store;
using wave_simd::V4;

// (cos, sin)(omega t + phi) computed directly at step n.
[[gnu::always_inline]] inline void SetPhasorsDirectImpl(std::int64_t n,
                                                        WaveWorkspace* ws) noexcept {
  const double time = static_cast<double>(n) * ws->dt_s;
  const V4 t = {time, time, time, time};
  for (int j = 0; j < ws->num_padded; j += kLanes) {
    V4 w;
    V4 ph;
    Load(&ws->omega[j], &w);
    Load(&ws->phase[j], &ph);
    V4 s;
    V4 c;
    wave_simd::SinCos(w * t + ph, &s, &c);
    Store(c, &ws->cos_a[j]);
    Store(s, &ws->sin_a[j]);
  }
}

// P <- R P with R the rotation by omega dt: the one recurrence both the step-by-step and the
// restart paths use, so they produce the same bits.
[[gnu::always_inline]] inline void RotatePhasorsImpl(WaveWorkspace* ws) noexcept {
  for (int j = 0; j < ws->num_padded; j += kLanes) {
    V4 c;
    V4 s;
    V4 rc;
    V4 rs;
    Load(&ws->cos_a[j], &c);
    Load(&ws->sin_a[j], &s);
    Load(&ws->rot_c[j], &rc);
    Load(&ws->rot_s[j], &rs);
    Store(c * rc - s * rs, &ws->cos_a[j]);
    Store(s * rc + c * rs, &ws->sin_a[j]);
  }
}

std::int64_t FloorMod(std::int64_t n, std::int64_t m) {
  const std::int64_t r = n % m;
  return r < 0 ? r + m : r;
}

// cos theta_j and sin theta_j at (x, y) into c_theta, s_theta (padded length); returns the
// lane sums of a cos theta and -a omega sin theta (eta, deta/dt).
[[gnu::always_inline]] inline WaveSurface Phases(const WaveWorkspace& ws, double x, double y,
                                                 double* c_theta, double* s_theta) noexcept {
  V4 eta{};
  V4 rate{};
  const V4 vx = {x, x, x, x};
  const V4 vy = {y, y, y, y};
  for (int j = 0; j < ws.num_padded; j += kLanes) {
    V4 kx;
    V4 ky;
    V4 ca;
    V4 sa;
    V4 a;
    V4 aw;
    Load(&ws.kx[j], &kx);
    Load(&ws.ky[j], &ky);
    Load(&ws.cos_a[j], &ca);
    Load(&ws.sin_a[j], &sa);
    Load(&ws.a[j], &a);
    Load(&ws.aw[j], &aw);
    V4 sb;
    V4 cb;
    wave_simd::SinCos(kx * vx + ky * vy, &sb, &cb);
    const V4 c = ca * cb + sa * sb;
    const V4 s = sa * cb - ca * sb;
    Store(c, c_theta + j);
    Store(s, s_theta + j);
    eta += a * c;
    rate -= aw * s;
  }
  return {wave_simd::Sum(eta), wave_simd::Sum(rate)};
}

// The vertical coordinate at which the linear profile is evaluated, and whether the point is
// in the water.
struct Vertical {
  double z_eval = 0.0;
  bool in_water = false;
};

Vertical StretchedZ(const WaveWorkspace& ws, double z, double eta) noexcept {
  Vertical v;
  const double h = ws.water_depth_m;
  v.in_water = z <= eta && (!ws.finite_depth || z >= -h);
  if (!v.in_water) return v;
  if (!ws.wheeler) {
    v.z_eval = z;
  } else if (ws.finite_depth) {
    v.z_eval = (z - eta) * h / (h + eta);
  } else {
    v.z_eval = z - eta;
  }
  return v;
}

// Ch = (E + q/E) / (1 - q), Sh = (E - q/E) / (1 - q), E = e^{k z'}.
[[gnu::always_inline]] inline void DepthFactors(const WaveWorkspace& ws, int j, const V4& z, V4* ch,
                                                V4* sh) noexcept {
  V4 k;
  V4 q;
  V4 inv;
  Load(&ws.k[j], &k);
  Load(&ws.q[j], &q);
  Load(&ws.inv1mq[j], &inv);
  V4 e;
  wave_simd::Exp(k * z, &e);
  const V4 qe = q / e;
  *ch = (e + qe) * inv;
  *sh = (e - qe) * inv;
}

[[gnu::always_inline]] inline void EvaluatePointImpl(const WaveWorkspace& ws, const Vec3& p,
                                                     WaveKinematics* out) noexcept {
  alignas(64) double c_theta[kMaxWaveComponents];
  alignas(64) double s_theta[kMaxWaveComponents];
  const WaveSurface surface = Phases(ws, p.x(), p.y(), c_theta, s_theta);
  out->eta_m = surface.eta_m;
  out->deta_dt_mps = surface.deta_dt_mps;
  const Vertical vert = StretchedZ(ws, p.z(), surface.eta_m);
  out->in_water = vert.in_water;
  if (!vert.in_water) {
    out->v_WF_W.setZero();
    out->a_WF_W.setZero();
    out->p_dyn_Pa = 0.0;
    return;
  }
  const double ze = vert.z_eval;
  const V4 z = {ze, ze, ze, ze};
  V4 vx{};
  V4 vy{};
  V4 vz{};
  V4 ax{};
  V4 ay{};
  V4 az{};
  V4 pd{};
  for (int j = 0; j < ws.num_padded; j += kLanes) {
    V4 ch;
    V4 sh;
    DepthFactors(ws, j, z, &ch, &sh);
    V4 c;
    V4 s;
    Load(c_theta + j, &c);
    Load(s_theta + j, &s);
    V4 awc;
    V4 aws;
    V4 aw;
    V4 aw2c;
    V4 aw2s;
    V4 aw2;
    V4 agt;
    Load(&ws.awc[j], &awc);
    Load(&ws.aws[j], &aws);
    Load(&ws.aw[j], &aw);
    Load(&ws.aw2c[j], &aw2c);
    Load(&ws.aw2s[j], &aw2s);
    Load(&ws.aw2[j], &aw2);
    Load(&ws.agt[j], &agt);
    const V4 chc = ch * c;
    const V4 chs = ch * s;
    vx += awc * chc;
    vy += aws * chc;
    vz -= aw * (sh * s);
    ax -= aw2c * chs;
    ay -= aw2s * chs;
    az -= aw2 * (sh * c);
    pd += agt * chc;
  }
  out->v_WF_W =
      Vec3(wave_simd::Sum(vx) + ws.current_W_mps[0], wave_simd::Sum(vy) + ws.current_W_mps[1],
           wave_simd::Sum(vz) + ws.current_W_mps[2]);
  out->a_WF_W = Vec3(wave_simd::Sum(ax), wave_simd::Sum(ay), wave_simd::Sum(az));
  out->p_dyn_Pa = ws.water_density_kgpm3 * wave_simd::Sum(pd);
}

// Surface-only evaluation (and the phases for WaveComponentPhasesAt).
[[gnu::always_inline]] inline WaveSurface SurfaceImpl(const WaveWorkspace& ws, double x, double y,
                                                      double* c_theta, double* s_theta) noexcept {
  return Phases(ws, x, y, c_theta, s_theta);
}

[[gnu::always_inline]] inline double PotentialImpl(const WaveWorkspace& ws,
                                                   const Vec3& p_WQ) noexcept {
  alignas(64) double c_theta[kMaxWaveComponents];
  alignas(64) double s_theta[kMaxWaveComponents];
  const WaveSurface surface = Phases(ws, p_WQ.x(), p_WQ.y(), c_theta, s_theta);
  const Vertical vert = StretchedZ(ws, p_WQ.z(), surface.eta_m);
  if (!vert.in_water) return 0.0;
  const double ze = vert.z_eval;
  const V4 z = {ze, ze, ze, ze};
  V4 phi{};
  for (int j = 0; j < ws.num_padded; j += kLanes) {
    V4 ch;
    V4 sh;
    DepthFactors(ws, j, z, &ch, &sh);
    V4 s;
    V4 agt;
    V4 w;
    Load(s_theta + j, &s);
    Load(&ws.agt[j], &agt);
    Load(&ws.omega[j], &w);
    phi -= (agt / w) * (ch * s);
  }
  return wave_simd::Sum(phi);
}

// Each kernel is compiled twice: for the baseline ISA and for AVX2 (4 lanes in one register
// instead of two SSE2 halves, about twice as fast). The arithmetic is the same sequence of
// IEEE-754 operations on the same lanes, with no fused multiply-add (-ffp-contract=off and no
// FMA target), so both produce identical bits; wave_field_test checks this. The choice is made
// per call from WaveWorkspace::use_avx2 (set by InitWaveWorkspace from the CPU) and the CPU.
#define LIFTSIM_WAVES_KERNELS(SUFFIX, ATTR)                                                \
  ATTR void SetPhasorsDirect##SUFFIX(std::int64_t n, WaveWorkspace* ws) noexcept {         \
    SetPhasorsDirectImpl(n, ws);                                                           \
  }                                                                                        \
  ATTR void RotatePhasors##SUFFIX(WaveWorkspace* ws) noexcept {                            \
    RotatePhasorsImpl(ws);                                                                 \
  }                                                                                        \
  ATTR WaveSurface Surface##SUFFIX(const WaveWorkspace& ws, double x, double y, double* c, \
                                   double* s) noexcept {                                   \
    return SurfaceImpl(ws, x, y, c, s);                                                    \
  }                                                                                        \
  ATTR void EvaluatePoint##SUFFIX(const WaveWorkspace& ws, const Vec3& p,                  \
                                  WaveKinematics* out) noexcept {                          \
    EvaluatePointImpl(ws, p, out);                                                         \
  }                                                                                        \
  ATTR double Potential##SUFFIX(const WaveWorkspace& ws, const Vec3& p) noexcept {         \
    return PotentialImpl(ws, p);                                                           \
  }

LIFTSIM_WAVES_KERNELS(Generic, )
#if LIFTSIM_WAVES_X86_DISPATCH
LIFTSIM_WAVES_KERNELS(Avx2, [[gnu::target("avx2")]])
bool CpuHasAvx2() noexcept {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}
bool UseAvx2(const WaveWorkspace& ws) noexcept {
  return ws.use_avx2 && CpuHasAvx2();
}
#else
bool CpuHasAvx2() noexcept {
  return false;
}
bool UseAvx2(const WaveWorkspace&) noexcept {
  return false;
}
#define SetPhasorsDirectAvx2 SetPhasorsDirectGeneric
#define RotatePhasorsAvx2 RotatePhasorsGeneric
#define SurfaceAvx2 SurfaceGeneric
#define EvaluatePointAvx2 EvaluatePointGeneric
#define PotentialAvx2 PotentialGeneric
#endif
#undef LIFTSIM_WAVES_KERNELS

void SetPhasorsDirect(std::int64_t n, WaveWorkspace* ws) noexcept {
  if (UseAvx2(*ws)) return SetPhasorsDirectAvx2(n, ws);
  SetPhasorsDirectGeneric(n, ws);
}
void RotatePhasors(WaveWorkspace* ws) noexcept {
  if (UseAvx2(*ws)) return RotatePhasorsAvx2(ws);
  RotatePhasorsGeneric(ws);
}
WaveSurface Surface(const WaveWorkspace& ws, double x, double y, double* c, double* s) noexcept {
  if (UseAvx2(ws)) return SurfaceAvx2(ws, x, y, c, s);
  return SurfaceGeneric(ws, x, y, c, s);
}
void EvaluatePoint(const WaveWorkspace& ws, const Vec3& p, WaveKinematics* out) noexcept {
  if (UseAvx2(ws)) return EvaluatePointAvx2(ws, p, out);
  EvaluatePointGeneric(ws, p, out);
}

}  // namespace

void InitWaveWorkspace(const SeaState& sea, double dt_s, WaveWorkspace* ws) noexcept {
  const int n = std::min(static_cast<int>(sea.components.size()), kMaxWaveComponents);
  ws->num_components = n;
  ws->num_padded = std::min((n + kLanes - 1) / kLanes * kLanes, kMaxWaveComponents);
  ws->dt_s = dt_s;
  ws->water_depth_m = sea.water_depth_m;
  ws->gravity_mps2 = sea.gravity_mps2;
  ws->water_density_kgpm3 = sea.water_density_kgpm3;
  ws->current_W_mps = {sea.current_W_mps.x(), sea.current_W_mps.y(), sea.current_W_mps.z()};
  ws->finite_depth = std::isfinite(sea.water_depth_m);
  ws->wheeler = sea.stretching == WaveStretching::kWheeler;
  ws->use_avx2 = CpuHasAvx2();
  const double g = sea.gravity_mps2;
  const double h = sea.water_depth_m;
  for (int j = 0; j < kMaxWaveComponents; ++j) {
    if (j >= n) {  // padding (and unused capacity): zero amplitude, unit frequency
      ws->kx[j] = ws->ky[j] = ws->k[j] = 0.0;
      ws->a[j] = ws->aw[j] = ws->awc[j] = ws->aws[j] = 0.0;
      ws->aw2[j] = ws->aw2c[j] = ws->aw2s[j] = ws->agt[j] = 0.0;
      ws->q[j] = 0.0;
      ws->inv1mq[j] = 1.0;
      ws->omega[j] = 1.0;
      ws->phase[j] = 0.0;
      ws->rot_c[j] = 1.0;
      ws->rot_s[j] = 0.0;
      ws->cos_a[j] = 1.0;
      ws->sin_a[j] = 0.0;
      continue;
    }
    const WaveComponent& c = sea.components[j];
    const double a = c.amplitude_m;
    const double w = c.omega_radps;
    const double k = c.k_radpm;
    const double kh = k * h;
    const bool deep = !ws->finite_depth || kh > kDeepWaterKh;
    ws->kx[j] = k * c.cos_beta;
    ws->ky[j] = k * c.sin_beta;
    ws->k[j] = k;
    ws->a[j] = a;
    ws->aw[j] = a * w;
    ws->awc[j] = a * w * c.cos_beta;
    ws->aws[j] = a * w * c.sin_beta;
    ws->aw2[j] = a * w * w;
    ws->aw2c[j] = a * w * w * c.cos_beta;
    ws->aw2s[j] = a * w * w * c.sin_beta;
    ws->agt[j] = deep ? a * g : a * g * DetTanh(kh);
    ws->q[j] = deep ? 0.0 : DetExp(-2.0 * kh);
    ws->inv1mq[j] = deep ? 1.0 : -1.0 / DetExpm1(-2.0 * kh);
    ws->omega[j] = w;
    ws->phase[j] = c.phase_rad;
    DetSinCos(w * dt_s, &ws->rot_s[j], &ws->rot_c[j]);
    ws->cos_a[j] = 1.0;
    ws->sin_a[j] = 0.0;
  }
  ws->step = 0;
  ws->cache_valid = false;
}

WaveWorkspace MakeWaveWorkspace(const SeaState& sea, double dt_s) {
  WaveWorkspace ws;
  InitWaveWorkspace(sea, dt_s, &ws);
  return ws;
}

void AdvanceWaves(std::int64_t step, WaveWorkspace* ws) noexcept {
  if (ws->cache_valid && step == ws->step) return;
  const std::int64_t offset = FloorMod(step, kWaveAnchorSteps);
  if (ws->cache_valid && ws->step != std::numeric_limits<std::int64_t>::max() &&
      step == ws->step + 1 && offset != 0) {
    RotatePhasors(ws);
  } else {
    SetPhasorsDirect(step - offset, ws);
    for (std::int64_t m = 0; m < offset; ++m)
      RotatePhasors(ws);
  }
  ws->step = step;
  ws->cache_valid = true;
}

WaveSurface WaveSurfaceAt(const WaveWorkspace& ws, double x_m, double y_m) noexcept {
  alignas(64) double c_theta[kMaxWaveComponents];
  alignas(64) double s_theta[kMaxWaveComponents];
  return Surface(ws, x_m, y_m, c_theta, s_theta);
}

WaveKinematics WaveKinematicsAt(const WaveWorkspace& ws, const Vec3& p_WQ) noexcept {
  WaveKinematics k;
  EvaluatePoint(ws, p_WQ, &k);
  return k;
}

void WaveKinematicsAt(const WaveWorkspace& ws, std::span<const Vec3> p_WQ,
                      std::span<WaveKinematics> out) noexcept {
  const std::size_t n = std::min(p_WQ.size(), out.size());
  for (std::size_t i = 0; i < n; ++i)
    EvaluatePoint(ws, p_WQ[i], &out[i]);
}

double WaveVelocityPotentialAt(const WaveWorkspace& ws, const Vec3& p_WQ) noexcept {
  if (UseAvx2(ws)) return PotentialAvx2(ws, p_WQ);
  return PotentialGeneric(ws, p_WQ);
}

void WaveComponentPhasesAt(const WaveWorkspace& ws, double x_m, double y_m,
                           std::span<double> cos_theta, std::span<double> sin_theta) noexcept {
  alignas(64) double c_theta[kMaxWaveComponents];
  alignas(64) double s_theta[kMaxWaveComponents];
  Surface(ws, x_m, y_m, c_theta, s_theta);
  const std::size_t n =
      std::min({cos_theta.size(), sin_theta.size(), static_cast<std::size_t>(ws.num_components)});
  std::copy_n(c_theta, n, cos_theta.begin());
  std::copy_n(s_theta, n, sin_theta.begin());
}

}  // namespace liftsim
