#include "liftsim/rt_core/waves/wave_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "liftsim/rt_core/waves/det_math.h"
#include "liftsim/rt_core/waves/dispersion.h"

// Counting global allocator: the evaluation path must not allocate. The replacements forward to
// malloc/free through out-of-line helpers (so the compiler does not pair an inlined `new` with
// `free`).
namespace {
long g_allocations = 0;

[[gnu::noinline]] void* CountedAlloc(std::size_t n, std::size_t align) {
  ++g_allocations;
  void* p = align <= alignof(std::max_align_t)
                ? std::malloc(n == 0 ? 1 : n)
                : std::aligned_alloc(align, (n + align - 1) / align * align);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
[[gnu::noinline]] void CountedFree(void* p) noexcept {
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) {
  return CountedAlloc(n, 0);
}
void* operator new[](std::size_t n) {
  return CountedAlloc(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return CountedAlloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return CountedAlloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  CountedFree(p);
}
void operator delete[](void* p) noexcept {
  CountedFree(p);
}
void operator delete(void* p, std::size_t) noexcept {
  CountedFree(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  CountedFree(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  CountedFree(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  CountedFree(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  CountedFree(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  CountedFree(p);
}

namespace liftsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 1e-3;

SeaState RegularSea(double depth, WaveStretching stretching, const RegularWave& wave) {
  SeaEnvironment env;
  env.water_depth_m = depth;
  env.stretching = stretching;
  SeaState sea = MakeCalmSea(env);
  EXPECT_EQ(AddRegularWave(wave, &sea), "");
  return sea;
}

SeaState ShortCrestedSea(double depth, WaveStretching stretching, std::uint64_t seed = 17) {
  SeaEnvironment env;
  env.water_depth_m = depth;
  env.stretching = stretching;
  SeaState sea = MakeCalmSea(env);
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(2.0, 6.0);
  spec.spreading = Cos2sSpreading(0.7, 6.0, 5);
  spec.spreading.half_width_rad = 0.5 * kPi;
  spec.num_frequencies = 13;  // 65 components: exercises the padding to a multiple of 4
  spec.omega_max_radps = 3.0;
  spec.seed = seed;
  EXPECT_EQ(AddIrregularSea(spec, &sea), "");
  return sea;
}

// The heap-allocated workspace (it is large) at a given step.
std::unique_ptr<WaveWorkspace> WorkspaceAt(const SeaState& sea, std::int64_t step,
                                           double dt = kDt) {
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, dt, ws.get());
  AdvanceWaves(step, ws.get());
  return ws;
}

// Upper bound of |d(velocity)/dx| over the components: sum a omega k (with the depth factor at
// the surface, coth(k h) <= 1 + 1/(k h)).
double GradientScale(const SeaState& sea) {
  double s = 0.0;
  for (const WaveComponent& c : sea.components) {
    const double coth =
        std::isinf(sea.water_depth_m) ? 1.0 : 1.0 / std::tanh(c.k_radpm * sea.water_depth_m);
    s += c.amplitude_m * c.omega_radps * c.k_radpm * coth;
  }
  return s;
}

TEST(WaveField, RegularDeepWaterWaveMatchesClosedForms) {
  const RegularWave wave{3.0, 8.0, 0.6, 0.4};
  const SeaState sea = RegularSea(kInf, WaveStretching::kNone, wave);
  const double a = 1.5;
  const double w = kTwoPi / 8.0;
  const double k = w * w / sea.gravity_mps2;
  for (std::int64_t step : {0LL, 1234LL, 77777LL}) {
    const auto ws = WorkspaceAt(sea, step);
    const double t = step * kDt;
    EXPECT_EQ(WaveTime(*ws), t);
    for (const Vec3& p : {Vec3(0, 0, -1.6), Vec3(35.0, -12.0, -7.5), Vec3(-80.0, 20.0, -2.0)}) {
      const double th = w * t - k * (p.x() * std::cos(0.6) + p.y() * std::sin(0.6)) + 0.4;
      const WaveKinematics kin = WaveKinematicsAt(*ws, p);
      const double e = std::exp(k * p.z());
      ASSERT_TRUE(kin.in_water);
      EXPECT_NEAR(kin.eta_m, a * std::cos(th), 1e-12);
      EXPECT_NEAR(kin.deta_dt_mps, -a * w * std::sin(th), 1e-12);
      EXPECT_NEAR(kin.v_WF_W.x(), a * w * e * std::cos(th) * std::cos(0.6), 1e-12);
      EXPECT_NEAR(kin.v_WF_W.y(), a * w * e * std::cos(th) * std::sin(0.6), 1e-12);
      EXPECT_NEAR(kin.v_WF_W.z(), -a * w * e * std::sin(th), 1e-12);
      EXPECT_NEAR(kin.a_WF_W.x(), -a * w * w * e * std::sin(th) * std::cos(0.6), 1e-12);
      EXPECT_NEAR(kin.a_WF_W.z(), -a * w * w * e * std::cos(th), 1e-12);
      EXPECT_NEAR(kin.p_dyn_Pa, 1025.0 * sea.gravity_mps2 * a * e * std::cos(th), 1e-8);
    }
  }
}

TEST(WaveField, RegularFiniteDepthWaveMatchesClosedForms) {
  const double h = 15.0;
  const SeaState sea = RegularSea(h, WaveStretching::kNone, {2.0, 9.0, -2.0, 1.0});
  const double a = 1.0;
  const double w = kTwoPi / 9.0;
  const double k = sea.components[0].k_radpm;
  ASSERT_LT(k * h, 2.0);
  const auto ws = WorkspaceAt(sea, 4321);
  const double t = 4321 * kDt;
  for (double z : {0.0, -3.0, -10.0, -15.0}) {
    const Vec3 p(12.0, 5.0, z);
    const double th = w * t - k * (p.x() * std::cos(-2.0) + p.y() * std::sin(-2.0)) + 1.0;
    const double ch = std::cosh(k * (z + h)) / std::sinh(k * h);
    const double sh = std::sinh(k * (z + h)) / std::sinh(k * h);
    const WaveKinematics kin = WaveKinematicsAt(*ws, p);
    if (z > kin.eta_m) continue;
    ASSERT_TRUE(kin.in_water);
    const double u = a * w * ch * std::cos(th);
    EXPECT_NEAR(kin.v_WF_W.x(), u * std::cos(-2.0), 1e-12);
    EXPECT_NEAR(kin.v_WF_W.y(), u * std::sin(-2.0), 1e-12);
    EXPECT_NEAR(kin.v_WF_W.z(), -a * w * sh * std::sin(th), 1e-12);
    EXPECT_NEAR(kin.a_WF_W.z(), -a * w * w * sh * std::cos(th), 1e-12);
    EXPECT_NEAR(
        kin.p_dyn_Pa,
        1025.0 * sea.gravity_mps2 * a * std::cosh(k * (z + h)) / std::cosh(k * h) * std::cos(th),
        1e-8);
  }
  // At the seabed the vertical velocity vanishes.
  EXPECT_NEAR(WaveKinematicsAt(*ws, Vec3(3.0, 4.0, -h)).v_WF_W.z(), 0.0, 1e-15);
}

// Potential flow: v = grad Phi, div v = 0 (Laplace), curl v = 0, by central differences.
void CheckPotentialFlow(const SeaState& sea, const Vec3& p, std::int64_t step) {
  const auto ws = WorkspaceAt(sea, step);
  const double d = 1e-3;
  const auto v = [&](const Vec3& q) { return WaveKinematicsAt(*ws, q).v_WF_W; };
  const auto phi = [&](const Vec3& q) { return WaveVelocityPotentialAt(*ws, q); };
  Mat3 grad;  // grad(i, j) = d v_i / d x_j
  Vec3 grad_phi;
  for (int j = 0; j < 3; ++j) {
    Vec3 e = Vec3::Zero();
    e[j] = d;
    grad.col(j) = (v(p + e) - v(p - e)) / (2 * d);
    grad_phi[j] = (phi(p + e) - phi(p - e)) / (2 * d);
  }
  const double scale = GradientScale(sea);
  const double tol = 1e-6 * scale;
  EXPECT_NEAR(grad.trace(), 0.0, tol) << "div v at " << p.transpose();
  EXPECT_NEAR(grad(2, 1) - grad(1, 2), 0.0, tol);
  EXPECT_NEAR(grad(0, 2) - grad(2, 0), 0.0, tol);
  EXPECT_NEAR(grad(1, 0) - grad(0, 1), 0.0, tol);
  const Vec3 vp = v(p);
  EXPECT_LE((grad_phi - vp).norm(), 1e-6 * scale / 0.1) << p.transpose();
  // Laplacian of Phi by second differences.
  double lap = 0.0;
  const double d2 = 1e-2;
  for (int j = 0; j < 3; ++j) {
    Vec3 e = Vec3::Zero();
    e[j] = d2;
    lap += (phi(p + e) - 2 * phi(p) + phi(p - e)) / (d2 * d2);
  }
  EXPECT_NEAR(lap, 0.0, 1e-4 * scale);
}

TEST(WaveField, AiryKinematicsSatisfyLaplaceAndAreIrrotational) {
  for (double h : {25.0, kInf}) {
    const SeaState sea = ShortCrestedSea(h, WaveStretching::kNone);
    ASSERT_EQ(sea.components.size(), 65u);
    for (const Vec3& p : {Vec3(3.0, -4.0, -2.0), Vec3(-40.0, 17.0, -11.0), Vec3(0.5, 0.5, -24.0)}) {
      CheckPotentialFlow(sea, p, 5000);
    }
  }
}

// Linear free-surface conditions at z = 0 with Phi_t, Phi_tt by central differences in time
// (steps of dt) and Phi_z in space:
//   kinematic  deta/dt = Phi_z = w(0)      dynamic  g eta + Phi_t = 0      combined Phi_tt + g
//   Phi_z = 0
TEST(WaveField, LinearFreeSurfaceConditionsHold) {
  for (double h : {25.0, kInf}) {
    const SeaState sea = ShortCrestedSea(h, WaveStretching::kNone);
    const Vec3 p(7.0, 3.0, 0.0);
    // The linear conditions hold at z = 0; kNone evaluates there only under a crest (z <= eta),
    // so find a step with eta > 0 at p.
    std::int64_t n = 8000;
    {
      auto probe = std::make_unique<WaveWorkspace>();
      InitWaveWorkspace(sea, kDt, probe.get());
      for (AdvanceWaves(n, probe.get()); WaveSurfaceAt(*probe, p.x(), p.y()).eta_m <= 0.05;
           AdvanceWaves(++n, probe.get())) {
      }
    }
    const auto ws_m = WorkspaceAt(sea, n - 1);
    const auto ws_0 = WorkspaceAt(sea, n);
    const auto ws_p = WorkspaceAt(sea, n + 1);
    const double eta = WaveSurfaceAt(*ws_0, p.x(), p.y()).eta_m;
    ASSERT_GT(eta, 0.0);
    const Vec3 q = p;
    const WaveKinematics kin = WaveKinematicsAt(*ws_0, q);
    ASSERT_TRUE(kin.in_water);
    const double g = sea.gravity_mps2;
    const double phi_m = WaveVelocityPotentialAt(*ws_m, q);
    const double phi_0 = WaveVelocityPotentialAt(*ws_0, q);
    const double phi_p = WaveVelocityPotentialAt(*ws_p, q);
    const double phi_t = (phi_p - phi_m) / (2 * kDt);
    const double phi_tt = (phi_p - 2 * phi_0 + phi_m) / (kDt * kDt);
    const double dz = 1e-3;
    const double phi_z = (WaveVelocityPotentialAt(*ws_0, q + Vec3(0, 0, dz / 2)) -
                          WaveVelocityPotentialAt(*ws_0, q - Vec3(0, 0, dz / 2))) /
                         dz;
    const double scale = std::sqrt(2 * SeaStateMoment(sea, 0));
    EXPECT_NEAR(kin.v_WF_W.z(), kin.deta_dt_mps, 1e-13);  // kinematic, exact
    EXPECT_NEAR(phi_z, kin.deta_dt_mps, 1e-6);
    EXPECT_NEAR(g * eta + phi_t, 0.0, 1e-5 * g * scale);  // dynamic
    EXPECT_NEAR(kin.p_dyn_Pa, 1025.0 * g * eta, 1e-9 * 1025.0 * g * scale);
    EXPECT_NEAR(phi_tt + g * phi_z, 0.0, 1e-4 * g * scale);
    // Local acceleration is the time derivative of the velocity.
    const Vec3 v_m = WaveKinematicsAt(*ws_m, q).v_WF_W;
    const Vec3 v_p = WaveKinematicsAt(*ws_p, q).v_WF_W;
    EXPECT_LE(((v_p - v_m) / (2 * kDt) - kin.a_WF_W).norm(), 1e-5 * g * scale);
    // And deta/dt is the time derivative of eta.
    const double eta_m = WaveSurfaceAt(*ws_m, p.x(), p.y()).eta_m;
    const double eta_p = WaveSurfaceAt(*ws_p, p.x(), p.y()).eta_m;
    EXPECT_NEAR((eta_p - eta_m) / (2 * kDt), kin.deta_dt_mps, 1e-6 * scale);
  }
}

TEST(WaveField, KinematicConditionAtTheMeanLevelOverManySteps) {
  // Trough or crest, the velocity formula at z' = 0 gives w = deta/dt: evaluate through the
  // kNone sea at z = min(0, eta) and the Wheeler sea at z = eta (both map to z' = 0 at the top).
  const SeaState sea = ShortCrestedSea(30.0, WaveStretching::kWheeler);
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, kDt, ws.get());
  for (std::int64_t n = 0; n < 20000; n += 997) {
    AdvanceWaves(n, ws.get());
    const WaveSurface s = WaveSurfaceAt(*ws, 10.0, -3.0);
    const WaveKinematics kin = WaveKinematicsAt(*ws, Vec3(10.0, -3.0, s.eta_m));
    ASSERT_TRUE(kin.in_water);
    EXPECT_NEAR(kin.v_WF_W.z(), s.deta_dt_mps, 1e-13);
  }
}

// For a regular long-crested wave the horizontal velocity at the mean level is omega coth(kh)
// eta (deep water: omega eta), in phase with the elevation.
TEST(WaveField, SurfaceVelocityRelationsOfARegularWave) {
  for (double h : {12.0, kInf}) {
    const SeaState sea = RegularSea(h, WaveStretching::kWheeler, {1.0, 7.0, 0.0, 0.0});
    const double w = kTwoPi / 7.0;
    const double k = sea.components[0].k_radpm;
    const double coth = std::isinf(h) ? 1.0 : 1.0 / std::tanh(k * h);
    auto ws = std::make_unique<WaveWorkspace>();
    InitWaveWorkspace(sea, kDt, ws.get());
    for (std::int64_t n = 0; n < 7000; n += 311) {
      AdvanceWaves(n, ws.get());
      const WaveKinematics kin = WaveKinematicsAt(*ws, Vec3(2.0, 0.0, 0.0));
      const double eta = kin.eta_m;
      const WaveKinematics top = WaveKinematicsAt(*ws, Vec3(2.0, 0.0, eta));  // Wheeler: z' = 0
      EXPECT_NEAR(top.v_WF_W.x(), w * coth * eta, 1e-12);
      EXPECT_NEAR(top.v_WF_W.z(), kin.deta_dt_mps, 1e-12);
      if (std::isinf(h) && eta > 0.0) {
        // Extrapolated linear theory in the crest is e^{k eta} times the Wheeler value.
        SeaState linear = sea;
        linear.stretching = WaveStretching::kNone;
        auto wl = std::make_unique<WaveWorkspace>();
        InitWaveWorkspace(linear, kDt, wl.get());
        AdvanceWaves(n, wl.get());
        const WaveKinematics ext = WaveKinematicsAt(*wl, Vec3(2.0, 0.0, eta));
        EXPECT_NEAR(ext.v_WF_W.x(), std::exp(k * eta) * top.v_WF_W.x(), 1e-12);
        EXPECT_GT(std::fabs(ext.v_WF_W.x()), std::fabs(top.v_WF_W.x()));
      }
      // Progressive wave: deta/dt = -c deta/dx, c = omega / k.
      const double d = 1e-4;
      const double detadx =
          (WaveSurfaceAt(*ws, 2.0 + d, 0.0).eta_m - WaveSurfaceAt(*ws, 2.0 - d, 0.0).eta_m) /
          (2 * d);
      EXPECT_NEAR(kin.deta_dt_mps, -(w / k) * detadx, 1e-7);
    }
  }
}

TEST(WaveField, WheelerStretchingMapsTheSurfaceToTheMeanLevel) {
  for (double h : {20.0, kInf}) {
    const SeaState wheeler = ShortCrestedSea(h, WaveStretching::kWheeler);
    const SeaState linear = ShortCrestedSea(h, WaveStretching::kNone);
    auto ww = std::make_unique<WaveWorkspace>();
    auto wl = std::make_unique<WaveWorkspace>();
    InitWaveWorkspace(wheeler, kDt, ww.get());
    InitWaveWorkspace(linear, kDt, wl.get());
    int crests = 0;
    for (std::int64_t n = 0; n < 60000; n += 1499) {
      AdvanceWaves(n, ww.get());
      AdvanceWaves(n, wl.get());
      const double x = 5.0;
      const double y = 1.0;
      const double eta = WaveSurfaceAt(*ww, x, y).eta_m;
      const WaveKinematics top = WaveKinematicsAt(*ww, Vec3(x, y, eta));
      const WaveKinematics mean_level = WaveKinematicsAt(*wl, Vec3(x, y, std::fmin(eta, 0.0)));
      ASSERT_TRUE(top.in_water);
      if (eta >= 0.0) {
        ++crests;
        // Stretched surface value = linear value at z = 0.
        EXPECT_NEAR((top.v_WF_W - mean_level.v_WF_W).norm(), 0.0, 1e-12);
        EXPECT_NEAR((top.a_WF_W - mean_level.a_WF_W).norm(), 0.0, 1e-12);
      }
      // The total pressure vanishes at the instantaneous surface.
      EXPECT_NEAR(-1025.0 * wheeler.gravity_mps2 * eta + top.p_dyn_Pa, 0.0, 1e-8);
      // Above the surface: dry.
      const WaveKinematics air = WaveKinematicsAt(*ww, Vec3(x, y, eta + 1e-6));
      EXPECT_FALSE(air.in_water);
      EXPECT_EQ(air.v_WF_W, Vec3::Zero());
      EXPECT_EQ(air.p_dyn_Pa, 0.0);
      EXPECT_EQ(air.eta_m, eta);
      if (!std::isinf(h)) {
        // Seabed: w = 0, and below it dry.
        EXPECT_NEAR(WaveKinematicsAt(*ww, Vec3(x, y, -h)).v_WF_W.z(), 0.0, 1e-15);
        EXPECT_FALSE(WaveKinematicsAt(*ww, Vec3(x, y, -h - 1e-9)).in_water);
      }
    }
    EXPECT_GT(crests, 5);
  }
}

TEST(WaveField, CurrentIsAddedToTheVelocityOnly) {
  SeaState sea = ShortCrestedSea(40.0, WaveStretching::kWheeler);
  SeaState with_current = sea;
  with_current.current_W_mps = Vec3(0.8, -0.3, 0.0);
  const auto a = WorkspaceAt(sea, 333);
  const auto b = WorkspaceAt(with_current, 333);
  const Vec3 p(1.0, 2.0, -5.0);
  const WaveKinematics ka = WaveKinematicsAt(*a, p);
  const WaveKinematics kb = WaveKinematicsAt(*b, p);
  EXPECT_NEAR((kb.v_WF_W - ka.v_WF_W - with_current.current_W_mps).norm(), 0.0, 1e-15);
  EXPECT_EQ(kb.a_WF_W, ka.a_WF_W);
  EXPECT_EQ(kb.p_dyn_Pa, ka.p_dyn_Pa);
  // A calm sea with a current: the current everywhere in the water, nothing in the air.
  SeaEnvironment env;
  env.current_W_mps = Vec3(1.0, 0.0, 0.0);
  const auto calm = WorkspaceAt(MakeCalmSea(env), 0);
  EXPECT_EQ(WaveKinematicsAt(*calm, Vec3(0, 0, -3)).v_WF_W, Vec3(1.0, 0.0, 0.0));
  EXPECT_FALSE(WaveKinematicsAt(*calm, Vec3(0, 0, 0.1)).in_water);
}

TEST(WaveField, DeepAndFiniteFormsAgreeAndNothingOverflows) {
  // k h between 15 and 20 uses the finite form; it differs from the deep form by the reflection
  // from the seabed, relative e^{-2 k (z + h)} (and 2 e^{-2 k h} in k and tanh).
  const double w = 2.2;
  const double k = w * w / 9.80665;
  const double h = 17.0 / k;
  const SeaState finite = RegularSea(h, WaveStretching::kNone, {1.0, kTwoPi / w, 0.3, 0.0});
  const SeaState deep = RegularSea(kInf, WaveStretching::kNone, {1.0, kTwoPi / w, 0.3, 0.0});
  const auto wf = WorkspaceAt(finite, 900);
  const auto wd = WorkspaceAt(deep, 900);
  for (double z : {-0.1, -2.0, -0.5 * h}) {
    const WaveKinematics a = WaveKinematicsAt(*wf, Vec3(1, 1, z));
    const WaveKinematics b = WaveKinematicsAt(*wd, Vec3(1, 1, z));
    const double rel = 2.0 * std::exp(-2.0 * k * (z + h)) + 1e-13;
    EXPECT_NEAR((a.v_WF_W - b.v_WF_W).norm(), 0.0, rel * b.v_WF_W.norm() + 1e-15) << z;
    EXPECT_NEAR(a.p_dyn_Pa, b.p_dyn_Pa, rel * std::fabs(b.p_dyn_Pa) + 1e-12) << z;
    if (std::exp(-2.0 * k * (z + h)) > 1e-10) {  // the seabed term is really there
      EXPECT_GT(std::fabs(a.p_dyn_Pa - b.p_dyn_Pa),
                0.5 * std::exp(-2.0 * k * (z + h)) * std::fabs(b.p_dyn_Pa))
          << z;
    }
  }
  // Short waves in very deep water, far below the surface: e^{k z} underflows harmlessly.
  const SeaState shortw = RegularSea(1e4, WaveStretching::kWheeler, {0.5, 1.0, 0.0, 0.0});
  const auto ws = WorkspaceAt(shortw, 10);
  for (double z : {-1.0, -500.0, -9999.0, -1e4}) {
    const WaveKinematics kin = WaveKinematicsAt(*ws, Vec3(0, 0, z));
    EXPECT_TRUE(kin.v_WF_W.allFinite() && kin.a_WF_W.allFinite() && std::isfinite(kin.p_dyn_Pa))
        << z;
    if (z < -100.0) {
      EXPECT_LT(kin.v_WF_W.norm(), 1e-200);
    }
  }
  // Shallow water (k h = 0.05): finite, and the horizontal velocity is nearly uniform.
  const SeaState shallow = RegularSea(2.0, WaveStretching::kNone, {0.1, 60.0, 0.0, 0.0});
  const auto wsh = WorkspaceAt(shallow, 0);
  const double u_top = WaveKinematicsAt(*wsh, Vec3(0, 0, 0.0)).v_WF_W.x();
  const double u_bed = WaveKinematicsAt(*wsh, Vec3(0, 0, -2.0)).v_WF_W.x();
  EXPECT_NEAR(u_bed / u_top, 1.0 / std::cosh(shallow.components[0].k_radpm * 2.0), 1e-12);
}

TEST(WaveField, RecurrenceStaysOnTheDirectPhasors) {
  const SeaState sea = ShortCrestedSea(kInf, WaveStretching::kWheeler);
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, kDt, ws.get());
  double worst = 0.0;
  for (std::int64_t n = 3 * kWaveAnchorSteps - 5; n < 5 * kWaveAnchorSteps + 3; ++n) {
    AdvanceWaves(n, ws.get());
    for (int j = 0; j < ws->num_components; ++j) {
      double s = 0.0;
      double c = 0.0;
      DetSinCos(sea.components[j].omega_radps * (n * kDt) + sea.components[j].phase_rad, &s, &c);
      worst = std::fmax(worst, std::fabs(ws->cos_a[j] - c));
      worst = std::fmax(worst, std::fabs(ws->sin_a[j] - s));
    }
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_GT(worst, 0.0);  // the recurrence is in use
}

// A run restarted from a snapshot at any step produces the same bits as the uninterrupted run.
TEST(WaveField, RestartAtAnyStepIsBitIdentical) {
  const SeaState sea = ShortCrestedSea(35.0, WaveStretching::kWheeler);
  const int total = 3 * kWaveAnchorSteps + 40;
  const Vec3 points[2] = {Vec3(3.0, -1.0, -2.5), Vec3(-20.0, 8.0, 0.5)};
  struct Sample {
    double values[12];
  };
  const auto sample = [&](const WaveWorkspace& ws) {
    Sample s{};
    int i = 0;
    for (const Vec3& p : points) {
      const WaveKinematics k = WaveKinematicsAt(ws, p);
      s.values[i++] = k.eta_m;
      s.values[i++] = k.v_WF_W.x();
      s.values[i++] = k.v_WF_W.z();
      s.values[i++] = k.a_WF_W.y();
      s.values[i++] = k.p_dyn_Pa;
      s.values[i++] = k.deta_dt_mps;
    }
    return s;
  };
  std::vector<Sample> reference;
  std::vector<std::vector<double>> reference_cos;
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, kDt, ws.get());
  for (int n = 0; n < total; ++n) {
    AdvanceWaves(n, ws.get());
    reference.push_back(sample(*ws));
    reference_cos.emplace_back(ws->cos_a.begin(), ws->cos_a.end());
  }
  for (int start : {1, 2, 37, kWaveAnchorSteps - 1, kWaveAnchorSteps, kWaveAnchorSteps + 1,
                    2 * kWaveAnchorSteps + 129, total - 3}) {
    auto restarted = std::make_unique<WaveWorkspace>();
    InitWaveWorkspace(sea, kDt, restarted.get());
    for (int n = start; n < std::min(total, start + kWaveAnchorSteps + 5); ++n) {
      AdvanceWaves(n, restarted.get());
      const Sample s = sample(*restarted);
      ASSERT_EQ(std::memcmp(&s, &reference[n], sizeof(Sample)), 0)
          << "start " << start << " n " << n;
      ASSERT_EQ(std::memcmp(restarted->cos_a.data(), reference_cos[n].data(),
                            sizeof(double) * kMaxWaveComponents),
                0);
    }
  }
  // Rewind on the same workspace (instructor "take over from here"), then forward again.
  AdvanceWaves(700, ws.get());
  Sample s = sample(*ws);
  EXPECT_EQ(std::memcmp(&s, &reference[700], sizeof(Sample)), 0);
  AdvanceWaves(701, ws.get());
  s = sample(*ws);
  EXPECT_EQ(std::memcmp(&s, &reference[701], sizeof(Sample)), 0);
  // A copied workspace (it is plain data) continues identically.
  auto copy = std::make_unique<WaveWorkspace>(*ws);
  AdvanceWaves(702, copy.get());
  s = sample(*copy);
  EXPECT_EQ(std::memcmp(&s, &reference[702], sizeof(Sample)), 0);
}

TEST(WaveField, EvaluationPathDoesNotAllocate) {
  const SeaState sea = ShortCrestedSea(30.0, WaveStretching::kWheeler);
  auto ws = std::make_unique<WaveWorkspace>();
  std::vector<Vec3> points = {Vec3(0, 0, -1), Vec3(5, 5, -3), Vec3(-4, 2, 0.3), Vec3(1, 1, -29)};
  std::vector<WaveKinematics> out(points.size());
  std::vector<double> c(sea.components.size());
  std::vector<double> s(sea.components.size());
  const long before = g_allocations;
  InitWaveWorkspace(sea, kDt, ws.get());  // also on the real-time thread (weather change)
  double sink = 0.0;
  for (std::int64_t n = 0; n < 3 * kWaveAnchorSteps; ++n) {
    AdvanceWaves(n, ws.get());
    sink += WaveSurfaceAt(*ws, 1.0, 2.0).eta_m;
    sink += WaveKinematicsAt(*ws, Vec3(1.0, 2.0, -3.0)).v_WF_W.x();
    WaveKinematicsAt(*ws, points, out);
    sink += out[2].p_dyn_Pa + WaveVelocityPotentialAt(*ws, points[1]);
    WaveComponentPhasesAt(*ws, 3.0, 4.0, c, s);
  }
  AdvanceWaves(100000, ws.get());  // a jump
  EXPECT_EQ(g_allocations, before);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(WaveField, BatchPhasesAndSurfaceAreConsistent) {
  const SeaState sea = ShortCrestedSea(50.0, WaveStretching::kWheeler);
  const auto ws = WorkspaceAt(sea, 12345);
  const std::vector<Vec3> points = {Vec3(0, 0, -1), Vec3(10, -5, -3), Vec3(-4, 2, 5.0)};
  std::vector<WaveKinematics> out(points.size());
  WaveKinematicsAt(*ws, points, out);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const WaveKinematics single = WaveKinematicsAt(*ws, points[i]);
    EXPECT_EQ(std::memcmp(&single.v_WF_W, &out[i].v_WF_W, sizeof(Vec3)), 0);
    EXPECT_EQ(single.eta_m, out[i].eta_m);
    EXPECT_EQ(single.in_water, out[i].in_water);
  }
  std::vector<double> c(sea.components.size() + 3, -7.0);
  std::vector<double> s(sea.components.size() + 3, -7.0);
  WaveComponentPhasesAt(*ws, 10.0, -5.0, c, s);
  double eta = 0.0;
  for (std::size_t j = 0; j < sea.components.size(); ++j) {
    eta += sea.components[j].amplitude_m * c[j];
    EXPECT_NEAR(c[j] * c[j] + s[j] * s[j], 1.0, 1e-13);
  }
  EXPECT_EQ(c[sea.components.size()], -7.0);  // nothing written beyond the components
  EXPECT_NEAR(eta, WaveSurfaceAt(*ws, 10.0, -5.0).eta_m, 1e-12);
}

// The AVX2 and baseline builds of the kernels give identical bits (same IEEE operations per lane,
// no fused multiply-add), so a recording re-simulates identically on CPUs with and without AVX2.
TEST(WaveField, Avx2AndBaselineKernelsAreBitIdentical) {
  for (double h : {22.0, kInf}) {
    const SeaState sea = ShortCrestedSea(h, WaveStretching::kWheeler, 5);
    auto fast = std::make_unique<WaveWorkspace>();
    InitWaveWorkspace(sea, kDt, fast.get());
    if (!fast->use_avx2) GTEST_SKIP() << "CPU without AVX2: only the baseline kernels exist here";
    auto base = std::make_unique<WaveWorkspace>(*fast);
    base->use_avx2 = false;
    for (std::int64_t n : {0LL, 1LL, 255LL, 256LL, 1000LL, 99999LL, 1000001LL}) {
      AdvanceWaves(n, fast.get());
      AdvanceWaves(n, base.get());
      ASSERT_EQ(std::memcmp(fast->cos_a.data(), base->cos_a.data(), sizeof(fast->cos_a)), 0);
      ASSERT_EQ(std::memcmp(fast->sin_a.data(), base->sin_a.data(), sizeof(fast->sin_a)), 0);
      for (const Vec3& p : {Vec3(0.0, 0.0, -1.0), Vec3(130.0, -45.0, -9.0), Vec3(3.0, 3.0, 0.4),
                            Vec3(-1e4, 2e4, -21.9)}) {
        const WaveKinematics a = WaveKinematicsAt(*fast, p);
        const WaveKinematics b = WaveKinematicsAt(*base, p);
        EXPECT_EQ(std::memcmp(&a.v_WF_W, &b.v_WF_W, sizeof(Vec3)), 0);
        EXPECT_EQ(std::memcmp(&a.a_WF_W, &b.a_WF_W, sizeof(Vec3)), 0);
        EXPECT_EQ(std::memcmp(&a.p_dyn_Pa, &b.p_dyn_Pa, sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(&a.eta_m, &b.eta_m, sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(&a.deta_dt_mps, &b.deta_dt_mps, sizeof(double)), 0);
        const double pa = WaveVelocityPotentialAt(*fast, p);
        const double pb = WaveVelocityPotentialAt(*base, p);
        EXPECT_EQ(std::memcmp(&pa, &pb, sizeof(double)), 0);
      }
    }
  }
}

TEST(WaveField, WorkspaceIsPlainFixedSizeData) {
  static_assert(std::is_trivially_copyable_v<WaveWorkspace>);
  // Over capacity: ignored beyond kMaxWaveComponents (ValidateSeaState rejects it).
  SeaState sea = RegularSea(kInf, WaveStretching::kNone, {1.0, 8.0, 0.0, 0.0});
  sea.components.resize(kMaxWaveComponents + 10, sea.components[0]);
  const auto ws = WorkspaceAt(sea, 5);
  EXPECT_EQ(ws->num_components, kMaxWaveComponents);
  EXPECT_EQ(ws->num_padded, kMaxWaveComponents);
  EXPECT_TRUE(std::isfinite(WaveSurfaceAt(*ws, 0.0, 0.0).eta_m));
}

}  // namespace
}  // namespace liftsim
