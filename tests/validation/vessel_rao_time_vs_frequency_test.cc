// Time-domain regular-wave response of database vessels (Cummins equation with the fitted
// radiation memory, the database's force RAOs, rt_core's Step) against the frequency-domain RAOs
// solved from the same database:
//   xi = X / (-w^2 (M + A(w)) + i w (B(w) + B_add) + C + K_moor),
// and, for the supply vessel, against the VERES motion RAOs of its .re1.
// Acceptance (issue 3): within 3 % for heave, roll and pitch at five or more periods around the
// resonances and three headings, for both vessels; the supply vessel vs .re1 within 5 %.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "liftsim/rt_core/vessel/database_vessel.h"
#include "liftsim/scenarios/hydro/database_loader.h"
#include "liftsim/scenarios/hydro/rao.h"
#include "liftsim/scenarios/hydro/time_domain.h"
#include "liftsim/scenarios/hydro/veres.h"
#include "liftsim/scenarios/hydro/wamit.h"

namespace liftsim {
namespace {

namespace hydro = scenarios::hydro;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

std::string DataDir() {
  return std::string(LIFTSIM_SCENARIO_DIR) + "/data/hydro";
}

// Weak station keeping (natural periods near 60 s) and heavy damping of the horizontal DOFs,
// in both formulations: without restoring a first-order surge or yaw offset from the start-up
// transient would persist for ever and slowly change the heading the waves meet.
struct Keeping {
  Vec3 mooring;
  Vec6 zeta;
};

Keeping StationKeeping(const HydroDatabase& db) {
  const double w = 2 * kPi / 60.0;
  const Mat6& a = db.added_mass_infinite;
  Keeping k;
  k.mooring = Vec3((db.mass(0, 0) + a(0, 0)) * w * w, (db.mass(1, 1) + a(1, 1)) * w * w,
                   (db.mass(5, 5) + a(5, 5)) * w * w);
  // Roll: 5 % of critical, so the start-up transient at the lightly damped roll resonance decays
  // within the run (the frequency-domain reference has the same damping).
  k.zeta << 0.3, 0.3, 0.0, 0.05, 0.0, 0.3;
  return k;
}

struct Comparison {
  double worst_relative = 0.0;  // over the significant amplitudes
  int compared = 0;
};

// Compares heave, roll and pitch at `omegas` x `headings`. A DOF's amplitude is compared
// relatively where the reference exceeds 10 % of that DOF's largest reference amplitude at the
// heading; below, the difference must stay within 3 % of that largest amplitude.
class RaoCheck {
 public:
  RaoCheck(std::string name, const VesselModel& vessel, HydroDatabase fd_db, Mat6 fd_damping)
      : name_(std::move(name)),
        vessel_(vessel),
        fd_db_(std::move(fd_db)),
        fd_damping_(fd_damping) {}

  // Runs every (heading, frequency) and compares. `source`, when true, also compares with the
  // database's own motion RAOs (its .re1) at `source_tolerance` for the DOFs in `source_dofs`.
  void Run(const std::vector<double>& omegas, const std::vector<double>& headings_deg,
           double tolerance, const std::vector<int>& source_dofs = {},
           double source_tolerance = 0.0) {
    hydro::RegularWaveRun run;
    run.amplitude_m = 0.05;
    run.dt_s = 0.01;
    run.periods = 45;
    run.fit_periods = 10;
    run.water_density_kgpm3 = fd_db_.water_density_kgpm3;
    run.gravity_mps2 = fd_db_.gravity_mps2;
    std::vector<Complex6> td, fd, src;
    for (double heading_deg : headings_deg) {
      for (double w : omegas) {
        auto sim = hydro::SimulateRegularWaveRao(vessel_, w, heading_deg * kDeg, run);
        ASSERT_TRUE(sim.ok()) << sim.error().ToString();
        auto ref = hydro::SolveMotionRao(fd_db_, w, heading_deg * kDeg, fd_damping_);
        ASSERT_TRUE(ref.ok()) << ref.error().ToString();
        td.push_back(sim->rao);
        fd.push_back(*ref);
        if (!source_dofs.empty()) {
          auto s = hydro::InterpolateSourceRao(fd_db_, w, heading_deg * kDeg);
          ASSERT_TRUE(s.ok()) << s.error().ToString();
          src.push_back(*s);
        }
      }
    }
    Compare("fd", td, fd, omegas, headings_deg, {2, 3, 4}, tolerance, &result_);
    if (!source_dofs.empty()) {
      Compare("re1", td, src, omegas, headings_deg, source_dofs, source_tolerance, &source_result_);
      // The data against itself: the frequency-domain solution of the time-domain model's
      // coefficients against the source's RAOs (printed, to explain what differs).
      Comparison ignored;
      Compare("fd~re1", fd, src, omegas, headings_deg, source_dofs, 1e9, &ignored);
    }
  }

  // A DOF's amplitude is compared relatively where the reference exceeds 10 % of that DOF's
  // largest reference amplitude over all the runs; below, the difference must stay within the
  // tolerance times that largest amplitude (e.g. roll in head seas, zero by symmetry).
  void Compare(const char* what, const std::vector<Complex6>& td, const std::vector<Complex6>& ref,
               const std::vector<double>& omegas, const std::vector<double>& headings_deg,
               const std::vector<int>& dofs, double tolerance, Comparison* result) {
    for (int d : dofs) {
      double largest = 0.0;
      for (const Complex6& x : ref)
        largest = std::max(largest, std::abs(x[d]));
      ASSERT_GT(largest, 0.0);
      for (std::size_t h = 0; h < headings_deg.size(); ++h) {
        for (std::size_t i = 0; i < omegas.size(); ++i) {
          const std::size_t at = h * omegas.size() + i;
          const double a_td = std::abs(td[at][d]);
          const double a_ref = std::abs(ref[at][d]);
          const bool significant = a_ref >= 0.1 * largest;
          const double e = std::abs(a_td - a_ref) / (significant ? a_ref : largest);
          const double phase = std::arg(td[at][d] / ref[at][d]) / kDeg;
          std::printf(
              "%s vs %-3s beta %5.0f deg  T %6.2f s  %-5s  td %.5g  %s %.5g  %s %.2f %%"
              "  phase %+.1f deg\n",
              name_.c_str(), what, headings_deg[h], 2 * kPi / omegas[i], kDofName[d], a_td, what,
              a_ref, significant ? "rel" : "abs", 100 * e, phase);
          EXPECT_LT(e, tolerance) << name_ << " vs " << what << " beta " << headings_deg[h] << " T "
                                  << 2 * kPi / omegas[i] << " " << kDofName[d];
          if (significant) {
            result->worst_relative = std::max(result->worst_relative, e);
            ++result->compared;
          }
        }
      }
    }
  }
  const Comparison& result() const { return result_; }
  const Comparison& source_result() const { return source_result_; }

 private:
  static constexpr const char* kDofName[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::string name_;
  VesselModel vessel_;
  HydroDatabase fd_db_;
  Mat6 fd_damping_;
  Comparison result_;
  Comparison source_result_;
};

// Frequencies spanning the heave, roll and pitch resonances: the database frequencies nearest
// to 0.75..1.35 w_n for each. On the grid, so that the comparison with the source's RAOs needs no
// interpolation (near a resonance, the RAO interpolated between the grid's frequencies is not the
// RAO of the interpolated coefficients).
std::vector<double> AroundResonances(const Vec6& wn, const std::vector<double>& grid) {
  std::vector<double> out;
  for (int d : {2, 3, 4}) {
    for (double f : {0.75, 0.9, 1.0, 1.1, 1.35}) {
      const double target = f * wn[d];
      const auto nearest = std::min_element(grid.begin(), grid.end(), [&](double a, double b) {
        return std::abs(a - target) < std::abs(b - target);
      });
      out.push_back(*nearest);
    }
  }
  std::sort(out.begin(), out.end());
  // Resonances close together (heave and pitch of a square barge) give near duplicates.
  std::vector<double> distinct;
  for (double w : out)
    if (distinct.empty() || w > distinct.back() * 1.001) distinct.push_back(w);
  return distinct;
}

HydroDatabase WithMooring(HydroDatabase db, const Vec3& k) {
  db.restoring(0, 0) += k.x();
  db.restoring(1, 1) += k.y();
  db.restoring(5, 5) += k.z();
  return db;
}

TEST(VesselRaoTimeVsFrequency, ItiBarge) {
  const std::string stem = DataDir() + "/iti_barge/barge";
  ASSERT_TRUE(std::filesystem::exists(stem + ".1")) << "no " << stem;
  hydro::WamitOptions o;
  hydro::MassProperties mp;  // the ITI barge platform of the OpenFAST model (PtfmMass, ...)
  mp.mass_kg = 5.452e6;
  mp.p_VG_m = Vec3(0.0, 0.0, -0.281768);
  mp.inertia_G_kgm2 = Vec3(726.9e6, 726.9e6, 1453.9e6).asDiagonal();
  o.mass = mp;
  auto load = hydro::LoadWamit(stem, o);
  ASSERT_TRUE(load.ok()) << load.error().ToString();
  auto db = std::make_shared<HydroDatabase>(load->database);
  const Keeping keep = StationKeeping(*db);

  DatabaseVesselSpec spec;
  spec.id = "barge";
  spec.hull = {40.0, 40.0, 4.0, 10.0};
  spec.database = db;
  spec.mooring_stiffness = keep.mooring;
  spec.damping_ratio = keep.zeta;
  spec.radiation.rational.target_error = 0.01;
  VesselModel vessel;
  DatabaseVesselReport report;
  ASSERT_EQ(MakeDatabaseVessel(spec, &vessel, &report), "");
  std::printf("barge: %d radiation states; natural periods heave %.2f roll %.2f pitch %.2f s\n",
              report.radiation.num_states, 2 * kPi / report.natural_frequency_radps[2],
              2 * kPi / report.natural_frequency_radps[3],
              2 * kPi / report.natural_frequency_radps[4]);
  const auto omegas = AroundResonances(report.natural_frequency_radps, db->excitation_omega_radps);
  ASSERT_GE(omegas.size(), 5u);
  RaoCheck check("barge", vessel, WithMooring(*db, keep.mooring), report.total_linear_damping);
  check.Run(omegas, {180.0, 140.0, 90.0}, 0.03);
  std::printf("barge: %d amplitudes compared, worst %.2f %%\n", check.result().compared,
              100 * check.result().worst_relative);
}

// The 82.8 m offshore supply vessel (ShipX/VERES). Against its own coefficients as for the barge;
// against VERES's motion RAOs (.re1) for heave and pitch. VERES's .re1 roll includes its
// frequency-dependent roll-damping tanks and its amplitude-linearised viscous roll damping, which
// a constant-coefficient time-domain model does not have (docs/hydro.md): roll is compared with
// the frequency-domain solution of the same model only.
TEST(VesselRaoTimeVsFrequency, SupplyVessel) {
  const std::string stem = DataDir() + "/supply_osv/supply";
  ASSERT_TRUE(std::filesystem::exists(stem + ".re7")) << "no " << stem;
  auto load = hydro::LoadHydroDatabase(stem);
  ASSERT_TRUE(load.ok()) << load.error().ToString();
  auto db = std::make_shared<HydroDatabase>(load->database);
  const Keeping keep = StationKeeping(*db);

  DatabaseVesselSpec spec;
  spec.id = "supply";
  spec.hull = {82.8, 19.2, 6.0, 8.0};
  spec.database = db;
  spec.mooring_stiffness = keep.mooring;
  spec.damping_ratio = keep.zeta;
  // Fitted to 0.5 %: the fit uses the causal Im K of B where the database's low-frequency A
  // contradicts its B (docs/radiation.md); at the 1 % target that costs the heave RAO near its
  // resonance up to 2.8 % against the frequency domain, which uses the database's A as it is.
  spec.radiation.rational.target_error = 0.005;
  // Strip theory's A(w) and B(w) above ~2 rad/s are not those of one causal K(iw): with them the
  // heave and pitch fits plateau at 4-7 % error (docs/radiation.md); below, 0.5 %.
  spec.radiation.omega_max_radps = 2.0;
  VesselModel vessel;
  DatabaseVesselReport report;
  ASSERT_EQ(MakeDatabaseVessel(spec, &vessel, &report), "");
  std::printf("supply: %d radiation states; natural periods heave %.2f roll %.2f pitch %.2f s\n",
              report.radiation.num_states, 2 * kPi / report.natural_frequency_radps[2],
              2 * kPi / report.natural_frequency_radps[3],
              2 * kPi / report.natural_frequency_radps[4]);
  const auto omegas = AroundResonances(report.natural_frequency_radps, db->excitation_omega_radps);
  ASSERT_GE(omegas.size(), 5u);
  RaoCheck check("supply", vessel, WithMooring(*db, keep.mooring), report.total_linear_damping);
  check.Run(omegas, {180.0, 140.0, 90.0}, 0.03, {2, 4}, 0.05);
  std::printf(
      "supply: %d amplitudes compared with the frequency domain, worst %.2f %%; "
      "%d with .re1, worst %.2f %%\n",
      check.result().compared, 100 * check.result().worst_relative, check.source_result().compared,
      100 * check.source_result().worst_relative);
}

}  // namespace
}  // namespace liftsim
