#include "liftsim/scenarios/loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/crane_control/load_chart.h"
#include "liftsim/rt_core/crane_kinematics.h"
#include "liftsim/rt_core/rigging/rigging_loads.h"
#include "liftsim/rt_core/step.h"
#include "liftsim/rt_core/vessel_dynamics.h"

namespace liftsim::scenarios {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string ScenarioPath(const std::string& name) {
  return std::string(LIFTSIM_SCENARIOS_DIR) + "/" + name;
}
std::string DataPath(const std::string& name) {
  return ScenarioPath("test/data/" + name);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 1-based line and column of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "'" << needle << "' not in the text";
    return -1;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}
int ColumnOf(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  const std::size_t line_start = text.rfind('\n', pos);
  return static_cast<int>(pos - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
}

// The error with `key`, or nullptr (the test then fails with all errors listed).
const ScenarioError* Find(const LoadResult& r, const std::string& key) {
  for (const ScenarioError& e : r.errors) {
    if (e.key == key) return &e;
  }
  ADD_FAILURE() << "no error with key '" << key << "' among:\n" << FormatErrors(r.errors);
  return nullptr;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in the text";
    return text;
  }
  return text.replace(pos, from.size(), to);
}

// A valid scenario: one vessel, one crane on it, one payload outboard.
const std::string kValid = R"(liftsim_scenario: 1
name: test_lift
vessels:
  - id: barge
    hull: {type: box, length_m: 80, beam_m: 20, draft_m: 5, depth_m: 8}
    cog_m: [0, 0, 0]
    radii_of_gyration_m: [7, 20, 20]
cranes:
  - id: main
    vessel: barge
    base: {position_m: [-30, -5, 3]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: -90, max_speed_degps: 5, max_accel_degps2: 4}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 1}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.25}
    wire: {ea_N: 1.0e8}
    payload: box1
payloads:
  - id: box1
    shape: {type: box, size_m: [2, 3, 4]}
    mass_kg: 5000
)";

LoadResult Load(const std::string& text) {
  return LoadScenarioText(text, "test.yaml");
}

// --- the shipped scenario ----------------------------------------------------------------------

TEST(LoaderTest, ShippedScenarioLoadsWithDocumentedValues) {
  const std::string path = ScenarioPath("osv_lift_in_air.yaml");
  const LoadResult r = LoadScenarioFile(path);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.errors.empty());
  const Scenario& s = *r.scenario;
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.text, ReadFile(path));
  EXPECT_THAT(s.description, HasSubstr("OSV"));

  const Model& m = s.model;
  EXPECT_EQ(m.name, "osv_lift_in_air");
  EXPECT_DOUBLE_EQ(m.dt_s, 0.001);
  EXPECT_DOUBLE_EQ(m.gravity_mps2, 9.80665);
  EXPECT_DOUBLE_EQ(m.water_density_kgpm3, 1025.0);

  ASSERT_EQ(m.vessels.size(), 1u);
  const VesselModel& v = m.vessels[0];
  EXPECT_EQ(v.id, "osv");
  EXPECT_DOUBLE_EQ(v.hull.length_m, 82.8);
  EXPECT_DOUBLE_EQ(v.hull.beam_m, 19.2);
  EXPECT_DOUBLE_EQ(v.hull.draft_m, 6.0);
  EXPECT_DOUBLE_EQ(v.hull.depth_m, 8.0);
  const double mass = 1025.0 * 82.8 * 19.2 * 6.0;  // rho L B T
  EXPECT_NEAR(v.mass_kg, mass, 1e-9 * mass);
  EXPECT_TRUE(v.p_VG.isApprox(Vec3(0.0, 0.0, 1.3)));
  EXPECT_NEAR(v.I_G_V(0, 0), mass * 6.72 * 6.72, 1e-9 * mass * 6.72 * 6.72);
  EXPECT_NEAR(v.I_G_V(1, 1), mass * 20.7 * 20.7, 1e-9 * mass * 20.7 * 20.7);
  EXPECT_NEAR(v.I_G_V(2, 2), mass * 20.7 * 20.7, 1e-9 * mass * 20.7 * 20.7);
  // The mooring gives surge, sway and yaw natural periods of about 100 s, as the file says.
  for (const int i : {0, 1, 5}) {
    const double inertia = v.rigid_body_mass(i, i) + v.added_mass(i, i);
    ASSERT_GT(v.restoring(i, i), 0.0) << "DOF " << i;
    const double period = 2 * std::numbers::pi * std::sqrt(inertia / v.restoring(i, i));
    EXPECT_NEAR(period, 100.0, 5.0) << "DOF " << i;
  }

  ASSERT_EQ(m.cranes.size(), 1u);
  const CraneModel& c = m.cranes[0];
  EXPECT_EQ(c.id, "main");
  EXPECT_EQ(c.vessel_index, 0);
  EXPECT_EQ(c.payload_index, 0);
  EXPECT_TRUE(c.X_VC.p_AB.isApprox(Vec3(-30.0, -6.5, 2.0)));
  EXPECT_NEAR(c.X_VC.q_AB.angularDistance(Quat::Identity()), 0.0, 1e-12);
  EXPECT_TRUE(c.p_CF.isApprox(Vec3(1.5, 0.0, 4.0)));
  EXPECT_DOUBLE_EQ(c.boom_length_m, 30.0);
  EXPECT_FALSE(c.slew.limited);
  EXPECT_DOUBLE_EQ(c.slew.max_speed, 6 * kDeg);
  EXPECT_DOUBLE_EQ(c.slew.max_accel, 3 * kDeg);
  EXPECT_TRUE(c.luff.limited);
  EXPECT_DOUBLE_EQ(c.luff.min, 10 * kDeg);
  EXPECT_DOUBLE_EQ(c.luff.max, 80 * kDeg);
  EXPECT_DOUBLE_EQ(c.luff.max_speed, 3 * kDeg);
  EXPECT_TRUE(c.hoist.limited);
  EXPECT_DOUBLE_EQ(c.hoist.min, 2.0);
  EXPECT_DOUBLE_EQ(c.hoist.max, 200.0);
  EXPECT_DOUBLE_EQ(c.hoist.max_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.hoist.max_accel, 0.5);
  EXPECT_DOUBLE_EQ(c.rigging.wire.ea_N, 2.6e8);
  EXPECT_DOUBLE_EQ(c.rigging.wire.ca_Ns, 0.02 * 2.6e8);  // the documented default

  ASSERT_EQ(m.initial.cranes.size(), 1u);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].slew_rad, -90 * kDeg);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].luff_rad, 70 * kDeg);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 20.0);

  ASSERT_EQ(m.payloads.size(), 1u);
  const PayloadModel& p = m.payloads[0];
  EXPECT_EQ(p.id, "box1");
  EXPECT_DOUBLE_EQ(p.mass_kg, 50000.0);
  EXPECT_TRUE(p.size_m.isApprox(Vec3(4.0, 4.0, 2.0)));
  EXPECT_TRUE(c.rigging.p_LA.isApprox(Vec3(0.0, 0.0, 1.0)));  // the payload's attachment_m
  EXPECT_NEAR(p.I_L(0, 0), 50000.0 * (16.0 + 4.0) / 12.0, 1e-6);
}

TEST(LoaderTest, EveryScenarioOfTheLibraryLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LIFTSIM_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const LoadResult r = LoadScenarioFile(entry.path().string());
    EXPECT_TRUE(r.ok()) << FormatErrors(r.errors);
  }
  EXPECT_GE(count, 1);
}

TEST(LoaderTest, DocumentedExampleLoads) {
  const std::string doc = ReadFile(std::string(LIFTSIM_SCENARIOS_DIR) + "/../docs/scenarios.md");
  const std::size_t begin = doc.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const LoadResult r = Load(doc.substr(begin + 8, end - begin - 8));
  EXPECT_TRUE(r.ok()) << FormatErrors(r.errors);
}

// Every complete scenario in docs/scenarios.md (the ```yaml blocks that start with the version:
// the main example, the two-crane lift, the lift off a barge) loads.
TEST(LoaderTest, EveryDocumentedScenarioLoads) {
  const std::string doc = ReadFile(std::string(LIFTSIM_SCENARIOS_DIR) + "/../docs/scenarios.md");
  int count = 0;
  for (std::size_t begin = doc.find("```yaml\n"); begin != std::string::npos;
       begin = doc.find("```yaml\n", begin + 8)) {
    const std::size_t end = doc.find("```", begin + 8);
    ASSERT_NE(end, std::string::npos);
    const std::string text = doc.substr(begin + 8, end - begin - 8);
    if (text.rfind("liftsim_scenario:", 0) != 0) continue;
    ++count;
    const LoadResult r = Load(text);
    EXPECT_TRUE(r.ok()) << text.substr(0, 60) << "\n" << FormatErrors(r.errors);
    if (!r.ok()) continue;
    const Model& m = r.scenario->model;
    if (m.name == "two_crane_lift") {
      ASSERT_EQ(m.cranes.size(), 2u);
      EXPECT_EQ(m.cranes[0].payload_index, 0);
      EXPECT_EQ(m.cranes[1].payload_index, 0);
    } else if (m.name == "quay_lift_off_barge") {
      EXPECT_TRUE(m.cranes[0].rigging.has_hook);
      ASSERT_EQ(m.initial.payloads.size(), 1u);
      EXPECT_TRUE(m.initial.payloads[0].resting);
      EXPECT_EQ(m.contacts.pairs.size(), 2u);  // the box with the hull and the seabed
    }
  }
  EXPECT_EQ(count, 3);
}

// --- model values ------------------------------------------------------------------------------

TEST(LoaderTest, ValidTextGivesModelWithDefaults) {
  const LoadResult r = Load(kValid);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  EXPECT_EQ(r.scenario->path, "test.yaml");
  EXPECT_EQ(r.scenario->text, kValid);
  EXPECT_EQ(r.scenario->description, "");
  // simulation and environment left out: defaults.
  EXPECT_DOUBLE_EQ(m.dt_s, 0.001);
  EXPECT_DOUBLE_EQ(m.gravity_mps2, 9.80665);
  EXPECT_DOUBLE_EQ(m.water_density_kgpm3, 1025.0);
  // Vessel without mooring: free drift (no restoring in surge, sway, yaw).
  EXPECT_DOUBLE_EQ(m.vessels[0].restoring(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.vessels[0].restoring(5, 5), 0.0);
  EXPECT_NEAR(m.vessels[0].mass_kg, 1025.0 * 80 * 20 * 5, 1e-6);
  // Base without yaw_deg: yaw 0.
  EXPECT_NEAR(m.cranes[0].X_VC.q_AB.angularDistance(Quat::Identity()), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.cranes[0].rigging.wire.ca_Ns, 0.02 * 1.0e8);
  EXPECT_DOUBLE_EQ(m.cranes[0].luff.max_accel, 1 * kDeg);
  EXPECT_DOUBLE_EQ(m.cranes[0].hoist.max_accel, 0.25);
  // Attachment left out: top centre.
  EXPECT_TRUE(m.cranes[0].rigging.p_LA.isApprox(Vec3(0.0, 0.0, 2.0)));
  // The rigging, control and contact defaults.
  const rigging::RiggingModel& rig = m.cranes[0].rigging;
  EXPECT_EQ(rig.wire.n_falls, 1);
  EXPECT_DOUBLE_EQ(rig.wire.efficiency, 1.0);
  EXPECT_DOUBLE_EQ(rig.wire.mass_per_length_kgpm, 0.0);
  EXPECT_DOUBLE_EQ(rig.wire.fixed_length_m, 0.0);
  EXPECT_DOUBLE_EQ(rig.winch.power_W, 0.0);
  EXPECT_TRUE(std::isinf(rig.winch.brake_capacity_N));
  EXPECT_DOUBLE_EQ(rig.winch.drum_equivalent_mass_kg, 1000.0);
  EXPECT_FALSE(rig.has_hook);
  EXPECT_EQ(rig.num_slings, 0);
  EXPECT_TRUE(m.cranes[0].control.charts.empty());
  EXPECT_FALSE(m.cranes[0].control.aops.enabled);
  EXPECT_FALSE(m.cranes[0].control.has_ahc);
  EXPECT_FALSE(m.cranes[0].control.has_constant_tension);
  EXPECT_TRUE(m.initial.payloads.empty());
  EXPECT_EQ(m.contacts.shapes.size(), 2u);  // payload and hull, no seabed in deep water
  EXPECT_EQ(m.contacts.pairs.size(), 1u);
}

TEST(LoaderTest, OptionalKeysAreRead) {
  std::string text = Replace(kValid, "name: test_lift\n",
                             "name: test_lift\ndescription: a test\n"
                             "simulation: {dt_s: 0.002, gravity_mps2: 9.81}\n"
                             "environment: {water_density_kgpm3: 1000}\n");
  text = Replace(text, "base: {position_m: [-30, -5, 3]}",
                 "base: {position_m: [-30, -5, 3], yaw_deg: 90}");
  // Base turned 90 deg: slew -180 deg points the boom to starboard, outboard.
  text = Replace(text, "slew: {initial_deg: -90,",
                 "slew: {min_deg: -180, max_deg: 0, initial_deg: -180,");
  text = Replace(text, "wire: {ea_N: 1.0e8}", "wire: {ea_N: 1.0e8, ca_Ns: 0}");
  text = Replace(text, "    radii_of_gyration_m: [7, 20, 20]\n",
                 "    radii_of_gyration_m: [7, 20, 20]\n"
                 "    damping_ratio: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]\n"
                 "    mooring: {surge_Npm: 1.0e4, sway_Npm: 2.0e4, yaw_Nmprad: 3.0e7}\n");
  text = Replace(text, "    mass_kg: 5000\n", "    mass_kg: 5000\n    attachment_m: [0, 0, 5]\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  EXPECT_EQ(r.scenario->description, "a test");
  EXPECT_DOUBLE_EQ(m.dt_s, 0.002);
  EXPECT_DOUBLE_EQ(m.gravity_mps2, 9.81);
  EXPECT_DOUBLE_EQ(m.water_density_kgpm3, 1000.0);
  EXPECT_NEAR(m.vessels[0].mass_kg, 1000.0 * 80 * 20 * 5, 1e-6);
  EXPECT_DOUBLE_EQ(m.vessels[0].restoring(0, 0), 1.0e4);
  EXPECT_DOUBLE_EQ(m.vessels[0].restoring(1, 1), 2.0e4);
  EXPECT_DOUBLE_EQ(m.vessels[0].restoring(5, 5), 3.0e7);
  const Vec3 x_V = m.cranes[0].X_VC.q_AB * Vec3::UnitX();  // yaw 90 deg: C's x is V's y
  EXPECT_TRUE(x_V.isApprox(Vec3::UnitY(), 1e-12)) << x_V.transpose();
  EXPECT_TRUE(m.cranes[0].slew.limited);
  EXPECT_DOUBLE_EQ(m.cranes[0].slew.min, -180 * kDeg);
  EXPECT_DOUBLE_EQ(m.cranes[0].slew.max, 0.0);
  EXPECT_DOUBLE_EQ(m.cranes[0].rigging.wire.ca_Ns, 0.0);
  EXPECT_TRUE(m.cranes[0].rigging.p_LA.isApprox(Vec3(0.0, 0.0, 5.0)));
}

TEST(LoaderTest, FixedCraneHasNoVesselAndPayloadIsOptional) {
  std::string text = Replace(kValid, "    vessel: barge\n", "");
  text = Replace(text, "    payload: box1\n", "");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.cranes[0].vessel_index, -1);
  EXPECT_EQ(r.scenario->model.cranes[0].payload_index, -1);
}

TEST(LoaderTest, IndicesFollowListOrder) {
  std::string text = Replace(kValid, "payloads:\n",
                             "payloads:\n  - id: spare\n    shape: {type: box, size_m: [1, 1, 1]}\n"
                             "    mass_kg: 100\n");
  text = Replace(text, "vessels:\n",
                 "vessels:\n  - id: tug\n    hull: {type: box, length_m: 30, beam_m: 10, "
                 "draft_m: 3, depth_m: 5}\n    cog_m: [0, 0, 0]\n"
                 "    radii_of_gyration_m: [3, 8, 8]\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.cranes[0].vessel_index, 1);
  EXPECT_EQ(r.scenario->model.cranes[0].payload_index, 1);
  EXPECT_EQ(r.scenario->model.vessels[1].id, "barge");
  EXPECT_EQ(r.scenario->model.payloads[1].id, "box1");
}

// --- errors: each kind, with file, 1-based line and dotted key -----------------------------------

TEST(LoaderTest, YamlSyntaxErrorHasOneBasedPosition) {
  const std::string path = DataPath("syntax_error.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  const ScenarioError& e = r.errors[0];
  EXPECT_EQ(e.file, path);
  EXPECT_EQ(e.line, LineOf(text, "base: {position_m: [0, 0, 0}"));
  EXPECT_EQ(e.column, ColumnOf(text, "}\n    boom_length_m"));  // where yaml-cpp sees it
  EXPECT_EQ(e.key, "");
  EXPECT_THAT(e.message, HasSubstr("YAML syntax error"));
}

TEST(LoaderTest, TabIndentationIsASyntaxError) {
  const LoadResult r = Load("liftsim_scenario: 1\nname: x\n\tcranes: []\n");
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  EXPECT_EQ(r.errors[0].line, 3);
  EXPECT_THAT(r.errors[0].message, HasSubstr("tab"));
}

TEST(LoaderTest, UnknownKeySuggestsClosestKnownKey) {
  const std::string path = DataPath("unknown_key.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  const ScenarioError* typo = Find(r, "cranes[0].boom_lenght_m");
  ASSERT_NE(typo, nullptr);
  EXPECT_EQ(typo->file, path);
  EXPECT_EQ(typo->line, LineOf(text, "boom_lenght_m: 20"));
  EXPECT_EQ(typo->column, 5);
  EXPECT_THAT(typo->message, HasSubstr("unknown key 'boom_lenght_m'"));
  EXPECT_THAT(typo->message, HasSubstr("did you mean 'boom_length_m'?"));
  // The misspelt key leaves the real one missing: reported at the crane's mapping.
  const ScenarioError* missing = Find(r, "cranes[0].boom_length_m");
  ASSERT_NE(missing, nullptr);
  EXPECT_EQ(missing->line, LineOf(text, "- id: yard"));
  EXPECT_THAT(missing->message, HasSubstr("missing required key 'boom_length_m'"));
  // Nothing close to 'colour': the known keys are listed instead.
  const ScenarioError* colour = Find(r, "colour");
  ASSERT_NE(colour, nullptr);
  EXPECT_EQ(colour->line, LineOf(text, "colour: red"));
  EXPECT_THAT(colour->message, HasSubstr("expected one of: liftsim_scenario, name"));
  EXPECT_EQ(r.errors.size(), 3u) << FormatErrors(r.errors);
}

TEST(LoaderTest, UnitLessKeySuggestsKeyWithUnit) {
  const LoadResult r = Load(Replace(kValid, "boom_length_m: 20", "boom_length: 20"));
  const ScenarioError* e = Find(r, "cranes[0].boom_length");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("did you mean 'boom_length_m'?"));
  const LoadResult r2 =
      Load(Replace(kValid, "name: test_lift\n", "name: test_lift\nsimulation: {dt: 0.01}\n"));
  const ScenarioError* e2 = Find(r2, "simulation.dt");
  ASSERT_NE(e2, nullptr);
  EXPECT_THAT(e2->message, HasSubstr("did you mean 'dt_s'?"));
}

TEST(LoaderTest, WrongTypesAreReported) {
  const std::string path = DataPath("wrong_type.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  struct Expected {
    const char* key;
    const char* line_text;
    const char* message;
  };
  const Expected expected[] = {
      {"vessels[0].hull", "hull: box", "expected a mapping"},
      {"vessels[0].cog_m", "cog_m: 1.3", "expected a list of 3 numbers, got '1.3'"},
      {"vessels[0].radii_of_gyration_m[1]", "ten", "expected a finite number, got 'ten'"},
      {"cranes[0].base.position_m", "position_m: [0, 0]",
       "expected a list of 3 numbers, got 2 items"},
      {"cranes[0].boom_length_m", "thirty", "expected a finite number, got 'thirty'"},
      {"payloads[0].mass_kg", "\"5000\"", "numbers are written without quotes"},
  };
  for (const Expected& x : expected) {
    const ScenarioError* e = Find(r, x.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->file, path);
    EXPECT_EQ(e->line, LineOf(text, x.line_text)) << x.key;
    EXPECT_THAT(e->message, HasSubstr(x.message)) << x.key;
  }
  EXPECT_EQ(r.errors.size(), std::size(expected)) << FormatErrors(r.errors);
  // The value's column for scalars: 'thirty' starts at column 20.
  EXPECT_EQ(Find(r, "cranes[0].boom_length_m")->column, ColumnOf(text, "thirty"));
}

TEST(LoaderTest, NonFiniteAndOddNumbersAreRejected) {
  for (const char* bad : {".inf", ".nan", "nan", "inf", "0x10", "1_000", "1e400", "20m", "true"}) {
    const LoadResult r =
        Load(Replace(kValid, "boom_length_m: 20", std::string("boom_length_m: ") + bad));
    const ScenarioError* e = Find(r, "cranes[0].boom_length_m");
    ASSERT_NE(e, nullptr) << bad;
    EXPECT_THAT(e->message, HasSubstr("expected a finite number")) << bad;
  }
  for (const char* good : {"+20", "20.", "2e1", "2.0E+1", "!!float 20"}) {
    const LoadResult r =
        Load(Replace(kValid, "boom_length_m: 20", std::string("boom_length_m: ") + good));
    ASSERT_TRUE(r.ok()) << good << "\n" << FormatErrors(r.errors);
    EXPECT_DOUBLE_EQ(r.scenario->model.cranes[0].boom_length_m, 20.0) << good;
  }
}

TEST(LoaderTest, MissingRequiredKeysAreReportedAtTheirMapping) {
  const std::string path = DataPath("missing_key.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  const ScenarioError* name = Find(r, "name");
  ASSERT_NE(name, nullptr);
  EXPECT_EQ(name->line, LineOf(text, "liftsim_scenario: 1"));
  EXPECT_EQ(name->column, 1);
  const ScenarioError* hoist = Find(r, "cranes[0].hoist");
  ASSERT_NE(hoist, nullptr);
  EXPECT_EQ(hoist->line, LineOf(text, "- id: yard"));
  EXPECT_THAT(hoist->message, HasSubstr("missing required key 'hoist'"));
  const ScenarioError* max_deg = Find(r, "cranes[0].luff.max_deg");
  ASSERT_NE(max_deg, nullptr);
  EXPECT_EQ(max_deg->line, LineOf(text, "luff:"));
  EXPECT_EQ(max_deg->column, ColumnOf(text, "{initial_deg: 45"));
  const ScenarioError* ea = Find(r, "cranes[0].wire.ea_N");
  ASSERT_NE(ea, nullptr);
  EXPECT_EQ(ea->line, LineOf(text, "wire:"));
  EXPECT_EQ(r.errors.size(), 4u) << FormatErrors(r.errors);
}

TEST(LoaderTest, MissingVersionAndCranes) {
  const LoadResult r = Load("name: x\n");
  const ScenarioError* v = Find(r, "liftsim_scenario");
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->message, HasSubstr("liftsim_scenario: 1"));
  EXPECT_NE(Find(r, "cranes"), nullptr);
  EXPECT_EQ(r.errors.size(), 2u) << FormatErrors(r.errors);
}

TEST(LoaderTest, UnsupportedVersion) {
  const LoadResult r = Load(Replace(kValid, "liftsim_scenario: 1", "liftsim_scenario: 2"));
  const ScenarioError* v = Find(r, "liftsim_scenario");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->line, 1);
  EXPECT_EQ(v->column, 19);
  EXPECT_THAT(v->message, HasSubstr("unsupported format version 2"));
  EXPECT_EQ(r.errors.size(), 1u);
}

TEST(LoaderTest, OutOfRangeValuesAreReported) {
  const std::string path = DataPath("out_of_range.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  struct Expected {
    const char* key;
    const char* line_text;
    const char* message;
  };
  const Expected expected[] = {
      {"simulation.dt_s", "dt_s: 0.5", "must be in (0, 0.1] (got 0.5)"},
      {"cranes[0].boom_length_m", "boom_length_m: -20", "must be > 0 (got -20)"},
      {"cranes[0].luff.initial_deg", "initial_deg: 85",
       "must be within [min_deg, max_deg] = [10, 80]"},
      {"cranes[0].hoist.max_paid_out_m", "max_paid_out_m: 50",
       "must be greater than min_paid_out_m (60)"},
      {"payloads[0].mass_kg", "mass_kg: 0", "must be > 0 (got 0)"},
  };
  for (const Expected& x : expected) {
    const ScenarioError* e = Find(r, x.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->file, path);
    EXPECT_EQ(e->line, LineOf(text, x.line_text)) << x.key;
    EXPECT_THAT(e->message, HasSubstr(x.message)) << x.key;
  }
  EXPECT_EQ(r.errors.size(), std::size(expected)) << FormatErrors(r.errors);
}

TEST(LoaderTest, RangeChecksOfEachBlock) {
  struct Case {
    const char* from;
    const char* to;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {"name: test_lift\n", "name: test_lift\nsimulation: {gravity_mps2: -9.81}\n",
       "simulation.gravity_mps2", "must be in (0, 30]"},
      {"name: test_lift\n", "name: test_lift\nenvironment: {water_density_kgpm3: 10}\n",
       "environment.water_density_kgpm3", "must be in [900, 1300]"},
      {"draft_m: 5", "draft_m: 8", "vessels[0].hull.draft_m", "must be less than depth_m"},
      {"length_m: 80", "length_m: 0", "vessels[0].hull.length_m", "must be > 0"},
      {"radii_of_gyration_m: [7, 20, 20]", "radii_of_gyration_m: [7, -20, 20]",
       "vessels[0].radii_of_gyration_m[1]", "must be > 0 (got -20)"},
      {"radii_of_gyration_m: [7, 20, 20]\n",
       "radii_of_gyration_m: [7, 20, 20]\n    damping_ratio: [0, 0, 0, 3, 0, 0]\n",
       "vessels[0].damping_ratio[3]", "must be in [0, 2]"},
      {"radii_of_gyration_m: [7, 20, 20]\n",
       "radii_of_gyration_m: [7, 20, 20]\n    mooring: {sway_Npm: -1}\n",
       "vessels[0].mooring.sway_Npm", "must be >= 0"},
      {"cog_m: [0, 0, 0]", "cog_m: [50, 0, 0]", "vessels[0].cog_m", "outside the hull"},
      {"cog_m: [0, 0, 0]", "cog_m: [0, 0, -6]", "vessels[0].cog_m", "below the keel"},
      {"cog_m: [0, 0, 0]", "cog_m: [0, 0, 5]", "vessels[0].cog_m", "unstable in roll"},
      {"base: {position_m: [-30, -5, 3]}", "base: {position_m: [-30, -5, 3], yaw_deg: 400}",
       "cranes[0].base.yaw_deg", "must be in [-360, 360]"},
      {"base: {position_m: [-30, -5, 3]}", "base: {position_m: [-30, -15, 3]}",
       "cranes[0].base.position_m", "is not on vessel 'barge'"},
      {"slew: {initial_deg: -90,", "slew: {min_deg: 0, max_deg: 90, initial_deg: -90,",
       "cranes[0].slew.initial_deg", "must be within [min_deg, max_deg] = [0, 90]"},
      {"slew: {initial_deg: -90,", "slew: {min_deg: -180, initial_deg: -90,",
       "cranes[0].slew.max_deg", "given together"},
      {"slew: {initial_deg: -90,", "slew: {initial_deg: 720,", "cranes[0].slew.initial_deg",
       "must be in [-360, 360]"},
      {"max_accel_degps2: 4}", "max_accel_degps2: 0}", "cranes[0].slew.max_accel_degps2",
       "must be > 0"},
      {"luff: {initial_deg: 45, min_deg: 10, max_deg: 80",
       "luff: {initial_deg: 45, min_deg: 50, max_deg: 40", "cranes[0].luff.max_deg",
       "must be greater than min_deg (50)"},
      {"max_deg: 80", "max_deg: 95", "cranes[0].luff.max_deg", "must be in [-90, 90]"},
      {"min_deg: 10", "min_deg: -10", "cranes[0].luff.min_deg", "boom tip is"},
      {"initial_paid_out_m: 10", "initial_paid_out_m: 60", "cranes[0].hoist.initial_paid_out_m",
       "must be within [min_paid_out_m, max_paid_out_m] = [1, 50]"},
      {"min_paid_out_m: 1", "min_paid_out_m: 0", "cranes[0].hoist.min_paid_out_m", "must be > 0"},
      {"wire: {ea_N: 1.0e8}", "wire: {ea_N: 0}", "cranes[0].wire.ea_N", "must be > 0"},
      {"wire: {ea_N: 1.0e8}", "wire: {ea_N: 1.0e8, ca_Ns: -1}", "cranes[0].wire.ca_Ns",
       "must be >= 0"},
      {"size_m: [2, 3, 4]", "size_m: [2, 0, 4]", "payloads[0].shape.size_m[1]", "must be > 0"},
      {"type: box, size_m", "type: sphere, size_m", "payloads[0].shape.type",
       "unsupported type 'sphere'"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(kValid, c.from, c.to);
    const LoadResult r = Load(text);
    EXPECT_FALSE(r.ok()) << c.to;
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.to;
    EXPECT_EQ(r.errors.size(), 1u) << c.to << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderTest, BoomTipBelowBaseSuggestsMinimumLuff) {
  // boom_foot_m z 2, boom 20 m: the tip reaches the base plane at asin(-2 / 20) = -5.74 deg.
  const LoadResult r = Load(Replace(kValid, "min_deg: 10", "min_deg: -10"));
  const ScenarioError* e = Find(r, "cranes[0].luff.min_deg");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("min_deg must be > -5.7"));
  EXPECT_TRUE(Load(Replace(kValid, "min_deg: 10", "min_deg: -5")).ok());
}

TEST(LoaderTest, PayloadMustStartClearOfTheBoomTip) {
  // Attached at its CoG, the 4 m high box reaches 2 m above the attachment.
  std::string text =
      Replace(kValid, "    mass_kg: 5000\n", "    mass_kg: 5000\n    attachment_m: [0, 0, 0]\n");
  text = Replace(text, "initial_paid_out_m: 10, min_paid_out_m: 1",
                 "initial_paid_out_m: 1.5, min_paid_out_m: 1");
  const LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("payload 'box1' would start at the boom tip"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  EXPECT_TRUE(Load(Replace(text, "initial_paid_out_m: 1.5", "initial_paid_out_m: 2.5")).ok());
}

TEST(LoaderTest, PayloadMustNotStartInsideTheHull) {
  // Slewed to 0 deg, the boom points along the deck; 30 m of wire put the box below the deck.
  std::string text = Replace(kValid, "slew: {initial_deg: -90,", "slew: {initial_deg: 0,");
  text = Replace(text, "initial_paid_out_m: 10", "initial_paid_out_m: 30");
  const LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("inside the hull of vessel 'barge'"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // 10 m of wire keep it above the deck: tip z = 3 + 2 + 20 sin 45 = 19.1 m, bottom 19.1 - 10 - 4
  // = 5.1 m > deck 3 m.
  EXPECT_TRUE(Load(Replace(text, "initial_paid_out_m: 30", "initial_paid_out_m: 10")).ok());
}

TEST(LoaderTest, IdRules) {
  struct Case {
    const char* id;
    const char* message;
  };
  const Case cases[] = {
      {"\"\"", "must not be empty"},
      {"main crane", "contains ' '"},
      {"main.crane", "contains '.'"},
      {"a234567890123456789012345678901x", "32 characters long; at most 31"},
  };
  for (const Case& c : cases) {
    const LoadResult r = Load(Replace(kValid, "- id: main", std::string("- id: ") + c.id));
    const ScenarioError* e = Find(r, "cranes[0].id");
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.id;
    EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  }
  EXPECT_TRUE(Load(Replace(kValid, "- id: main", "- id: a23456789012345678901234567890-")).ok());
  EXPECT_TRUE(Load(Replace(kValid, "- id: main", "- id: Main_Crane-2")).ok());
}

TEST(LoaderTest, NameRules) {
  EXPECT_THAT(Find(Load(Replace(kValid, "name: test_lift", "name: test lift")), "name")->message,
              HasSubstr("contains ' '"));
  EXPECT_THAT(Find(Load(Replace(kValid, "name: test_lift", "name:")), "name")->message,
              HasSubstr("expected a string, got no value"));
  EXPECT_TRUE(Load(Replace(kValid, "name: test_lift", "name: test-lift.v2")).ok());
}

TEST(LoaderTest, DuplicateIdsAreReportedAtTheSecondUse) {
  const std::string path = DataPath("duplicate_id.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 2u) << FormatErrors(r.errors);
  const ScenarioError* vessel = Find(r, "vessels[1].id");
  ASSERT_NE(vessel, nullptr);
  EXPECT_EQ(vessel->file, path);
  const int first_osv = LineOf(text, "- id: osv");
  EXPECT_EQ(vessel->line, LineOf(text, "- id: osv\n    hull: {type: box, length_m: 40"));
  EXPECT_EQ(vessel->column, 9);
  EXPECT_THAT(vessel->message,
              HasSubstr("duplicate id 'osv': already used by vessel vessels[0] (line " +
                        std::to_string(first_osv) + ")"));
  const ScenarioError* payload = Find(r, "payloads[0].id");
  ASSERT_NE(payload, nullptr);
  EXPECT_EQ(payload->line, LineOf(text, "- id: main\n    shape"));
  EXPECT_THAT(payload->message, HasSubstr("already used by crane cranes[0]"));
}

TEST(LoaderTest, BadReferencesAreReported) {
  const std::string path = DataPath("bad_reference.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 4u) << FormatErrors(r.errors);
  const ScenarioError* typo = Find(r, "cranes[0].vessel");
  ASSERT_NE(typo, nullptr);
  EXPECT_EQ(typo->line, LineOf(text, "vessel: osw"));
  EXPECT_EQ(typo->column, ColumnOf(text, "osw"));
  EXPECT_THAT(typo->message, HasSubstr("no vessel has the id 'osw'; did you mean 'osv'?"));
  const ScenarioError* kind = Find(r, "cranes[1].vessel");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->line, LineOf(text, "vessel: box1"));
  EXPECT_THAT(kind->message, HasSubstr("'box1' is the id of payload payloads[0]"));
  // Shared without rigging of their own: both wires would pull at box1's attachment_m.
  const ScenarioError* first = Find(r, "cranes[0].payload");
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->line, LineOf(text, "payload: box1"));
  EXPECT_THAT(first->message, HasSubstr("payload 'box1' is shared with crane 'aft' (cranes[1])"));
  const ScenarioError* twice = Find(r, "cranes[1].payload");
  ASSERT_NE(twice, nullptr);
  EXPECT_EQ(twice->line, LineOf(text, "payload: box1\npayloads:"));
  EXPECT_THAT(twice->message, HasSubstr("is shared with crane 'fore' (cranes[0])"));
  EXPECT_THAT(twice->message, HasSubstr("rigging.attachment_m"));
}

TEST(LoaderTest, ReferenceWithoutAnyCandidates) {
  const LoadResult r = Load(Replace(kValid, "    payload: box1\n", "    payload: hook_block\n"));
  EXPECT_THAT(Find(r, "cranes[0].payload")->message, HasSubstr("(payloads: box1)"));
  std::string no_payloads = kValid.substr(0, kValid.find("payloads:"));
  const LoadResult r2 = Load(no_payloads);
  EXPECT_THAT(Find(r2, "cranes[0].payload")->message,
              HasSubstr("the scenario defines no payloads"));
}

TEST(LoaderTest, TooManyEntities) {
  const std::string path = DataPath("too_many_cranes.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  EXPECT_EQ(r.errors[0].key, "cranes");
  EXPECT_EQ(r.errors[0].line, LineOf(text, "cranes:"));
  EXPECT_THAT(r.errors[0].message,
              HasSubstr("too many cranes: 5 listed; this build supports at most " +
                        std::to_string(kMaxCranes)));

  std::string vessels = "vessels:\n";
  for (int i = 0; i <= kMaxVessels; ++i) {
    vessels += "  - id: v" + std::to_string(i) +
               "\n    hull: {type: box, length_m: 80, beam_m: 20, draft_m: 5, depth_m: 8}\n"
               "    cog_m: [0, 0, 0]\n    radii_of_gyration_m: [7, 20, 20]\n";
  }
  const LoadResult r2 = Load(Replace(kValid, "vessels:\n", vessels));
  ASSERT_EQ(r2.errors.size(), 1u) << FormatErrors(r2.errors);
  EXPECT_EQ(r2.errors[0].key, "vessels");
  EXPECT_THAT(r2.errors[0].message, HasSubstr("kMaxVessels"));

  const LoadResult r3 = Load("liftsim_scenario: 1\nname: x\ncranes: []\n");
  ASSERT_EQ(r3.errors.size(), 1u) << FormatErrors(r3.errors);
  EXPECT_EQ(r3.errors[0].key, "cranes");
  EXPECT_THAT(r3.errors[0].message, HasSubstr("at least 1 crane is required"));
}

TEST(LoaderTest, AllErrorsOfAFileAreCollectedInFileOrder) {
  const std::string path = DataPath("many_errors.yaml");
  const std::string text = ReadFile(path);
  const LoadResult r = LoadScenarioFile(path);
  EXPECT_FALSE(r.ok());
  const char* expected_keys[] = {
      "simulation.dt_s",       "vessels[0].damping_ratio",
      "cranes[0].base.yaw_dg", "cranes[0].luff.max_speed_degps",
      "cranes[0].payload",     "payloads[0].mass_kg",
  };
  ASSERT_EQ(r.errors.size(), std::size(expected_keys)) << FormatErrors(r.errors);
  int last_line = 0;
  for (std::size_t i = 0; i < r.errors.size(); ++i) {
    EXPECT_EQ(r.errors[i].key, expected_keys[i]);
    EXPECT_EQ(r.errors[i].file, path);
    EXPECT_GT(r.errors[i].line, last_line);
    last_line = r.errors[i].line;
  }
  EXPECT_EQ(r.errors[0].line, LineOf(text, "dt_s: 0"));
  EXPECT_EQ(r.errors[2].line, LineOf(text, "yaw_dg"));
  EXPECT_EQ(r.errors[5].line, LineOf(text, "five tonnes"));
}

TEST(LoaderTest, DuplicateKeysAreErrors) {
  const LoadResult r =
      Load(Replace(kValid, "boom_length_m: 20\n", "boom_length_m: 20\n    boom_length_m: 25\n"));
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  EXPECT_EQ(r.errors[0].key, "cranes[0].boom_length_m");
  EXPECT_EQ(r.errors[0].line, LineOf(kValid, "boom_length_m: 20") + 1);
  EXPECT_THAT(r.errors[0].message,
              HasSubstr("duplicate key 'boom_length_m' (first given at line " +
                        std::to_string(LineOf(kValid, "boom_length_m: 20")) + ")"));
}

TEST(LoaderTest, DocumentShapeErrors) {
  const LoadResult empty = Load("");
  ASSERT_EQ(empty.errors.size(), 1u);
  EXPECT_THAT(empty.errors[0].message, HasSubstr("no YAML document"));
  EXPECT_EQ(empty.errors[0].line, 1);

  const LoadResult list = Load("- a\n- b\n");
  ASSERT_EQ(list.errors.size(), 1u);
  EXPECT_THAT(list.errors[0].message, HasSubstr("expected a mapping"));

  const LoadResult two = Load(kValid + "---\nname: second\n");
  ASSERT_EQ(two.errors.size(), 1u) << FormatErrors(two.errors);
  EXPECT_THAT(two.errors[0].message, HasSubstr("one YAML document"));
  EXPECT_EQ(two.errors[0].line, LineOf(kValid + "---\nname: second\n", "---"));
  EXPECT_FALSE(two.ok());
}

TEST(LoaderTest, StrayTopLevelCommaIsASyntaxError) {
  // yaml-cpp 0.7's LoadAll never returns on this text; the loader must.
  for (const std::string& text : {std::string(","), "# comment\n,\n" + kValid}) {
    const LoadResult r = Load(text);
    ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
    EXPECT_EQ(r.errors[0].ToString(), "test.yaml:" + std::to_string(LineOf(text, ",")) +
                                          ":1: YAML syntax error: unexpected ','");
  }
}

TEST(LoaderTest, UnreadableFiles) {
  const LoadResult missing = LoadScenarioFile(DataPath("does_not_exist.yaml"));
  EXPECT_FALSE(missing.ok());
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].file, DataPath("does_not_exist.yaml"));
  EXPECT_EQ(missing.errors[0].line, 0);
  EXPECT_THAT(missing.errors[0].message, HasSubstr("no such file"));

  const LoadResult dir = LoadScenarioFile(DataPath(""));
  ASSERT_EQ(dir.errors.size(), 1u);
  EXPECT_THAT(dir.errors[0].message, HasSubstr("is a directory"));
}

}  // namespace
}  // namespace liftsim::scenarios

namespace liftsim::scenarios {
namespace {

constexpr const char* kWavesScenario = R"(liftsim_scenario: 1
name: waves
environment:
  water_depth_m: 150
  current_mps: [0.3, 0.0, 0.0]
  waves:
    - {type: regular, height_m: 1.0, period_s: 9.0, direction_deg: 90}
    - {type: jonswap, hs_m: 2.5, tp_s: 7.0, direction_deg: 180, frequencies: 100, seed: 7,
       spreading: {type: cos2s, exponent: 10, directions: 5}}
cranes:
  - id: c
    base: {position_m: [0, 0, 0], yaw_deg: 0}
    boom_foot_m: [1, 0, 5]
    boom_length_m: 30
    slew: {initial_deg: 0, max_speed_degps: 6, max_accel_degps2: 6}
    luff: {initial_deg: 60, min_deg: 10, max_deg: 80, max_speed_degps: 3, max_accel_degps2: 3}
    hoist: {initial_paid_out_m: 20, min_paid_out_m: 2, max_paid_out_m: 100, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 2.6e8}
)";

TEST(LoaderWavesTest, RegularAndIrregularWavesBuildTheSeaState) {
  const LoadResult r = LoadScenarioText(kWavesScenario, "waves.yaml");
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const SeaState& sea = r.scenario->model.sea;
  ASSERT_EQ(sea.components.size(), 1u + 100u * 5u);
  EXPECT_NEAR(sea.components[0].amplitude_m, 0.5, 1e-12);
  EXPECT_NEAR(sea.components[0].sin_beta, 1.0, 1e-12);  // travelling along +y
  EXPECT_DOUBLE_EQ(sea.water_depth_m, 150.0);
  EXPECT_DOUBLE_EQ(sea.current_W_mps.x(), 0.3);
  // The irregular part carries the spectrum's m0 = Hs^2 / 16.
  double m0 = 0.0;
  for (std::size_t j = 1; j < sea.components.size(); ++j) {
    m0 += 0.5 * sea.components[j].amplitude_m * sea.components[j].amplitude_m;
  }
  EXPECT_NEAR(m0, 2.5 * 2.5 / 16.0, 0.03 * 2.5 * 2.5 / 16.0);
  // The same seed gives the same sea.
  const LoadResult again = LoadScenarioText(kWavesScenario, "waves.yaml");
  EXPECT_EQ(again.scenario->model.sea.components[42].phase_rad, sea.components[42].phase_rad);
}

TEST(LoaderWavesTest, WaveErrorsNameTheKey) {
  std::string text = kWavesScenario;
  text.replace(text.find("seed: 7,"), 8, "");
  text.replace(text.find("height_m: 1.0"), 13, "height_m: -1.0");
  const LoadResult r = LoadScenarioText(text, "waves.yaml");
  ASSERT_FALSE(r.ok());
  const std::string all = FormatErrors(r.errors);
  EXPECT_NE(all.find("environment.waves[0].height_m"), std::string::npos) << all;
  EXPECT_NE(all.find("environment.waves[1].seed"), std::string::npos) << all;
}

}  // namespace
}  // namespace liftsim::scenarios

namespace liftsim::scenarios {
namespace {

// --- vessels from hydrodynamic databases ---

TEST(LoaderDatabaseTest, TheTwoBodyScenarioBuildsBothDatabaseVessels) {
  const LoadResult r = LoadScenarioFile(ScenarioPath("osv_barge_alongside.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.vessels.size(), 2u);
  for (const VesselModel& v : m.vessels) {
    ASSERT_TRUE(v.database) << v.id;
    EXPECT_GT(v.radiation.num_states, 0) << v.id;
    EXPECT_FALSE(v.excitation.empty()) << v.id;
    EXPECT_EQ(v.excitation.num_components, static_cast<int>(m.sea.components.size()));
    // A_inf is in the mass matrix: heave added mass of the same order as the mass.
    EXPECT_GT(v.added_mass(2, 2), 0.2 * v.mass_kg) << v.id;
  }
  // VERES's own mass (6362 t), the scenario's for the WAMIT barge.
  EXPECT_NEAR(m.vessels[0].mass_kg, 6.362e6, 0.01e6);
  EXPECT_EQ(m.vessels[1].mass_kg, 5.452e6);
  EXPECT_EQ(m.vessels[1].p_WV_station, Vec3(-30.0, -40.0, 0.0));
}

std::string WamitVessel(const std::string& extra, const std::string& stem) {
  return "liftsim_scenario: 1\nname: t\nvessels:\n  - id: b\n    hull: {type: wamit, stem: " +
         stem + ", length_m: 40, beam_m: 40, draft_m: 4, depth_m: 10}\n" + extra +
         "cranes:\n  - id: c\n    vessel: b\n    base: {position_m: [0, 0, 6]}\n"
         "    boom_foot_m: [0, 0, 1]\n    boom_length_m: 10\n"
         "    slew: {initial_deg: 0, max_speed_degps: 1, max_accel_degps2: 1}\n"
         "    luff: {initial_deg: 45, min_deg: 0, max_deg: 80, max_speed_degps: 1, "
         "max_accel_degps2: 1}\n"
         "    hoist: {initial_paid_out_m: 5, min_paid_out_m: 1, max_paid_out_m: 50, "
         "max_speed_mps: 1, max_accel_mps2: 1}\n"
         "    wire: {ea_N: 1.0e8}\n";
}

std::string BargeStem() {
  return ScenarioPath("data/hydro/iti_barge/barge");
}

TEST(LoaderDatabaseTest, WamitNeedsTheMassProperties) {
  const std::string text = WamitVessel("", BargeStem());
  const LoadResult r = LoadScenarioText(text, "t.yaml");
  ASSERT_FALSE(r.ok());
  const ScenarioError* e = Find(r, "vessels[0].mass_kg");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("WAMIT"));
}

TEST(LoaderDatabaseTest, AMissingDatabaseNamesTheStemAndItsLine) {
  const std::string text = WamitVessel(
      "    mass_kg: 5.0e6\n    cog_m: [0, 0, 0]\n    radii_of_gyration_m: [10, 10, 15]\n",
      "/nonexistent/barge");
  const LoadResult r = LoadScenarioText(text, "t.yaml");
  ASSERT_FALSE(r.ok());
  const ScenarioError* e = Find(r, "vessels[0].hull.stem");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("/nonexistent/barge"));
  EXPECT_EQ(e->line, LineOf(text, "hull:"));
}

TEST(LoaderDatabaseTest, BoxHullRejectsDatabaseKeys) {
  const std::string text = Replace(
      WamitVessel("    cog_m: [0, 0, 0]\n    radii_of_gyration_m: [10, 10, 15]\n", BargeStem()),
      "type: wamit, stem: " + BargeStem(), "type: box, stem: x");
  const LoadResult r = LoadScenarioText(text, "t.yaml");
  ASSERT_FALSE(r.ok());
  const ScenarioError* e = Find(r, "vessels[0].hull.stem");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("database"));
}

TEST(LoaderDatabaseTest, StationSetsTheInitialPoseAndTheMooringReference) {
  const std::string text = WamitVessel(
      "    position_m: [100, -20]\n    heading_deg: 90\n    mass_kg: 5.452e6\n"
      "    cog_m: [0, 0, -0.28]\n    radii_of_gyration_m: [11.55, 11.55, 16.33]\n"
      "    mooring: {surge_Npm: 1.0e5, sway_Npm: 1.0e5, yaw_Nmprad: 1.0e8}\n",
      BargeStem());
  const LoadResult r = LoadScenarioText(text, "t.yaml");
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const VesselModel& v = r.scenario->model.vessels[0];
  EXPECT_EQ(v.p_WV_station, Vec3(100.0, -20.0, 0.0));
  EXPECT_NEAR(v.yaw_station_rad, 90 * kDeg, 1e-15);
  const State s = MakeInitialState(r.scenario->model);
  EXPECT_NEAR(s.vessels[0].X_WV.p_AB.x(), 100.0, 1e-12);
  EXPECT_NEAR(s.vessels[0].X_WV.p_AB.y(), -20.0, 1e-12);
  EXPECT_NEAR(RollPitchYawFromQuat(s.vessels[0].X_WV.q_AB).yaw_rad, 90 * kDeg, 1e-12);
  // At the station the mooring pulls with nothing in surge, sway and yaw.
  const Vec6 w = RestoringWrench(v, s.vessels[0].X_WV);
  EXPECT_NEAR(w[0], 0.0, 1e-6);
  EXPECT_NEAR(w[1], 0.0, 1e-6);
  EXPECT_NEAR(w[5], 0.0, 1e-3);
}

}  // namespace
}  // namespace liftsim::scenarios

namespace liftsim::scenarios {
namespace {

TEST(LoaderNonlinearTest, BoxHullWithNonlinearHydrostatics) {
  std::string text = ReadFile(ScenarioPath("osv_lift_in_air.yaml"));
  text =
      Replace(text, "hull: {type: box, length_m: 82.8, beam_m: 19.2, draft_m: 6.0, depth_m: 8.0}",
              "hull: {type: box, length_m: 82.8, beam_m: 19.2, draft_m: 6.0, depth_m: 8.0, "
              "hydrostatics: nonlinear}");
  text = Replace(text, "    metacentric_height_m: [2.144, 103.6]\n", "");
  const LoadResult r = LoadScenarioText(text, ScenarioPath("osv_lift_in_air.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.scenario->model.vessels[0].nonlinear_hydrostatics);
}

TEST(LoaderNonlinearTest, MeshErrorsNameTheKey) {
  std::string text = ReadFile(ScenarioPath("osv_lift_in_air.yaml"));
  text =
      Replace(text, "hull: {type: box, length_m: 82.8, beam_m: 19.2, draft_m: 6.0, depth_m: 8.0}",
              "hull: {type: box, length_m: 82.8, beam_m: 19.2, draft_m: 6.0, depth_m: 8.0, "
              "hydrostatics: nonlinear, mesh: /no/such/hull.stl}");
  const LoadResult r = LoadScenarioText(text, "t.yaml");
  ASSERT_FALSE(r.ok());
  const ScenarioError* e = Find(r, "vessels[0].hull.mesh");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("/no/such/hull.stl"));
  // A mesh without nonlinear hydrostatics, and nonlinear hydrostatics with a database.
  std::string t2 = Replace(text, "hydrostatics: nonlinear, ", "");
  EXPECT_NE(Find(LoadScenarioText(t2, "t.yaml"), "vessels[0].hull.mesh"), nullptr);
}

}  // namespace
}  // namespace liftsim::scenarios

namespace liftsim::scenarios {
namespace {

TEST(LoaderDpTest, DpBlockEnablesTheControllerWithTunedGains) {
  std::string text = ReadFile(ScenarioPath("osv_lift_in_air.yaml"));
  text = Replace(text, "    mooring: {surge_Npm: 4.0e4, sway_Npm: 5.8e4, yaw_Nmprad: 2.7e7}\n",
                 "    dp: {bandwidth_radps: 0.05, max_thrust: [4.0e5, 3.0e5, 2.0e7]}\n");
  const LoadResult r = LoadScenarioText(text, ScenarioPath("osv_lift_in_air.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const VesselModel& v = r.scenario->model.vessels[0];
  EXPECT_TRUE(v.dp.enabled);
  EXPECT_EQ(v.dp.max_thrust, Vec3(4.0e5, 3.0e5, 2.0e7));
  EXPECT_GT(v.dp.gains.kp.minCoeff(), 0.0);
  // max_thrust is required.
  const std::string bad = Replace(text, "max_thrust: [4.0e5, 3.0e5, 2.0e7]", "damping_ratio: 0.8");
  EXPECT_NE(Find(LoadScenarioText(bad, "t.yaml"), "vessels[0].dp.max_thrust"), nullptr);
}

}  // namespace
}  // namespace liftsim::scenarios

namespace liftsim::scenarios {
namespace {

// --- hoist, wire and rigging ---------------------------------------------------------------------

TEST(LoaderRiggingTest, HoistAndWireOptionsFillTheWinchAndReeving) {
  std::string text = Replace(kValid, "max_speed_mps: 0.5, max_accel_mps2: 0.25}",
                             "max_speed_mps: 0.5, max_accel_mps2: 0.25,\n"
                             "            falls: 4, power_kW: 250, brake_capacity_N: 1.5e5,\n"
                             "            efficiency: 0.9, drum_equivalent_mass_kg: 400}");
  text = Replace(text, "wire: {ea_N: 1.0e8}",
                 "wire: {ea_N: 1.0e8, mass_kgpm: 6.5, fixed_length_m: 25}");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const CraneModel& c = r.scenario->model.cranes[0];
  const rigging::RiggingModel& rig = c.rigging;
  EXPECT_EQ(rig.wire.n_falls, 4);
  EXPECT_DOUBLE_EQ(rig.wire.efficiency, 0.9);
  EXPECT_DOUBLE_EQ(rig.wire.ea_N, 1.0e8);
  EXPECT_DOUBLE_EQ(rig.wire.ca_Ns, 0.02 * 1.0e8);
  EXPECT_DOUBLE_EQ(rig.wire.mass_per_length_kgpm, 6.5);
  EXPECT_DOUBLE_EQ(rig.wire.fixed_length_m, 25.0);
  EXPECT_DOUBLE_EQ(rig.winch.power_W, 250e3);
  EXPECT_DOUBLE_EQ(rig.winch.brake_capacity_N, 1.5e5);
  EXPECT_DOUBLE_EQ(rig.winch.drum_equivalent_mass_kg, 400.0);
  EXPECT_DOUBLE_EQ(rig.winch.max_line_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(rig.winch.max_accel_mps2, 0.25);
  EXPECT_DOUBLE_EQ(rig.winch.min_paid_out_m, 1.0);
  EXPECT_DOUBLE_EQ(rig.winch.max_paid_out_m, 50.0);
  // FinalizeModel derives the hoist drive from the winch.
  EXPECT_DOUBLE_EQ(c.hoist.max_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.hoist.max, 50.0);
  EXPECT_DOUBLE_EQ(r.scenario->model.initial.cranes[0].paid_out_m, 10.0);
}

TEST(LoaderRiggingTest, HoistAndWireOptionErrors) {
  struct Case {
    const char* from;
    const char* to;
    const char* key;
    const char* message;
  };
  const char* hoist_end = "max_accel_mps2: 0.25}";
  const Case cases[] = {
      {hoist_end, "max_accel_mps2: 0.25, falls: 0}", "cranes[0].hoist.falls",
       "must be an integer in [1, 16] (got 0)"},
      {hoist_end, "max_accel_mps2: 0.25, falls: 17}", "cranes[0].hoist.falls",
       "must be an integer in [1, 16] (got 17)"},
      {hoist_end, "max_accel_mps2: 0.25, falls: 2.5}", "cranes[0].hoist.falls",
       "expected an integer"},
      {hoist_end, "max_accel_mps2: 0.25, power_kW: 0}", "cranes[0].hoist.power_kW",
       "must be > 0 (got 0)"},
      {hoist_end, "max_accel_mps2: 0.25, brake_capacity_N: -1}", "cranes[0].hoist.brake_capacity_N",
       "must be > 0"},
      {hoist_end, "max_accel_mps2: 0.25, efficiency: 0}", "cranes[0].hoist.efficiency",
       "must be in (0, 1] (got 0)"},
      {hoist_end, "max_accel_mps2: 0.25, efficiency: 1.2}", "cranes[0].hoist.efficiency",
       "must be in (0, 1] (got 1.2)"},
      {hoist_end, "max_accel_mps2: 0.25, drum_equivalent_mass_kg: 0}",
       "cranes[0].hoist.drum_equivalent_mass_kg", "must be > 0"},
      {"wire: {ea_N: 1.0e8}", "wire: {ea_N: 1.0e8, mass_kgpm: -1}", "cranes[0].wire.mass_kgpm",
       "must be >= 0 (got -1)"},
      {"wire: {ea_N: 1.0e8}", "wire: {ea_N: 1.0e8, fixed_length_m: -3}",
       "cranes[0].wire.fixed_length_m", "must be >= 0 (got -3)"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(kValid, c.from, c.to);
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.to;
    EXPECT_EQ(e->line, LineOf(text, c.to)) << c.to;
    EXPECT_EQ(r.errors.size(), 1u) << c.to << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderRiggingTest, MoreFallsNeedMorePaidOut) {
  // Attached at its CoG, the 4 m box reaches 2 m above the attachment: with 4 falls the hook
  // hangs paid_out / 4 below the tip, so 6 m of rope put the box into the tip.
  std::string text =
      Replace(kValid, "    mass_kg: 5000\n", "    mass_kg: 5000\n    attachment_m: [0, 0, 0]\n");
  text = Replace(text, "initial_paid_out_m: 10,", "initial_paid_out_m: 6,");
  text = Replace(text, "max_accel_mps2: 0.25}", "max_accel_mps2: 0.25, falls: 4}");
  const LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("would start at the boom tip"));
  EXPECT_THAT(e->message, HasSubstr("4 falls x that = 8 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

TEST(LoaderRiggingTest, AttachmentOverridesThePayloads) {
  const std::string text = Replace(kValid, "    wire: {ea_N: 1.0e8}\n",
                                   "    wire: {ea_N: 1.0e8}\n"
                                   "    rigging: {attachment_m: [0.5, -0.5, 2.5]}\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const rigging::RiggingModel& rig = r.scenario->model.cranes[0].rigging;
  EXPECT_FALSE(rig.has_hook);
  EXPECT_EQ(rig.p_LA, Vec3(0.5, -0.5, 2.5));
}

const char* kSlings =
    "    wire: {ea_N: 1.0e8}\n"
    "    rigging:\n"
    "      hook_mass_kg: 500\n"
    "      slings: {length_m: 5, ea_N: 5.0e7}\n";

TEST(LoaderRiggingTest, HookBlockWithFourSlingsToTheTopCorners) {
  const LoadResult r = Load(Replace(kValid, "    wire: {ea_N: 1.0e8}\n", kSlings));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const rigging::RiggingModel& rig = r.scenario->model.cranes[0].rigging;
  EXPECT_TRUE(rig.has_hook);
  EXPECT_DOUBLE_EQ(rig.hook_mass_kg, 500.0);
  ASSERT_EQ(rig.num_slings, 4);
  // The 2 m x 3 m x 4 m box: top corners at (+-1, +-1.5, 2) in L.
  for (int s = 0; s < 4; ++s) {
    const rigging::SlingModel& sl = rig.slings[static_cast<std::size_t>(s)];
    EXPECT_DOUBLE_EQ(std::abs(sl.p_LP.x()), 1.0) << s;
    EXPECT_DOUBLE_EQ(std::abs(sl.p_LP.y()), 1.5) << s;
    EXPECT_DOUBLE_EQ(sl.p_LP.z(), 2.0) << s;
    EXPECT_DOUBLE_EQ(sl.length_m, 5.0);
    EXPECT_DOUBLE_EQ(sl.ea_N, 5.0e7);
    EXPECT_DOUBLE_EQ(sl.ca_Ns, 0.02 * 5.0e7);  // like the wire's
  }
  Vec3 sum = Vec3::Zero();
  for (int s = 0; s < 4; ++s)
    sum += rig.slings[static_cast<std::size_t>(s)].p_LP;
  EXPECT_TRUE(sum.head<2>().isZero(1e-12));  // all four corners, once each
}

TEST(LoaderRiggingTest, GivenPadeyesAndSlingDamping) {
  const LoadResult r =
      Load(Replace(kValid, "    wire: {ea_N: 1.0e8}\n",
                   "    wire: {ea_N: 1.0e8}\n"
                   "    rigging:\n"
                   "      hook_mass_kg: 800\n"
                   "      slings: {length_m: 4, ea_N: 4.0e7, ca_Ns: 1.0e5,\n"
                   "               padeyes_m: [[0.8, 0, 2.2], [-0.8, 0, 2.2]]}\n"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const rigging::RiggingModel& rig = r.scenario->model.cranes[0].rigging;
  ASSERT_EQ(rig.num_slings, 2);
  EXPECT_EQ(rig.slings[0].p_LP, Vec3(0.8, 0.0, 2.2));
  EXPECT_EQ(rig.slings[1].p_LP, Vec3(-0.8, 0.0, 2.2));
  EXPECT_DOUBLE_EQ(rig.slings[1].ca_Ns, 1.0e5);
  EXPECT_DOUBLE_EQ(rig.slings[1].length_m, 4.0);
}

TEST(LoaderRiggingTest, RiggingErrors) {
  const std::string wire = "    wire: {ea_N: 1.0e8}\n";
  struct Case {
    std::string rigging;
    const char* key;
    const char* message;
    const char* at;  // the text of the reported line
  };
  const Case cases[] = {
      {"    rigging: {attachment_m: [0, 0, 2], hook_mass_kg: 500, slings: {length_m: 5, ea_N: "
       "5.0e7}}\n",
       "cranes[0].rigging.attachment_m", "give either attachment_m", "rigging: {attachment_m"},
      {"    rigging: {}\n", "cranes[0].rigging.attachment_m", "hook_mass_kg and slings",
       "rigging: {}"},
      {"    rigging: {slings: {length_m: 5, ea_N: 5.0e7}}\n", "cranes[0].rigging.hook_mass_kg",
       "missing required key 'hook_mass_kg'", "rigging: {slings"},
      {"    rigging: {hook_mass_kg: 500}\n", "cranes[0].rigging.slings",
       "missing required key 'slings'", "rigging: {hook_mass_kg"},
      {"    rigging: {hook_mass_kg: 0, slings: {length_m: 5, ea_N: 5.0e7}}\n",
       "cranes[0].rigging.hook_mass_kg", "must be > 0", "rigging: {hook_mass_kg"},
      {"    rigging: {hook_mass_kg: 500, slings: {length_m: 5}}\n", "cranes[0].rigging.slings.ea_N",
       "missing required key 'ea_N'", "rigging: {hook_mass_kg"},
      {"    rigging: {hook_mass_kg: 500, slings: {length_m: 5, ea_N: 5.0e7, padeyes_m: [[1, 0, "
       "2], [0, 1, 2], [-1, 0, 2], [0, -1, 2], [0, 0, 2]]}}\n",
       "cranes[0].rigging.slings.padeyes_m", "expected 1 to 4 points [x, y, z], got 5",
       "rigging: {hook_mass_kg"},
      {"    rigging: {hook_mass_kg: 500, slings: {length_m: 5, ea_N: 5.0e7, padeyes_m: [[1, 0, "
       "2], [0, 1]]}}\n",
       "cranes[0].rigging.slings.padeyes_m[1]", "expected a point [x, y, z]",
       "rigging: {hook_mass_kg"},
      // The box's top corners are 1.803 m from its centre: 1.5 m slings cannot meet above it.
      {"    rigging: {hook_mass_kg: 500, slings: {length_m: 1.5, ea_N: 5.0e7}}\n",
       "cranes[0].rigging.slings.length_m", "farthest padeye is 1.803 m from their centre",
       "rigging: {hook_mass_kg"},
      // A 1 kg hook between a stiff wire and stiff slings: a mode far above 1 / dt.
      {"    rigging: {hook_mass_kg: 1, slings: {length_m: 5, ea_N: 5.0e7}}\n", "cranes[0].rigging",
       "stiffest mode", "rigging: {hook_mass_kg"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(kValid, wire, wire + c.rigging);
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.rigging;
    EXPECT_EQ(e->line, LineOf(text, c.at)) << c.rigging;
    EXPECT_EQ(r.errors.size(), 1u) << c.rigging << "\n" << FormatErrors(r.errors);
  }
  // Rigging on a crane without a payload.
  const std::string text = Replace(Replace(kValid, "    payload: box1\n", ""), wire,
                                   wire + std::string(kSlings).substr(wire.size()));
  const LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].rigging");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("this crane has none: add payload: <id>"));
  EXPECT_EQ(e->line, LineOf(text, "    rigging:"));
}

// --- a payload shared by two cranes --------------------------------------------------------------

// Two cranes on the barge facing each other, their tips 0.28 m apart over the deck, both on box1.
std::string TwoCranes(const std::string& main_rigging, const std::string& aux_rigging) {
  std::string text =
      Replace(kValid, "base: {position_m: [-30, -5, 3]}", "base: {position_m: [-15, -5, 3]}");
  text = Replace(text, "slew: {initial_deg: -90,", "slew: {initial_deg: 0,");
  text = Replace(text, "    payload: box1\n",
                 main_rigging +
                     "    payload: box1\n"
                     "  - id: aux\n"
                     "    vessel: barge\n"
                     "    base: {position_m: [15, -5, 3]}\n"
                     "    boom_foot_m: [1, 0, 2]\n"
                     "    boom_length_m: 20\n"
                     "    slew: {initial_deg: 180, max_speed_degps: 5, max_accel_degps2: 4}\n"
                     "    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, "
                     "max_accel_degps2: 1}\n"
                     "    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, "
                     "max_speed_mps: 0.5, max_accel_mps2: 0.25}\n"
                     "    wire: {ea_N: 1.0e8}\n" +
                     aux_rigging + "    payload: box1\n");
  return text;
}

TEST(LoaderSharedPayloadTest, TwoCranesEachWithTheirOwnAttachment) {
  // Each wire to the half of the box below its own tip.
  const std::string text = TwoCranes("    rigging: {attachment_m: [0.5, 0, 2]}\n",
                                     "    rigging: {attachment_m: [-0.5, 0, 2]}\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.cranes.size(), 2u);
  EXPECT_EQ(m.cranes[0].payload_index, 0);
  EXPECT_EQ(m.cranes[1].payload_index, 0);
  EXPECT_EQ(m.cranes[0].rigging.p_LA, Vec3(0.5, 0.0, 2.0));
  EXPECT_EQ(m.cranes[1].rigging.p_LA, Vec3(-0.5, 0.0, 2.0));
  // Each wire carries about half the weight at rest.
  const double half = 0.5 * 5000 * 9.80665;
  EXPECT_NEAR(m.cranes[0].rigging.monitor.static_tension_N[rigging::kWireElement], half,
              0.05 * half);
  EXPECT_NEAR(m.cranes[1].rigging.monitor.static_tension_N[rigging::kWireElement], half,
              0.05 * half);
}

TEST(LoaderSharedPayloadTest, OneCraneOnASharedPayloadWithSlings) {
  const std::string text =
      TwoCranes("    rigging: {attachment_m: [-0.5, 0, 2]}\n",
                "    rigging: {hook_mass_kg: 500, slings: {length_m: 2, ea_N: 5.0e7, "
                "padeyes_m: [[0.8, 1, 2], [0.8, -1, 2]]}}\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.scenario->model.cranes[1].rigging.has_hook);
  EXPECT_EQ(r.scenario->model.cranes[1].rigging.num_slings, 2);
}

TEST(LoaderSharedPayloadTest, ASharedPayloadNeedsRiggingOnEachCrane) {
  const std::string text = TwoCranes("    rigging: {attachment_m: [-0.5, 0, 2]}\n", "");
  const LoadResult r = Load(text);
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  const ScenarioError* e = Find(r, "cranes[1].payload");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, LineOf(text, "    payload: box1\npayloads:"));
  EXPECT_THAT(e->message, HasSubstr("payload 'box1' is shared with crane 'main' (cranes[0])"));
  EXPECT_THAT(e->message, HasSubstr("needs its own rigging"));
}

// --- payloads resting at their start -------------------------------------------------------------

// The crane slewed along the deck (tip at x = -14.86, y = -5 in V, z = 19.14) above box1.
std::string Resting(const std::string& initial, bool keep_paid_out = false) {
  std::string text = Replace(kValid, "slew: {initial_deg: -90,", "slew: {initial_deg: 0,");
  if (!keep_paid_out) text = Replace(text, "initial_paid_out_m: 10, ", "");
  return Replace(text, "    mass_kg: 5000\n", "    mass_kg: 5000\n" + initial);
}

TEST(LoaderRestingTest, PayloadOnTheDeckWithTheRopeJustTaut) {
  const std::string text =
      Resting("    initial: {on: barge, position_m: [-15, -5], yaw_deg: 90}\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.initial.payloads.size(), 1u);
  const InitialConditions::Payload& p = m.initial.payloads[0];
  EXPECT_TRUE(p.resting);
  EXPECT_EQ(p.vessel_index, 0);
  // The box bottom on the deck: deck top z = depth - draft = 3 m, half height 2 m.
  EXPECT_EQ(p.X_PL.p_AB, Vec3(-15.0, -5.0, 5.0));
  EXPECT_NEAR(p.X_PL.q_AB.angularDistance(Quat(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitZ()))), 0.0,
              1e-12);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 0.0);  // just taut
  // The initial state: rope just taut from the tip to the top centre (z 7 m on the deck).
  const State s = MakeInitialState(m);
  const double tip_z = 3 + 2 + 20 * std::sin(45 * kDeg);
  EXPECT_NEAR(s.cranes[0].rigging.winch.paid_out_m, tip_z - 7.0, 0.2);
}

TEST(LoaderRestingTest, GivenHeightPaidOutAndWorldPose) {
  // A given z and paid-out length are kept.
  LoadResult r = Load(
      Resting("    initial: {on: barge, position_m: [-15, -5, 5.5]}\n", /*keep_paid_out=*/true));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.initial.payloads[0].X_PL.p_AB, Vec3(-15.0, -5.0, 5.5));
  EXPECT_DOUBLE_EQ(r.scenario->model.initial.cranes[0].paid_out_m, 10.0);
  // On the world (on a quay, its top at z = 0): the pose in W.
  std::string text = Replace(kValid, "    vessel: barge\n", "");
  text = Replace(text, "slew: {initial_deg: -90,", "slew: {initial_deg: 0,");
  text = Replace(text, "initial_paid_out_m: 10, ", "");
  text = Replace(text, "    mass_kg: 5000\n",
                 "    mass_kg: 5000\n    initial: {on: world, position_m: [-15, -5, 2]}\n");
  text += "contacts:\n  ground:\n    - {id: quay, center_m: [-15, -5, -1], size_m: [20, 20, 2]}\n";
  r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.initial.payloads[0].vessel_index, -1);
  EXPECT_EQ(r.scenario->model.initial.payloads[0].X_PL.p_AB, Vec3(-15.0, -5.0, 2.0));
}

TEST(LoaderRestingTest, OnePerPayloadWhenAnyRests) {
  std::string text = Resting("    initial: {on: barge, position_m: [-15, -5]}\n");
  text += "  - id: spare\n    shape: {type: box, size_m: [1, 1, 1]}\n    mass_kg: 100\n";
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.initial.payloads.size(), 2u);
  EXPECT_TRUE(m.initial.payloads[0].resting);
  EXPECT_FALSE(m.initial.payloads[1].resting);
  // Two payloads and a hull: each payload with the hull, and the two with each other.
  EXPECT_EQ(m.contacts.pairs.size(), 3u);
}

TEST(LoaderRestingTest, RestingErrors) {
  struct Case {
    std::string initial;
    const char* key;
    const char* message;
    const char* at;
  };
  const Case cases[] = {
      {"    initial: {on: barge, position_m: [45, -5]}\n", "payloads[0].initial.position_m",
       "x = 45 m, y = -5 m is not on the deck of vessel 'barge' (|x| <= length_m / 2 = 40 m, "
       "|y| <= beam_m / 2 = 10 m, in V)",
       "initial:"},
      {"    initial: {on: barge, position_m: [0, 11]}\n", "payloads[0].initial.position_m",
       "is not on the deck", "initial:"},
      {"    initial: {on: world, position_m: [0, 11]}\n", "payloads[0].initial.position_m",
       "on: world needs the height", "initial:"},
      {"    initial: {on: barg, position_m: [0, 0]}\n", "payloads[0].initial.on",
       "no vessel or ground box (contacts.ground) has the id 'barg'; did you mean 'barge'?",
       "initial:"},
      {"    initial: {position_m: [0, 0]}\n", "payloads[0].initial.on", "missing required key 'on'",
       "initial:"},
      {"    initial: {on: barge, position_m: [0, 0, 1, 2]}\n", "payloads[0].initial.position_m",
       "expected a list of 2 or 3 numbers ([x, y] or [x, y, z]), got 4 items", "initial:"},
      {"    initial: {on: barge, position_m: [-15, -5], yaw_deg: 400}\n",
       "payloads[0].initial.yaw_deg", "must be in [-360, 360]", "initial:"},
      {"    initial: {on: barge, position_m: [-15, -5], pitch_deg: 4}\n",
       "payloads[0].initial.pitch_deg", "unknown key 'pitch_deg'", "initial:"},
  };
  for (const Case& c : cases) {
    const std::string text = Resting(c.initial, /*keep_paid_out=*/true);
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.initial;
    EXPECT_EQ(e->line, LineOf(text, c.at)) << c.initial;
    EXPECT_EQ(r.errors.size(), 1u) << c.initial << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderRestingTest, PaidOutIsRequiredForAHangingPayload) {
  const std::string text = Replace(kValid, "initial_paid_out_m: 10, ", "");
  const LoadResult r = Load(text);
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, LineOf(text, "hoist: {"));
  EXPECT_THAT(e->message, HasSubstr("missing required key 'initial_paid_out_m'"));
  EXPECT_THAT(e->message, HasSubstr("only when the crane's payload starts resting"));
}

TEST(LoaderRestingTest, JustTautMustBeWithinTheHookLimits) {
  // 12.14 m from the tip to the box's top centre: more than max_paid_out_m.
  std::string text = Resting("    initial: {on: barge, position_m: [-15, -5]}\n");
  text = Replace(text, "max_paid_out_m: 50", "max_paid_out_m: 11");
  LoadResult r = Load(text);
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, LineOf(text, "hoist: {"));
  EXPECT_THAT(e->message, HasSubstr("starts just taut for resting payload 'box1': 1 fall(s) x "
                                    "12.14 m from the boom tip = 12.14 m, outside"));
  // The box's top above the tip.
  text = Resting("    initial: {on: barge, position_m: [-15, -5, 20]}\n");
  r = Load(text);
  ASSERT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  EXPECT_THAT(Find(r, "cranes[0].hoist.initial_paid_out_m")->message,
              HasSubstr("not below the boom tip"));
}

// --- crane control -------------------------------------------------------------------------------

const char* kControl =
    "    control:\n"
    "      load_chart: {radius_m: [5, 10, 20], capacity_kg: [10000, 8000, 4000]}\n"
    "      derating: {hs_m: [1, 2, 3], factor: [1, 0.8, 0.5]}\n"
    "      lmi: {thresholds: [0.85, 1.0, 1.05], hysteresis: 0.03, cutout_level: 2}\n"
    "      aops: {set_point_N: 2.0e5, gain_mps_per_N: 1.0e-5, max_render_speed_mps: 0.3}\n"
    "      mops: {set_point_N: 2.0e4, gain_mps_per_N: 2.0e-5, max_speed_mps: 0.25}\n"
    "      ahc: {max_speed_mps: 0.4, max_accel_mps2: 0.2, stroke_m: 3}\n"
    "      constant_tension: {kp_mps_per_N: 1.0e-5, max_speed_mps: 0.3, max_accel_mps2: 0.2}\n";

std::string WithControl(const std::string& control) {
  return Replace(kValid, "    payload: box1\n", control + "    payload: box1\n");
}

TEST(LoaderControlTest, AllSystemsAreRead) {
  const LoadResult r = Load(WithControl(kControl));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const crane_control::CraneControlModel& c = r.scenario->model.cranes[0].control;
  ASSERT_EQ(c.charts.size(), 1u);
  EXPECT_EQ(c.configuration, 0);
  EXPECT_EQ(c.charts[0].radius_m, (std::vector<double>{5, 10, 20}));
  ASSERT_EQ(c.charts[0].capacity_N.size(), 3u);
  EXPECT_DOUBLE_EQ(c.charts[0].capacity_N[0], 10000 * 9.80665);  // kg x the model's gravity
  EXPECT_DOUBLE_EQ(c.charts[0].capacity_N[2], 4000 * 9.80665);
  EXPECT_EQ(c.derating.hs_m, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.derating.factor, (std::vector<double>{1, 0.8, 0.5}));
  EXPECT_DOUBLE_EQ(c.lmi.threshold[0], 0.85);
  EXPECT_DOUBLE_EQ(c.lmi.threshold[2], 1.05);
  EXPECT_DOUBLE_EQ(c.lmi.hysteresis, 0.03);
  EXPECT_EQ(c.lmi.cutout_level, 2);
  EXPECT_TRUE(c.aops.enabled);
  EXPECT_DOUBLE_EQ(c.aops.set_point_N, 2.0e5);
  EXPECT_DOUBLE_EQ(c.aops.gain_mps_per_N, 1.0e-5);
  EXPECT_DOUBLE_EQ(c.aops.max_render_speed_mps, 0.3);
  EXPECT_TRUE(c.has_mops);
  EXPECT_DOUBLE_EQ(c.mops.set_point_N, 2.0e4);
  EXPECT_DOUBLE_EQ(c.mops.gain_mps_per_N, 2.0e-5);
  EXPECT_DOUBLE_EQ(c.mops.max_speed_mps, 0.25);
  EXPECT_TRUE(c.has_ahc);
  EXPECT_DOUBLE_EQ(c.ahc.max_speed_mps, 0.4);
  EXPECT_DOUBLE_EQ(c.ahc.max_accel_mps2, 0.2);
  EXPECT_DOUBLE_EQ(c.ahc.stroke_m, 3.0);
  const crane_control::AhcModel ahc_defaults;
  EXPECT_DOUBLE_EQ(c.ahc.position_gain_per_s, ahc_defaults.position_gain_per_s);
  EXPECT_DOUBLE_EQ(c.ahc.accel_lookahead_s, ahc_defaults.accel_lookahead_s);
  EXPECT_DOUBLE_EQ(c.ahc.accel_filter_s, ahc_defaults.accel_filter_s);
  EXPECT_DOUBLE_EQ(c.ahc.operator_speed_mps, ahc_defaults.operator_speed_mps);
  EXPECT_TRUE(c.has_constant_tension);
  EXPECT_DOUBLE_EQ(c.constant_tension.set_point_N, 0.0);  // the tension at engagement
  EXPECT_DOUBLE_EQ(c.constant_tension.kp_mps_per_N, 1.0e-5);
  EXPECT_DOUBLE_EQ(c.constant_tension.ki_mps_per_Ns, 0.0);
  EXPECT_DOUBLE_EQ(c.constant_tension.tip_velocity_feedforward, 0.0);
  EXPECT_DOUBLE_EQ(c.constant_tension.max_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(c.constant_tension.max_accel_mps2, 0.2);
}

TEST(LoaderControlTest, ALoadChartAloneKeepsTheOtherDefaults) {
  const LoadResult r = Load(
      WithControl("    control: {load_chart: {radius_m: [3, 18], capacity_kg: [9000, 6000]}}\n"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const crane_control::CraneControlModel& c = r.scenario->model.cranes[0].control;
  const crane_control::CraneControlModel defaults;
  ASSERT_EQ(c.charts.size(), 1u);
  EXPECT_TRUE(c.derating.hs_m.empty());
  EXPECT_EQ(c.lmi.threshold, defaults.lmi.threshold);
  EXPECT_EQ(c.lmi.cutout_level, defaults.lmi.cutout_level);
  EXPECT_FALSE(c.aops.enabled);
  EXPECT_FALSE(c.has_mops);
  EXPECT_FALSE(c.has_ahc);
  EXPECT_FALSE(c.has_constant_tension);
}

TEST(LoaderControlTest, AhcWithoutALoadChart) {
  const LoadResult r = Load(
      WithControl("    control: {ahc: {max_speed_mps: 0.4, max_accel_mps2: 0.2, stroke_m: 3}}\n"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const crane_control::CraneControlModel& c = r.scenario->model.cranes[0].control;
  EXPECT_TRUE(c.charts.empty());  // no LMI
  EXPECT_TRUE(c.has_ahc);
}

TEST(LoaderControlTest, ControlErrors) {
  const std::string chart =
      "      load_chart: {radius_m: [5, 10, 20], capacity_kg: [10000, 8000, 4000]}\n";
  struct Case {
    std::string control;  // after "    control:\n"
    const char* key;
    const char* message;
    const char* at;
  };
  const Case cases[] = {
      {"      load_chart: {radius_m: [5, 10]}\n", "cranes[0].control.load_chart.capacity_kg",
       "missing required key 'capacity_kg'", "load_chart:"},
      {"      load_chart: {radius_m: [5, 10, 10], capacity_kg: [10000, 8000, 4000]}\n",
       "cranes[0].control.load_chart.radius_m[2]", "must be greater than the value before it (10)",
       "load_chart:"},
      {"      load_chart: {radius_m: [5, 10], capacity_kg: [10000, 8000, 4000]}\n",
       "cranes[0].control.load_chart.capacity_kg", "has 3 values for the 2 radii of radius_m",
       "load_chart:"},
      {"      load_chart: {radius_m: [5, 10], capacity_kg: [10000, -1]}\n",
       "cranes[0].control.load_chart.capacity_kg[1]", "must be >= 0 (got -1)", "load_chart:"},
      {"      load_chart: {radius_m: [], capacity_kg: [1]}\n",
       "cranes[0].control.load_chart.radius_m", "the list is empty", "load_chart:"},
      {"      load_chart: {radius_m: [5, x], capacity_kg: [1, 2]}\n",
       "cranes[0].control.load_chart.radius_m[1]", "expected a finite number, got 'x'",
       "load_chart:"},
      {chart + "      derating: {hs_m: [1, 2], factor: [1, 1.5]}\n",
       "cranes[0].control.derating.factor[1]", "must be in [0, 1] (got 1.5)", "derating:"},
      {chart + "      derating: {hs_m: [1, 2], factor: [1]}\n", "cranes[0].control.derating.factor",
       "has 1 values for the 2 wave heights", "derating:"},
      {chart + "      lmi: {thresholds: [0.9, 1.2, 1.1]}\n", "cranes[0].control.lmi.thresholds[2]",
       "must be greater than the value before it (1.2)", "lmi:"},
      {chart + "      lmi: {thresholds: [0.9, 1.0]}\n", "cranes[0].control.lmi.thresholds",
       "expected a list of 3 numbers, got 2 items", "lmi:"},
      {chart + "      lmi: {hysteresis: 0.95}\n", "cranes[0].control.lmi.hysteresis",
       "must be less than the first threshold (0.9) (got 0.95)", "lmi:"},
      {chart + "      lmi: {cutout_level: 3}\n", "cranes[0].control.lmi.cutout_level",
       "must be 0 (warning), 1 (limit) or 2 (overload)", "lmi:"},
      {chart + "      aops: {gain_mps_per_N: 1.0e-5, max_render_speed_mps: 0.3}\n",
       "cranes[0].control.aops.set_point_N", "missing required key 'set_point_N'", "aops:"},
      {chart + "      mops: {set_point_N: 1.0e4, gain_mps_per_N: 0, max_speed_mps: 0.3}\n",
       "cranes[0].control.mops.gain_mps_per_N", "must be > 0 (got 0)", "mops:"},
      {chart + "      ahc: {max_speed_mps: 0.6, max_accel_mps2: 0.2, stroke_m: 3}\n",
       "cranes[0].control.ahc.max_speed_mps",
       "must be at most the hoist's max_speed_mps (0.5) (got 0.6)", "ahc:"},
      {chart + "      ahc: {max_speed_mps: 0.4, max_accel_mps2: 0.2}\n",
       "cranes[0].control.ahc.stroke_m", "missing required key 'stroke_m'", "ahc:"},
      {chart +
           "      ahc: {max_speed_mps: 0.4, max_accel_mps2: 0.2, stroke_m: 3, accel_filter_s: 0}\n",
       "cranes[0].control.ahc.accel_filter_s", "must be > 0", "ahc:"},
      {chart + "      constant_tension: {kp_mps_per_N: 1.0e-5, max_speed_mps: 0.3, "
               "max_accel_mps2: 0.2, tip_velocity_feedforward: 2}\n",
       "cranes[0].control.constant_tension.tip_velocity_feedforward", "must be in [0, 1]",
       "constant_tension:"},
      {chart + "      constant_tension: {max_speed_mps: 0.3, max_accel_mps2: 0.2}\n",
       "cranes[0].control.constant_tension.kp_mps_per_N", "missing required key 'kp_mps_per_N'",
       "constant_tension:"},
      {chart + "      mops: {gain_mps_per_N: 1.0e-5, max_speed_mps: 0.3}\n",
       "cranes[0].control.mops.set_point_N", "missing required key 'set_point_N'", "mops:"},
  };
  for (const Case& c : cases) {
    const std::string text = WithControl("    control:\n" + c.control);
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.control;
    EXPECT_EQ(e->line, LineOf(text, c.at)) << c.control;
    EXPECT_EQ(r.errors.size(), 1u) << c.control << "\n" << FormatErrors(r.errors);
  }
}

// --- contacts ------------------------------------------------------------------------------------

TEST(LoaderContactsTest, ShapesAndPairsAreBuiltFromTheBodies) {
  const std::string text = Replace(kValid, "name: test_lift\n",
                                   "name: test_lift\nenvironment: {water_depth_m: 60}\n"
                                   "contacts: {restitution: 0.1, friction: 0.5}\n");
  const LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const contact::ContactGeometry& g = r.scenario->model.contacts;
  ASSERT_EQ(g.shapes.size(), 3u);
  const contact::ShapeDesc& box = g.shapes[0];
  EXPECT_EQ(box.name, "payload:box1");
  EXPECT_EQ(box.kind, contact::ShapeKind::kBox);
  EXPECT_EQ(box.body, PayloadContactBody(0));
  EXPECT_EQ(box.half_extents_m, Vec3(1.0, 1.5, 2.0));
  EXPECT_TRUE(box.X_BS.p_AB.isZero());
  const contact::ShapeDesc& hull = g.shapes[1];
  EXPECT_EQ(hull.name, "vessel:barge");
  EXPECT_EQ(hull.kind, contact::ShapeKind::kBox);
  EXPECT_EQ(hull.body, VesselContactBody(0));
  // Keel (z = -5) to deck (z = 3): centred at z = depth / 2 - draft = -1.
  EXPECT_EQ(hull.X_BS.p_AB, Vec3(0.0, 0.0, -1.0));
  EXPECT_EQ(hull.half_extents_m, Vec3(40.0, 10.0, 4.0));
  const contact::ShapeDesc& seabed = g.shapes[2];
  EXPECT_EQ(seabed.name, "seabed");
  EXPECT_EQ(seabed.kind, contact::ShapeKind::kPlane);
  EXPECT_EQ(seabed.body, kWorldContactBody);
  EXPECT_EQ(seabed.plane_normal_S, Vec3::UnitZ());
  EXPECT_DOUBLE_EQ(seabed.plane_offset_m, -60.0);
  ASSERT_EQ(g.pairs.size(), 2u);
  EXPECT_EQ(g.pairs[0].shape_a, 0);
  EXPECT_EQ(g.pairs[0].shape_b, 1);
  EXPECT_EQ(g.pairs[1].shape_a, 0);
  EXPECT_EQ(g.pairs[1].shape_b, 2);
  for (const contact::PairDesc& p : g.pairs) {
    EXPECT_DOUBLE_EQ(p.restitution, 0.1);
    EXPECT_DOUBLE_EQ(p.friction, 0.5);
  }
  // The defaults: restitution 0.2, friction 0.3.
  const LoadResult d = Load(kValid);
  ASSERT_TRUE(d.ok()) << FormatErrors(d.errors);
  ASSERT_EQ(d.scenario->model.contacts.pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(d.scenario->model.contacts.pairs[0].restitution, 0.2);
  EXPECT_DOUBLE_EQ(d.scenario->model.contacts.pairs[0].friction, 0.3);
}

TEST(LoaderContactsTest, SeabedAndContactsCanBeTurnedOff) {
  std::string text = Replace(kValid, "name: test_lift\n",
                             "name: test_lift\nenvironment: {water_depth_m: 60}\n"
                             "contacts: {seabed: false}\n");
  LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.contacts.shapes.size(), 2u);
  EXPECT_EQ(r.scenario->model.contacts.pairs.size(), 1u);
  r = Load(Replace(text, "contacts: {seabed: false}", "contacts: {enabled: false}"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.scenario->model.contacts.shapes.empty());
  EXPECT_TRUE(r.scenario->model.contacts.pairs.empty());
  // No payload: nothing to touch.
  r = Load(kValid.substr(0, kValid.find("    payload: box1")));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.scenario->model.contacts.pairs.empty());
}

TEST(LoaderContactsTest, ContactErrors) {
  struct Case {
    const char* contacts;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {"contacts: {restitution: 1.5}", "contacts.restitution", "must be in [0, 1] (got 1.5)"},
      {"contacts: {friction: -0.1}", "contacts.friction", "must be in [0, 2] (got -0.1)"},
      {"contacts: {enabled: yes}", "contacts.enabled", "must be true or false"},
      {"contacts: {seabed: 1}", "contacts.seabed", "must be true or false"},
      {"contacts: {restitutoin: 0.1}", "contacts.restitutoin", "did you mean 'restitution'?"},
  };
  for (const Case& c : cases) {
    const std::string text =
        Replace(kValid, "name: test_lift\n", std::string("name: test_lift\n") + c.contacts + "\n");
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.contacts;
    EXPECT_EQ(e->line, 3) << c.contacts;
    EXPECT_EQ(r.errors.size(), 1u) << c.contacts << "\n" << FormatErrors(r.errors);
  }
}

// --- ground boxes (contacts.ground) and payloads resting on them ---------------------------------

// A fixed crane on a quay (a ground box, its top at z = 3 m) and a box resting on it under the boom
// tip, the rope just taut; a dock wall along the quay's -y side.
const std::string kQuay = R"(liftsim_scenario: 1
name: quay_lift
cranes:
  - id: main
    base: {position_m: [-30, -5, 3]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 4}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 1}
    hoist: {min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.25}
    wire: {ea_N: 1.0e8}
    payload: box1
payloads:
  - id: box1
    shape: {type: box, size_m: [2, 3, 4]}
    mass_kg: 5000
    initial: {on: quay, position_m: [-15, -5]}
contacts:
  ground:
    - {id: quay, center_m: [-20, 0, 1.5], size_m: [40, 30, 3]}
    - {id: wall, center_m: [-20, -16, 3], size_m: [40, 2, 6], yaw_deg: 0}
)";

TEST(LoaderGroundTest, GroundBoxesAreWorldShapesAndPayloadsRestOnThem) {
  LoadResult r = Load(kQuay);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  const contact::ContactGeometry& g = m.contacts;
  ASSERT_EQ(g.shapes.size(), 3u);
  EXPECT_EQ(g.shapes[1].name, "ground:quay");
  EXPECT_EQ(g.shapes[1].kind, contact::ShapeKind::kBox);
  EXPECT_EQ(g.shapes[1].body, kWorldContactBody);
  EXPECT_EQ(g.shapes[1].X_BS.p_AB, Vec3(-20.0, 0.0, 1.5));
  EXPECT_EQ(g.shapes[1].half_extents_m, Vec3(20.0, 15.0, 1.5));
  EXPECT_EQ(g.shapes[2].name, "ground:wall");
  ASSERT_EQ(g.pairs.size(), 2u);  // the box with the quay and with the wall
  // On the quay's top: x, y in W, its bottom on the top (z = 3 + 4 / 2).
  ASSERT_EQ(m.initial.payloads.size(), 1u);
  const InitialConditions::Payload& p = m.initial.payloads[0];
  EXPECT_TRUE(p.resting);
  EXPECT_EQ(p.vessel_index, -1);
  EXPECT_EQ(p.X_PL.p_AB, Vec3(-15.0, -5.0, 5.0));
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 0.0);  // just taut
  const State s = MakeInitialState(m);
  EXPECT_EQ(s.payloads[0].X_WL.p_AB, Vec3(-15.0, -5.0, 5.0));
  // The same pose given in W (on: world, z within 1 mm of the top), and with z on the quay.
  for (const char* initial : {"initial: {on: world, position_m: [-15, -5, 5.0005]}",
                              "initial: {on: quay, position_m: [-15, -5, 4.9995], yaw_deg: 30}"}) {
    r = Load(Replace(kQuay, "initial: {on: quay, position_m: [-15, -5]}", initial));
    ASSERT_TRUE(r.ok()) << initial << "\n" << FormatErrors(r.errors);
    EXPECT_EQ(r.scenario->model.initial.payloads[0].vessel_index, -1);
  }
  // A quay turned 90 deg about z: its top spans x in [-35, -5], y in [-20, 20].
  const std::string turned =
      Replace(kQuay, "size_m: [40, 30, 3]}", "size_m: [40, 30, 3], yaw_deg: 90}");
  r = Load(turned);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_NEAR(r.scenario->model.contacts.shapes[1].X_BS.q_AB.angularDistance(
                  Quat(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitZ()))),
              0.0, 1e-12);
  r = Load(Replace(turned, "position_m: [-15, -5]}", "position_m: [-38, -5]}"));
  const ScenarioError* e = Find(r, "payloads[0].initial.position_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("x = -38 m, y = -5 m (in W) is not on the top of ground box "
                                    "'quay': it is -5 m, 18 m from its centre along its axes, "
                                    "outside its half sizes 20 m, 15 m"));
  // Ground boxes without payloads: nothing to touch.
  const std::string hook_only =
      Replace(kQuay, "hoist: {min_paid_out_m", "hoist: {initial_paid_out_m: 10, min_paid_out_m");
  r = Load(hook_only.substr(0, hook_only.find("    payload: box1")) +
           hook_only.substr(hook_only.find("contacts:")));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_TRUE(r.scenario->model.contacts.pairs.empty());
}

TEST(LoaderGroundTest, OnTheWorldAPayloadRestsOnAGroundBoxOrTheSeabed) {
  // On the seabed (20 m of water): a given paid-out length, no quay under it.
  std::string text =
      Replace(kQuay, "hoist: {min_paid_out_m", "hoist: {initial_paid_out_m: 10, min_paid_out_m");
  text = Replace(text, "name: quay_lift\n", "name: quay_lift\nenvironment: {water_depth_m: 20}\n");
  const std::string seabed = Replace(text, "initial: {on: quay, position_m: [-15, -5]}",
                                     "initial: {on: world, position_m: [10, -5, -18]}");
  LoadResult r = Load(seabed);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.initial.payloads[0].X_PL.p_AB, Vec3(10.0, -5.0, -18.0));
  struct Case {
    std::string text;
    const char* message;
  };
  const Case cases[] = {
      {Replace(seabed, "[10, -5, -18]", "[10, -5, -19]"),
       "payload 'box1' would start in the seabed: its bottom at z = -21 m in W is below the seabed "
       "at z = -20 m (environment.water_depth_m); on the seabed its centre is at z = -18"},
      {Replace(seabed, "[10, -5, -18]", "[10, -5, -17]"),
       "payload 'box1' rests on nothing at x = 10 m, y = -5 m: its bottom at z = -19 m in W is 1 m "
       "above the seabed (z = -20 m), more than the 1 mm a resting payload may be off it; on it "
       "its centre is at z = -18; or let it hang (no initial)"},
      {Replace(seabed, "contacts:\n", "contacts:\n  seabed: false\n"),
       "payload 'box1' rests on nothing at x = 10 m, y = -5 m: its bottom at z = -20 m in W has no "
       "ground box's top under it (contacts.ground) and no seabed; or let it hang (no initial)"},
      // Over the quay and the seabed: the nearest top under it is named.
      {Replace(seabed, "[10, -5, -18]", "[-15, -5, 6]"),
       "its bottom at z = 4 m in W is 1 m above the top of ground box 'quay' (z = 3 m), more than "
       "the 1 mm a resting payload may be off it; on it its centre is at z = 5"},
      {Replace(seabed, "[10, -5, -18]", "[-15, -5, 4]"),
       "payload 'box1' would start inside ground box 'quay' (contacts.ground[0]): at its pose, its "
       "box overlaps the ground box by 1 m (its bottom at z = 2 m in W, the box's top at z = 3 m); "
       "move it clear, or rest it on the box's top"},
      // Contacts off: nothing holds it (and no ground boxes: they are contact shapes).
      {Replace(seabed.substr(0, seabed.find("contacts:")), "name: quay_lift\n",
               "name: quay_lift\ncontacts: {enabled: false}\n"),
       "payload 'box1' rests in W, but contacts are off (contacts.enabled: false): nothing would "
       "hold it"},
  };
  for (const Case& c : cases) {
    r = Load(c.text);
    const ScenarioError* e = Find(r, "payloads[0].initial.position_m");
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message));
    EXPECT_EQ(e->line, LineOf(c.text, "initial:"));
    EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  }
}

TEST(LoaderGroundTest, GroundAndRestingErrorsNameTheKeyAndLine) {
  struct Case {
    std::string from;  // replaced in kQuay
    std::string to;
    const char* key;
    const char* line_text;  // the error is on the line holding this (in the edited text)
    const char* message;
  };
  const Case cases[] = {
      // Resting on a ground box.
      {"position_m: [-15, -5]}", "position_m: [5, -5]}", "payloads[0].initial.position_m",
       "initial:", "x = 5 m, y = -5 m (in W) is not on the top of ground box 'quay'"},
      {"position_m: [-15, -5]}", "position_m: [-15, -5, 5.5]}", "payloads[0].initial.position_m",
       "initial:",
       "z = 5.5 m puts the bottom of payload 'box1' 0.5 m above the top of ground box 'quay' (z = "
       "3 m): it would not rest on it; leave z out (its bottom on the top), or give z = 5"},
      {"position_m: [-15, -5]}", "position_m: [-15, -5, 4.9]}", "payloads[0].initial.position_m",
       "initial:", "0.1 m below the top of ground box 'quay' (z = 3 m): it would start inside it"},
      {"position_m: [-15, -5]}", "position_m: [-15, -14.5]}", "payloads[0].initial.position_m",
       "initial:",
       "payload 'box1' would start inside ground box 'wall' (contacts.ground[1]): on it, its box "
       "overlaps the ground box by 1 m"},
      {"on: quay,", "on: qay,", "payloads[0].initial.on", "initial:",
       "no vessel or ground box (contacts.ground) has the id 'qay'; did you mean 'quay'?"},
      {"on: quay,", "on: main,", "payloads[0].initial.on", "initial:",
       "no vessel or ground box (contacts.ground) has the id 'main' ('main' is the id of crane "
       "cranes[0])"},
      // The ground boxes.
      {"{id: wall,", "{id: quay,", "contacts.ground[1].id", "{id: quay, center_m: [-20, -16",
       "duplicate id 'quay': already used by ground box contacts.ground[0] (line 20); ids are "
       "unique across vessels, cranes, payloads and ground boxes"},
      {"{id: wall,", "{id: box1,", "contacts.ground[1].id", "{id: box1,",
       "duplicate id 'box1': already used by payload payloads[0]"},
      {"{id: wall,", "{id: world,", "contacts.ground[1].id", "{id: world,",
       "'world' is reserved (payloads[j].initial.on: world puts a payload's pose in W)"},
      {"{id: wall,", "{id: 'dock wall',", "contacts.ground[1].id", "{id: 'dock wall',",
       "'dock wall' contains ' '"},
      {"size_m: [40, 30, 3]", "size_m: [40, 0, 3]", "contacts.ground[0].size_m[1]",
       "size_m: [40, 0, 3]", "must be in (0, 10000] (got 0)"},
      {"size_m: [40, 30, 3]", "size_m: [40, 30, 2e4]", "contacts.ground[0].size_m[2]",
       "size_m: [40, 30, 2e4]", "must be in (0, 10000] (got 20000)"},
      {"size_m: [40, 30, 3]", "size_m: [40, .inf, 3]", "contacts.ground[0].size_m[1]",
       "size_m: [40, .inf, 3]", "expected a finite number"},
      {"center_m: [-20, 0, 1.5]", "center_m: [-20, 0, 1e5]", "contacts.ground[0].center_m[2]",
       "center_m: [-20, 0, 1e5]", "must be in [-10000, 10000] (got 1e+05)"},
      {"size_m: [40, 30, 3]", "size_m: [40, 30]", "contacts.ground[0].size_m", "size_m: [40, 30]",
       "expected a list of 3 numbers, got 2 items"},
      {"yaw_deg: 0}", "yaw_deg: 400}", "contacts.ground[1].yaw_deg", "yaw_deg: 400",
       "must be in [-360, 360] (got 400)"},
      {", size_m: [40, 2, 6]", "", "contacts.ground[1].size_m", "{id: wall,",
       "missing required key 'size_m'"},
      {"yaw_deg: 0}", "heading_deg: 0}", "contacts.ground[1].heading_deg", "heading_deg: 0}",
       "unknown key 'heading_deg'"},
      {"contacts:\n  ground:\n", "contacts:\n  enabled: false\n  ground:\n", "contacts.ground",
       "  ground:",
       "contacts are off (contacts.enabled: false), so the ground boxes would not be built and "
       "nothing would rest on them: remove ground, or turn contacts on"},
      {"  ground:\n", "  grund:\n", "contacts.grund", "  grund:", "did you mean 'ground'?"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(kQuay, c.from, c.to);
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.to;
    EXPECT_EQ(e->line, LineOf(text, c.line_text)) << c.to;
    // A misspelt ground key also leaves the payload on an unknown id.
    if (std::string(c.key) == "contacts.grund") {
      EXPECT_NE(Find(r, "payloads[0].initial.on"), nullptr);
    } else {
      EXPECT_EQ(r.errors.size(), 1u) << c.to << "\n" << FormatErrors(r.errors);
    }
  }
}

TEST(LoaderGroundTest, APayloadOnADeckMustStartClearOfTheGround) {
  // On the barge's deck (z = 3 m in V, the barge at its station at the origin of W), under a
  // ground box reaching down to z = 5 m (a pier's deck over the barge): 2 m into it.
  std::string text = Resting("    initial: {on: barge, position_m: [-15, -5]}\n");
  text += "contacts:\n  ground:\n    - {id: pier, center_m: [-15, -5, 6], size_m: [2, 2, 2]}\n";
  LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "payloads[0].initial.position_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("payload 'box1' would start inside ground box 'pier' "
                                    "(contacts.ground[0]): at its station on vessel 'barge', its "
                                    "box overlaps the ground box by 2 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Clear of it (the pier's underside at its top, z = 7 m): it loads.
  r = Load(Replace(text, "center_m: [-15, -5, 6]", "center_m: [-15, -5, 8]"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.initial.payloads[0].vessel_index, 0);
}

TEST(LoaderGroundTest, AHangingPayloadMustStartClearOfTheGround) {
  // The tip at z = 3 + 2 + 20 sin 45 deg = 19.14 m over the quay (its top at z = 3 m); the box
  // hangs by its top centre, 4 m tall.
  std::string text = Replace(kQuay, "    initial: {on: quay, position_m: [-15, -5]}\n", "");
  text = Replace(text, "hoist: {min_paid_out_m", "hoist: {initial_paid_out_m: 10, min_paid_out_m");
  LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  text = Replace(text, "initial_paid_out_m: 10", "initial_paid_out_m: 14");
  r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("payload 'box1' would start inside ground box 'quay': it hangs "
                                    "over it with its bottom at z = 1.142 m in W, below its top at "
                                    "z = 3 m; pay out at most 12.14 m, or rest it on the box "
                                    "(payloads[j].initial: {on: quay, position_m: [x, y]})"));
  EXPECT_EQ(e->line, LineOf(text, "hoist: {"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

TEST(LoaderGroundTest, GroundBoxesAreBounded) {
  // At most 16 ground boxes.
  std::string many;
  for (int g = 0; g < 17; ++g)
    many += "    - {id: g" + std::to_string(g) + ", center_m: [100, " + std::to_string(10 * g) +
            ", 0], size_m: [1, 1, 1]}\n";
  std::string text = kQuay + many;
  LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "contacts.ground");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("too many ground boxes: 19 listed; the loader takes at most 16 "
                                    "(each is a contact shape paired with every payload)"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Every ground box pairs with every payload (and the payloads with each other): with 4
  // payloads, 7 ground boxes make 4 x 7 + 6 = 34 pairs, more than rt_core's 32.
  std::string payloads;
  for (int j = 2; j <= 4; ++j)
    payloads += "  - id: p" + std::to_string(j) + "\n    shape: {type: box, size_m: [1, 1, 1]}\n" +
                "    mass_kg: 100\n";
  text = Replace(kQuay, "contacts:\n", payloads + "contacts:\n");
  // The quay, the wall and g0..g3: 4 x 6 + 6 = 30 pairs; with g4 too, 34.
  const std::size_t g4 = many.find("    - {id: g4");
  const std::string six = text + many.substr(0, g4);
  r = Load(six);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.contacts.pairs.size(), 30u);
  r = Load(six + many.substr(g4, many.find("    - {id: g5") - g4));
  e = Find(r, "contacts.ground");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("7 ground boxes with 4 payload(s) make 34 contact pairs"));
  EXPECT_THAT(e->message, HasSubstr("rt_core holds at most 32 pairs (kMaxContactPairs)"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

// --- the library's lift-off scenario ------------------------------------------------------------

TEST(LoaderLibraryTest, BargeLiftOffIsRiggedToABoxRestingOnTheBarge) {
  const LoadResult r = LoadScenarioFile(ScenarioPath("barge_lift_off.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.vessels.size(), 2u);
  EXPECT_EQ(m.vessels[1].id, "barge");
  ASSERT_EQ(m.cranes.size(), 1u);
  const CraneModel& c = m.cranes[0];
  EXPECT_EQ(c.vessel_index, 0);
  EXPECT_TRUE(c.rigging.has_hook);
  EXPECT_EQ(c.rigging.num_slings, 4);
  EXPECT_EQ(c.rigging.wire.n_falls, 2);
  EXPECT_FALSE(c.control.charts.empty());
  ASSERT_EQ(m.initial.payloads.size(), 1u);
  EXPECT_TRUE(m.initial.payloads[0].resting);
  EXPECT_EQ(m.initial.payloads[0].vessel_index, 1);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 0.0);  // just taut
  // The box on the barge's deck: deck top z = 10 - 4 = 6 m in the barge's V.
  EXPECT_DOUBLE_EQ(m.initial.payloads[0].X_PL.p_AB.z(), 6.0 + m.payloads[0].size_m.z() / 2);
  // Contacts: the box against both hulls.
  EXPECT_EQ(m.contacts.pairs.size(), 2u);
  // The initial state: two falls just taut over the 19.9 m from the tip to the hook, the box
  // on the deck; a second later (no command) it still rests there.
  State s = MakeInitialState(m);
  EXPECT_NEAR(s.cranes[0].rigging.winch.paid_out_m, 2 * 19.9, 1.0);
  const Vec3 p0 = s.payloads[0].X_WL.p_AB;
  EXPECT_NEAR(p0.z(), 7.0, 0.5);
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  const Inputs neutral;
  for (int i = 0; i < 1000; ++i)
    Step(m, neutral, &s, &out, &ws);
  EXPECT_LT((s.payloads[0].X_WL.p_AB - p0).norm(), 0.5);
}

// --- crane structure and knuckle jib --------------------------------------------------------

// kValid's crane with `structure` (block lines, indented for it) and, when given, the `jib` line.
std::string WithStructure(const std::string& structure, const std::string& jib = "") {
  std::string block = jib;
  if (!structure.empty()) block += "    structure:\n" + structure;
  return Replace(kValid, "    hoist: {", block + "    hoist: {");
}

// 70 t in all on the 8200 t barge; the boom foot (1, 0, 2) on the house's front top.
const std::string kStructure =
    "      house: {mass_kg: 30000, size_m: [6, 4, 4], center_m: [-0.5, 0, 2]}\n"
    "      counterweight: {mass_kg: 20000, size_m: [2, 4, 3], center_m: [-4, 0, 1.5]}\n"
    "      boom: {mass_kg: 20000, width_m: 1.5, depth_m: 2}\n";
// An 8 m knuckle jib. Lowest tip: luff 10 deg, jib -45 deg: 2 + 20 sin 10 + 8 sin(-35) = 0.88 m.
const std::string kJib =
    "    jib: {length_m: 8, initial_deg: -30, min_deg: -45, max_deg: 10, max_speed_degps: 2, "
    "max_accel_degps2: 1}\n";

TEST(LoaderCraneStructureTest, WithoutTheKeysTheCraneIsMasslessAndHasNoJib) {
  const LoadResult r = Load(kValid);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  const CraneModel& c = m.cranes[0];
  EXPECT_FALSE(c.has_jib);
  EXPECT_DOUBLE_EQ(c.jib_length_m, 0.0);
  EXPECT_DOUBLE_EQ(c.structure.house.mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(c.structure.counterweight.mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(c.structure.boom_mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(c.structure.jib_mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].jib_rad, 0.0);
  EXPECT_DOUBLE_EQ(c.reference_inertia.mass, 0.0);
  // The hull keeps the vessel's whole mass.
  EXPECT_EQ(m.vessels[0].hull_rigid_body_mass, m.vessels[0].rigid_body_mass);
}

TEST(LoaderCraneStructureTest, StructureKeysLoadIntoTheModel) {
  const LoadResult r = Load(WithStructure(kStructure));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  const CraneStructure& s = m.cranes[0].structure;
  EXPECT_DOUBLE_EQ(s.house.mass_kg, 30000.0);
  EXPECT_EQ(s.house.size_m, Vec3(6.0, 4.0, 4.0));
  EXPECT_EQ(s.house.p_center_m, Vec3(-0.5, 0.0, 2.0));
  EXPECT_DOUBLE_EQ(s.counterweight.mass_kg, 20000.0);
  EXPECT_EQ(s.counterweight.size_m, Vec3(2.0, 4.0, 3.0));
  EXPECT_EQ(s.counterweight.p_center_m, Vec3(-4.0, 0.0, 1.5));
  EXPECT_DOUBLE_EQ(s.boom_mass_kg, 20000.0);
  EXPECT_DOUBLE_EQ(s.boom_width_m, 1.5);
  EXPECT_DOUBLE_EQ(s.boom_depth_m, 2.0);
  EXPECT_DOUBLE_EQ(s.jib_mass_kg, 0.0);
  EXPECT_FALSE(m.cranes[0].has_jib);
  // FinalizeModel built the tree and took the crane's 70 t out of the hull's mass.
  EXPECT_EQ(m.cranes[0].tree.num_dofs, 2);
  EXPECT_NEAR(m.cranes[0].reference_inertia.mass, 70000.0, 1e-6);
  const VesselModel& v = m.vessels[0];
  EXPECT_EQ(v.num_cranes, 1);
  EXPECT_NEAR(v.crane_reference_inertia_V.mass, 70000.0, 1e-6);
  EXPECT_NEAR(v.hull_rigid_body_mass(0, 0), v.mass_kg - 70000.0, 1e-6);
}

TEST(LoaderCraneStructureTest, AMasslessPartNeedsNoSize) {
  const LoadResult r =
      Load(WithStructure("      house: {mass_kg: 0}\n"
                         "      boom: {mass_kg: 12000, width_m: 1, depth_m: 1.5}\n"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const CraneStructure& s = r.scenario->model.cranes[0].structure;
  EXPECT_DOUBLE_EQ(s.house.mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(s.counterweight.mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(s.boom_mass_kg, 12000.0);
  EXPECT_NEAR(r.scenario->model.cranes[0].reference_inertia.mass, 12000.0, 1e-6);
}

TEST(LoaderCraneStructureTest, KnuckleJibCraneLoadsAndFinalizes) {
  const LoadResult r = Load(
      WithStructure(kStructure + "      jib: {mass_kg: 6000, width_m: 1.0, depth_m: 1.2}\n", kJib));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  const CraneModel& c = m.cranes[0];
  EXPECT_TRUE(c.has_jib);
  EXPECT_DOUBLE_EQ(c.jib_length_m, 8.0);
  EXPECT_TRUE(c.jib.limited);
  EXPECT_DOUBLE_EQ(c.jib.min, -45 * kDeg);
  EXPECT_DOUBLE_EQ(c.jib.max, 10 * kDeg);
  EXPECT_DOUBLE_EQ(c.jib.max_speed, 2 * kDeg);
  EXPECT_DOUBLE_EQ(c.jib.max_accel, 1 * kDeg);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].jib_rad, -30 * kDeg);
  EXPECT_DOUBLE_EQ(c.structure.jib_mass_kg, 6000.0);
  EXPECT_DOUBLE_EQ(c.structure.jib_width_m, 1.0);
  EXPECT_DOUBLE_EQ(c.structure.jib_depth_m, 1.2);
  // FinalizeModel: three dofs (slew, luff, jib), the hoist at the jib tip, 76 t in all.
  EXPECT_EQ(c.tree.num_dofs, 3);
  EXPECT_GE(c.hoist_site, 0);
  EXPECT_NEAR(c.reference_inertia.mass, 76000.0, 1e-6);
  EXPECT_NEAR(m.vessels[0].crane_reference_inertia_V.mass, 76000.0, 1e-6);
  // The payload starts hanging below the jib tip: 1 + 20 cos 45 + 8 cos 15 = 22.87 m out from the
  // slew axis (to starboard at slew -90 deg), 2 + 20 sin 45 + 8 sin 15 = 18.21 m above the base.
  const State s = MakeInitialState(m);
  const TipKinematics tip = HoistTipInBase(c, s.cranes[0]);
  EXPECT_NEAR(tip.p_CT.x(), 0.0, 1e-9);
  EXPECT_NEAR(tip.p_CT.y(), -(1 + 20 * std::cos(45 * kDeg) + 8 * std::cos(15 * kDeg)), 1e-9);
  EXPECT_NEAR(tip.p_CT.z(), 2 + 20 * std::sin(45 * kDeg) + 8 * std::sin(15 * kDeg), 1e-9);
  const Vec3 p_VT = c.X_VC * tip.p_CT;
  const Vec3 p_WL = s.payloads[0].X_WL.p_AB;
  EXPECT_NEAR(p_WL.x(), p_VT.x(), 0.3);
  EXPECT_NEAR(p_WL.y(), p_VT.y(), 0.3);
  EXPECT_LT(p_WL.z(), p_VT.z() - 10.0 + 0.5);  // on 10 m of wire
}

TEST(LoaderCraneStructureTest, TheJibIsCheckedWhereThePayloadHangs) {
  // Slewed over the deck at luff 45 deg, the jib folded down to -90 deg (45 deg below horizontal)
  // puts its tip 8 sin 45 = 5.66 m below the boom tip, at z = 3 + 2 + 20 sin 45 - 5.66 = 13.49 m
  // in V: on 9 m of wire the 4 m box's bottom is at 0.49 m, below the deck (3 m). From the boom
  // tip (no jib) it would be at 6.14 m, clear of it.
  std::string jib = Replace(kJib, "initial_deg: -30", "initial_deg: -90");
  jib = Replace(jib, "min_deg: -45", "min_deg: -90");
  std::string text = WithStructure("", jib);
  text =
      Replace(text, "luff: {initial_deg: 45, min_deg: 10", "luff: {initial_deg: 45, min_deg: 40");
  text = Replace(text, "slew: {initial_deg: -90,", "slew: {initial_deg: 0,");
  text = Replace(text, "initial_paid_out_m: 10", "initial_paid_out_m: 9");
  EXPECT_TRUE(Load(Replace(text, "    jib: {", "    # jib: {")).ok());
  const LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("inside the hull of vessel 'barge'"));
  EXPECT_THAT(e->message, HasSubstr("bottom at z = 0.4853 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

TEST(LoaderCraneStructureTest, ShippedScenarioHasARealisticCraneStructure) {
  const LoadResult r = LoadScenarioFile(ScenarioPath("osv_lift_in_air.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  const CraneModel& c = m.cranes[0];
  EXPECT_FALSE(c.has_jib);
  EXPECT_DOUBLE_EQ(c.structure.house.mass_kg, 60000.0);
  EXPECT_DOUBLE_EQ(c.structure.counterweight.mass_kg, 40000.0);
  EXPECT_DOUBLE_EQ(c.structure.boom_mass_kg, 45000.0);
  EXPECT_NEAR(c.reference_inertia.mass, 145000.0, 1e-6);
  // 1.5 % of the vessel, which includes it.
  const VesselModel& v = m.vessels[0];
  EXPECT_LT(v.crane_reference_inertia_V.mass, 0.02 * v.mass_kg);
  EXPECT_NEAR(v.hull_rigid_body_mass(0, 0), v.mass_kg - 145000.0, 1e-6 * v.mass_kg);
  // The vessel's mass properties include the crane as it starts: at rest (no command) the ship
  // stays level and the payload hangs still.
  State s = MakeInitialState(m);
  const Vec3 p0 = s.payloads[0].X_WL.p_AB;
  const Quat q0 = s.vessels[0].X_WV.q_AB;
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  const Inputs neutral;
  for (int i = 0; i < 2000; ++i)
    Step(m, neutral, &s, &out, &ws);
  EXPECT_LT((s.payloads[0].X_WL.p_AB - p0).norm(), 0.05);
  EXPECT_LT(s.vessels[0].X_WV.q_AB.angularDistance(q0), 0.1 * kDeg);
}

TEST(LoaderCraneStructureTest, StructureAndJibErrorsNameTheKeyAndLine) {
  struct Case {
    std::string structure;  // the structure block (empty: none)
    std::string jib;        // the jib line (empty: none)
    const char* key;
    const char* line_text;  // the error is on the line holding this
    const char* message;
  };
  const std::string boom = "      boom: {mass_kg: 20000, width_m: 1.5, depth_m: 2}\n";
  const Case cases[] = {
      {"      house: {mass_kg: -1000, size_m: [6, 4, 4], center_m: [0, 0, 2]}\n", "",
       "cranes[0].structure.house.mass_kg", "mass_kg: -1000", "must be in [0, "},
      {"      counterweight: {mass_kg: 6.0e7, size_m: [2, 4, 3], center_m: [-4, 0, 1.5]}\n", "",
       "cranes[0].structure.counterweight.mass_kg", "mass_kg: 6.0e7", "must be in [0, "},
      {"      house: {mass_kg: 30000, center_m: [-0.5, 0, 2]}\n", "",
       "cranes[0].structure.house.size_m", "house: {",
       "missing required key 'size_m' (house has mass_kg 30000 > 0"},
      {"      house: {mass_kg: 30000, size_m: [6, 4, 4]}\n", "",
       "cranes[0].structure.house.center_m", "house: {", "missing required key 'center_m'"},
      {"      house: {mass_kg: 30000, size_m: [6, 0, 4], center_m: [0, 0, 2]}\n", "",
       "cranes[0].structure.house.size_m[1]", "size_m: [6, 0, 4]", "must be > 0 (got 0)"},
      {"      house: {size_m: [6, 4, 4], center_m: [0, 0, 2]}\n", "",
       "cranes[0].structure.house.mass_kg", "house: {", "missing required key 'mass_kg'"},
      {"      boom: {mass_kg: 20000, depth_m: 2}\n", "", "cranes[0].structure.boom.width_m",
       "boom: {", "missing required key 'width_m'"},
      {"      boom: {mass_kg: 20000, width_m: -1.5, depth_m: 2}\n", "",
       "cranes[0].structure.boom.width_m", "width_m: -1.5", "must be > 0 (got -1.5)"},
      {boom + "      jib: {mass_kg: 6000, width_m: 1, depth_m: 1.2}\n", "",
       "cranes[0].structure.jib", "      jib: {mass_kg", "this crane has no jib"},
      {"      boom: {mass_kg: 20000, width_m: 1.5, depth_m: 2, length_m: 20}\n", "",
       "cranes[0].structure.boom.length_m", "boom: {", "unknown key 'length_m'"},
      {"      house: {mass_kg: 1.0e7, size_m: [6, 4, 4], center_m: [0, 0, 2]}\n", "",
       "cranes[0].structure", "    structure:",
       "weigh 10000 t in all (their structure masses), not less than the vessel's own 8200 t"},
      {"", Replace(kJib, "length_m: 8, ", ""), "cranes[0].jib.length_m", "    jib: {",
       "missing required key 'length_m'"},
      {"", Replace(kJib, "length_m: 8", "length_m: 0"), "cranes[0].jib.length_m", "    jib: {",
       "must be > 0 (got 0)"},
      {"", Replace(kJib, "min_deg: -45", "min_deg: -60"), "cranes[0].jib.min_deg", "    jib: {",
       "at luff 10 deg and jib -60 deg the jib tip is 0.6554 m below the crane base"},
      {"", Replace(kJib, "max_deg: 10", "max_deg: 200"), "cranes[0].jib.max_deg", "    jib: {",
       "must be in [-180, 180]"},
      {"", Replace(kJib, "initial_deg: -30", "initial_deg: 20"), "cranes[0].jib.initial_deg",
       "    jib: {", "must be within [min_deg, max_deg] = [-45, 10]"},
      {"", Replace(kJib, "max_accel_degps2: 1", "max_accel_degs2: 1"),
       "cranes[0].jib.max_accel_degs2", "    jib: {", "did you mean 'max_accel_degps2'?"},
  };
  for (const Case& c : cases) {
    const std::string text = WithStructure(c.structure, c.jib);
    const LoadResult r = Load(text);
    EXPECT_FALSE(r.ok()) << c.key;
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->file, "test.yaml");
    EXPECT_EQ(e->line, LineOf(text, c.line_text)) << c.key;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.key;
    // One error, except for a misspelt required key (unknown, and missing).
    const std::size_t n = std::string(c.message).find("did you mean") != std::string::npos ? 2 : 1;
    EXPECT_EQ(r.errors.size(), n) << c.key << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderCraneStructureTest, JibTipBelowTheBaseAtTheJibsUpperLimit) {
  // Folding up past the vertical (luff 80 + jib 150 = 230 deg): the tip swings back down behind
  // the boom, 2 + 20 sin 80 + 8 sin 230 = 15.6 m above the base; with a 30 m jib it is below it.
  std::string jib = Replace(kJib, "max_deg: 10", "max_deg: 150");
  EXPECT_TRUE(Load(WithStructure("", jib)).ok());
  jib = Replace(jib, "length_m: 8", "length_m: 30");
  jib = Replace(jib, "min_deg: -45", "min_deg: 0");
  jib = Replace(jib, "initial_deg: -30", "initial_deg: 0");
  const LoadResult r = Load(WithStructure("", jib));
  const ScenarioError* e = Find(r, "cranes[0].jib.max_deg");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("the jib tip is"));
  EXPECT_THAT(e->message, HasSubstr("jib 150 deg"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

// --- gantry cranes -------------------------------------------------------------------------------

// A goliath crane on the quay (rails along y of W: yaw 90 deg), a 150 t block on a 4-fall hook
// block with four slings, hanging 20 m below the hoist point.
const std::string kGantry = R"(liftsim_scenario: 1
name: gantry_lift
cranes:
  - id: goliath
    kind: gantry
    base: {position_m: [10, 0, 3], yaw_deg: 90}
    gantry:
      span_m: 60
      height_m: 50
      girder: {mass_kg: 400000, width_m: 6, depth_m: 8}
      legs: {mass_kg: 150000, width_m: 4}
      trolley: {mass_kg: 60000, size_m: [10, 8, 4], center_m: [0, 0, 2]}
      hoist_point_m: [0, 0, -1.5]
    travel: {initial_m: 5, min_m: -100, max_m: 100, max_speed_mps: 0.5, max_accel_mps2: 0.2}
    trolley: {initial_m: -10, min_m: -25, max_m: 25, max_speed_mps: 0.4, max_accel_mps2: 0.15}
    hoist: {initial_paid_out_m: 80, min_paid_out_m: 10, max_paid_out_m: 300, max_speed_mps: 0.5, max_accel_mps2: 0.25, falls: 4}
    wire: {ea_N: 2.6e8}
    rigging:
      hook_mass_kg: 5000
      slings: {length_m: 10, ea_N: 2.0e8}
    control:
      load_chart: {radius_m: [0, 25], capacity_kg: [200000, 200000]}
    payload: block
payloads:
  - id: block
    shape: {type: box, size_m: [12, 10, 4]}
    mass_kg: 150000
)";

TEST(LoaderGantryTest, AGantryCraneLoadsWithItsGeometryDrivesAndInitialPose) {
  const LoadResult r = Load(kGantry);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  ASSERT_EQ(m.cranes.size(), 1u);
  const CraneModel& c = m.cranes[0];
  EXPECT_EQ(c.kind, CraneKind::kGantry);
  EXPECT_EQ(c.vessel_index, -1);
  EXPECT_FALSE(c.has_jib);
  const GantryGeometry& g = c.gantry;
  EXPECT_DOUBLE_EQ(g.span_m, 60.0);
  EXPECT_DOUBLE_EQ(g.height_m, 50.0);
  EXPECT_DOUBLE_EQ(g.girder_mass_kg, 400000.0);
  EXPECT_DOUBLE_EQ(g.girder_width_m, 6.0);
  EXPECT_DOUBLE_EQ(g.girder_depth_m, 8.0);
  EXPECT_DOUBLE_EQ(g.leg_mass_kg, 150000.0);
  EXPECT_DOUBLE_EQ(g.leg_width_m, 4.0);
  EXPECT_DOUBLE_EQ(g.trolley.mass_kg, 60000.0);
  EXPECT_EQ(g.trolley.size_m, Vec3(10.0, 8.0, 4.0));
  EXPECT_EQ(g.trolley.p_center_m, Vec3(0.0, 0.0, 2.0));
  EXPECT_EQ(g.p_hoist_m, Vec3(0.0, 0.0, -1.5));
  EXPECT_TRUE(c.travel.limited);
  EXPECT_DOUBLE_EQ(c.travel.min, -100.0);
  EXPECT_DOUBLE_EQ(c.travel.max, 100.0);
  EXPECT_DOUBLE_EQ(c.travel.max_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.travel.max_accel, 0.2);
  EXPECT_TRUE(c.trolley.limited);
  EXPECT_DOUBLE_EQ(c.trolley.min, -25.0);
  EXPECT_DOUBLE_EQ(c.trolley.max, 25.0);
  EXPECT_DOUBLE_EQ(c.trolley.max_speed, 0.4);
  EXPECT_DOUBLE_EQ(c.trolley.max_accel, 0.15);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].travel_m, 5.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].trolley_m, -10.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].slew_rad, 0.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].luff_rad, 0.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 80.0);
  EXPECT_EQ(c.rigging.wire.n_falls, 4);
  EXPECT_TRUE(c.rigging.has_hook);
  EXPECT_EQ(c.rigging.num_slings, 4);
  // FinalizeModel: the tree's two dofs (travel, trolley) and the 760 t structure.
  EXPECT_EQ(c.tree.num_dofs, 2);
  EXPECT_GE(c.hoist_site, 0);
  EXPECT_NEAR(c.reference_inertia.mass, 400e3 + 2 * 150e3 + 60e3, 1e-6);
  // The block hangs below the hoist point: (5, -10, 48.5) in C, the rails along y of W.
  const State s = MakeInitialState(m);
  EXPECT_DOUBLE_EQ(s.cranes[0].travel.position, 5.0);
  EXPECT_DOUBLE_EQ(s.cranes[0].trolley.position, -10.0);
  const Vec3 p_WT = c.X_VC * HoistTipInBase(c, s.cranes[0]).p_CT;
  EXPECT_NEAR(p_WT.x(), 20.0, 1e-9);
  EXPECT_NEAR(p_WT.y(), 5.0, 1e-9);
  EXPECT_NEAR(p_WT.z(), 51.5, 1e-9);
  const Vec3 p_WL = s.payloads[0].X_WL.p_AB;
  EXPECT_NEAR(p_WL.x(), 20.0, 0.05);
  EXPECT_NEAR(p_WL.y(), 5.0, 0.05);
  EXPECT_LT(p_WL.z(), 51.5 - 20.0);
  EXPECT_GT(p_WL.z() - 2.0, 0.0);  // the block's bottom above the water
  // The load chart's radius is the trolley's outreach from the rails' centre line.
  EXPECT_NEAR(crane_control::HookRadius(c, s.cranes[0]), 10.0, 1e-9);
}

TEST(LoaderGantryTest, TheLoadedGantryHoldsItsLoadAndTravels) {
  const LoadResult r = Load(kGantry);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  State s = MakeInitialState(m);
  const Vec3 p0 = s.payloads[0].X_WL.p_AB;
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  Inputs in;
  for (int i = 0; i < 1000; ++i)
    Step(m, in, &s, &out, &ws);
  EXPECT_LT((s.payloads[0].X_WL.p_AB - p0).norm(), 0.05);
  // The hook carries the block and the hook block: (150 t + 5 t) g in the falls.
  EXPECT_NEAR(out.cranes[0].hook_load_N, 155e3 * m.gravity_mps2, 0.02 * 155e3 * m.gravity_mps2);
  // Full travel command: 0.2 m/s^2 for 2 s.
  in.cranes[0].travel = 1.0;
  for (int i = 0; i < 2000; ++i)
    Step(m, in, &s, &out, &ws);
  EXPECT_NEAR(out.cranes[0].travel_rate_mps, 0.4, 1e-6);
  EXPECT_NEAR(out.cranes[0].travel_m, 5.0 + 0.4, 1e-3);
  EXPECT_EQ(out.cranes[0].trolley_rate_mps, 0.0);
}

TEST(LoaderGantryTest, AGantryOnAVesselIsCheckedAgainstItsDeckAndMass) {
  // A 16 m span gantry across the barge's deck (z = 3 in V): the hoist point at 3 + 20 - 1 =
  // 22 m; on 16 m of wire the 4 m box's bottom is at 2 m, below the deck.
  const std::string text =
      Replace(Replace(kValid, R"(    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: -90, max_speed_degps: 5, max_accel_degps2: 4}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 1}
)",
                      R"(    kind: gantry
    gantry: {span_m: 16, height_m: 20, hoist_point_m: [0, 0, -1]}
    travel: {initial_m: 25, min_m: 0, max_m: 50, max_speed_mps: 0.3, max_accel_mps2: 0.1}
    trolley: {initial_m: 0, min_m: -7, max_m: 7, max_speed_mps: 0.3, max_accel_mps2: 0.1}
)"),
              "base: {position_m: [-30, -5, 3]}", "base: {position_m: [-30, 0, 3]}");
  EXPECT_TRUE(Load(text).ok()) << FormatErrors(Load(text).errors);
  LoadResult r = Load(Replace(text, "initial_paid_out_m: 10", "initial_paid_out_m: 16"));
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("inside the hull of vessel 'barge'"));
  EXPECT_THAT(e->message, HasSubstr("bottom at z = 2 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // The gantry's masses count against the vessel's (reported at gantry).
  const std::string heavy = Replace(text, "span_m: 16,",
                                    "span_m: 16, girder: {mass_kg: 1.0e7, "
                                    "width_m: 2, depth_m: 2},");
  r = Load(heavy);
  e = Find(r, "cranes[0].gantry");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, LineOf(heavy, "    gantry:"));
  EXPECT_THAT(e->message, HasSubstr("weigh 10000 t in all (their structure masses), not less "
                                    "than the vessel's own 8200 t"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

TEST(LoaderGantryTest, InitialStateChecksUseTheTrolleysHoistPoint) {
  // A single wire to the block's bottom on too little rope (3 m on 4 falls, its top 4 m above the
  // attachment): the block would start at the hoist point.
  std::string text = Replace(kGantry, "initial_paid_out_m: 80", "initial_paid_out_m: 12");
  text = Replace(
      text, "    rigging:\n      hook_mass_kg: 5000\n      slings: {length_m: 10, ea_N: 2.0e8}\n",
      "");
  text =
      Replace(text, "    mass_kg: 150000\n", "    mass_kg: 150000\n    attachment_m: [0, 0, -2]\n");
  LoadResult r = Load(text);
  const ScenarioError* e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("payload 'block' would start at the trolley's hoist point: its "
                                    "top is 4 m above the wire attachment; pay out more than 4 "
                                    "falls x that = 16 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Resting on the world above the hoist point (on a tower, its top at z = 58 m), the rope left
  // "just taut".
  text = Replace(kGantry, "initial_paid_out_m: 80, ", "");
  text = Replace(text, "    mass_kg: 150000\n",
                 "    mass_kg: 150000\n    initial: {on: world, position_m: [20, 5, 60]}\n"
                 "contacts:\n  ground:\n"
                 "    - {id: tower, center_m: [20, 5, 29], size_m: [20, 20, 58]}\n");
  r = Load(text);
  e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("not below the trolley's hoist point (z = 51.5 m): raise the "
                                    "hoist point or rest it lower"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Resting under it (in a pit, its floor at z = -62 m), too far down for the hook limits.
  text = Replace(text, "position_m: [20, 5, 60]", "position_m: [20, 5, -60]");
  text = Replace(text, "center_m: [20, 5, 29], size_m: [20, 20, 58]",
                 "center_m: [20, 5, -72], size_m: [20, 20, 20]");
  r = Load(text);
  e = Find(r, "cranes[0].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("m from the trolley's hoist point = "));
  EXPECT_THAT(e->message, HasSubstr("move the payload or the trolley"));
}

TEST(LoaderGantryTest, GantryErrorsNameTheKeyAndLine) {
  struct Case {
    std::string from;  // replaced in kGantry
    std::string to;
    const char* key;
    const char* line_text;  // the error is on the line holding this (in the edited text)
    const char* message;
  };
  const std::string travel =
      "    travel: {initial_m: 5, min_m: -100, max_m: 100, max_speed_mps: 0.5, max_accel_mps2: "
      "0.2}\n";
  const std::string trolley =
      "    trolley: {initial_m: -10, min_m: -25, max_m: 25, max_speed_mps: 0.4, max_accel_mps2: "
      "0.15}\n";
  const Case cases[] = {
      // Boom crane keys on a gantry crane.
      {"    gantry:\n", "    boom_length_m: 30\n    gantry:\n", "cranes[0].boom_length_m",
       "boom_length_m: 30",
       "not a key of a gantry crane (kind: gantry): a gantry crane has no boom"},
      {"    gantry:\n", "    boom_foot_m: [1, 0, 2]\n    gantry:\n", "cranes[0].boom_foot_m",
       "boom_foot_m:", "a gantry crane has no boom: its hoist rope leaves the trolley"},
      {"    gantry:\n",
       "    slew: {initial_deg: 0, max_speed_degps: 1, max_accel_degps2: 1}\n    gantry:\n",
       "cranes[0].slew", "    slew:",
       "a gantry crane does not slew: its drives are travel (along the rails) and trolley"},
      {"    gantry:\n",
       "    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 1, "
       "max_accel_degps2: 1}\n    gantry:\n",
       "cranes[0].luff", "    luff:", "a gantry crane does not luff: its drives are travel"},
      {"    gantry:\n",
       "    jib: {length_m: 8, initial_deg: 0, min_deg: -45, max_deg: 10, max_speed_degps: 2, "
       "max_accel_degps2: 1}\n    gantry:\n",
       "cranes[0].jib", "    jib:", "a gantry crane has no knuckle jib; remove jib"},
      {"    gantry:\n", "    structure: {boom: {mass_kg: 0}}\n    gantry:\n", "cranes[0].structure",
       "    structure:", "a gantry crane gives its masses in gantry (girder, legs, trolley)"},
      // The kind.
      {"kind: gantry", "kind: portal", "cranes[0].kind", "kind: portal",
       "unsupported crane kind 'portal'; a crane is boom"},
      // Missing blocks.
      {"      hoist_point_m: [0, 0, -1.5]\n", "", "cranes[0].gantry.hoist_point_m", "span_m: 60",
       "missing required key 'hoist_point_m'"},
      {travel, "", "cranes[0].travel", "  - id: goliath", "missing required key 'travel'"},
      {"    gantry:\n      span_m: 60\n", "    gantry:\n", "cranes[0].gantry.span_m",
       "height_m: 50", "missing required key 'span_m'"},
      // Linear drives.
      {"initial_m: 5,", "initial_m: 150,", "cranes[0].travel.initial_m",
       "    travel:", "must be within [min_m, max_m] = [-100, 100] (got 150)"},
      {"min_m: -100, max_m: 100", "min_m: 100, max_m: 100", "cranes[0].travel.max_m",
       "    travel:", "must be greater than min_m (100) (got 100)"},
      {"max_speed_mps: 0.4", "max_speed_mps: 0", "cranes[0].trolley.max_speed_mps",
       "trolley: {initial_m", "must be > 0 (got 0)"},
      {trolley,
       "    trolley: {initial_m: -10, max_m: 25, max_speed_mps: 0.4, max_accel_mps2: 0.15}\n",
       "cranes[0].trolley.min_m", "trolley: {initial_m", "missing required key 'min_m'"},
      {"max_accel_mps2: 0.15", "max_accel_mps: 0.15", "cranes[0].trolley.max_accel_mps",
       "trolley: {initial_m", "did you mean 'max_accel_mps2'?"},
      // The trolley within the span.
      {"min_m: -25, max_m: 25", "min_m: -35, max_m: 25", "cranes[0].trolley.min_m",
       "trolley: {initial_m",
       "the trolley runs on the girder between the legs: |min_m| must be at most "
       "gantry.span_m / 2 = 30 m (got -35)"},
      {"min_m: -25, max_m: 25", "min_m: -25, max_m: 30.5", "cranes[0].trolley.max_m",
       "trolley: {initial_m", "|max_m| must be at most gantry.span_m / 2 = 30 m (got 30.5)"},
      // The gantry's parts.
      {"span_m: 60", "span_m: -60", "cranes[0].gantry.span_m", "span_m: -60",
       "must be > 0 (got -60)"},
      {"hoist_point_m: [0, 0, -1.5]", "hoist_point_m: [0, 0, -52]",
       "cranes[0].gantry.hoist_point_m", "hoist_point_m:",
       "the hoist point is 2 m below the rails (height_m + hoist_point_m z must be "
       "> 0"},
      {"girder: {mass_kg: 400000, width_m: 6, depth_m: 8}", "girder: {mass_kg: 400000, width_m: 6}",
       "cranes[0].gantry.girder.depth_m", "girder:",
       "missing required key 'depth_m' (girder has mass_kg 4e+05 > 0: its section needs width_m "
       "and depth_m)"},
      {"legs: {mass_kg: 150000, width_m: 4}", "legs: {mass_kg: 150000}",
       "cranes[0].gantry.legs.width_m", "legs:",
       "missing required key 'width_m' (legs have "
       "mass_kg 150000 > 0 (each)"},
      {"legs: {mass_kg: 150000, width_m: 4}", "legs: {mass_kg: -1, width_m: 4}",
       "cranes[0].gantry.legs.mass_kg", "legs:", "must be in [0, "},
      {"trolley: {mass_kg: 60000, size_m: [10, 8, 4], center_m: [0, 0, 2]}",
       "trolley: {mass_kg: 60000, center_m: [0, 0, 2]}", "cranes[0].gantry.trolley.size_m",
       "      trolley:",
       "its box needs size_m [x, y, z] and center_m [x, y, z] in the trolley "
       "frame"},
      {"girder: {", "griders: {", "cranes[0].gantry.griders", "griders:", "unknown key 'griders'"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(kGantry, c.from, c.to);
    const LoadResult r = Load(text);
    EXPECT_FALSE(r.ok()) << c.key;
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->file, "test.yaml");
    EXPECT_EQ(e->line, LineOf(text, c.line_text)) << c.key;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.key;
    // One error, except for a misspelt required key (unknown, and missing).
    const std::size_t n = std::string(c.message).find("did you mean") != std::string::npos ? 2 : 1;
    EXPECT_EQ(r.errors.size(), n) << c.key << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderGantryTest, ABoomCraneHasNoGantryKeys) {
  const struct {
    const char* line;
    const char* key;
    const char* message;
  } cases[] = {
      {"    gantry: {span_m: 60, height_m: 50, hoist_point_m: [0, 0, -1]}\n", "cranes[0].gantry",
       "gantry (the portal's and the trolley's geometry and masses) is only for a gantry crane "
       "(kind: gantry); this crane is a boom crane (the default kind), driven by slew and luff: "
       "add kind: gantry, or remove gantry"},
      {"    travel: {initial_m: 0, min_m: -1, max_m: 1, max_speed_mps: 1, max_accel_mps2: 1}\n",
       "cranes[0].travel",
       "travel (the portal's drive along its rails) is only for a gantry crane"},
      {"    trolley: {initial_m: 0, min_m: -1, max_m: 1, max_speed_mps: 1, max_accel_mps2: 1}\n",
       "cranes[0].trolley",
       "trolley (the trolley's drive across the girder) is only for a gantry "
       "crane"},
  };
  for (const auto& c : cases) {
    const std::string text = Replace(kValid, "    hoist: {", std::string(c.line) + "    hoist: {");
    const LoadResult r = Load(text);
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->line, LineOf(text, c.line)) << c.key;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.key;
    EXPECT_EQ(r.errors.size(), 1u) << c.key << "\n" << FormatErrors(r.errors);
  }
  // kind: boom is the default, said out loud.
  const LoadResult r =
      Load(Replace(kValid, "    vessel: barge\n", "    kind: boom\n    vessel: barge\n"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.cranes[0].kind, CraneKind::kBoom);
  EXPECT_EQ(Load(kValid).scenario->model.cranes[0].kind, CraneKind::kBoom);
}

// --- a goliath's second trolley (portal) -------------------------------------------------------

// The goliath of kGantry with its 150 t block on a single wire at 6 m from the block's centre, and
// a second, lower trolley running under its girder (portal: goliath) holding the block 4 m the
// other side of it: 40 % of the weight on the upper hoist, 60 % on the lower (the lever rule).
// The upper hoist point at (5, -6, 48.5) in C, (16, 5, 51.5) in W; the lower one at
// (5, 4, 43) in C, (6, 5, 46) in W; both wires 20 m and 14.5 m long to z = 31.5.
const std::string kTwoTrolleysHead = R"(liftsim_scenario: 1
name: goliath_two_trolleys
cranes:
)";
const std::string kUpperTrolley = R"(  - id: goliath
    kind: gantry
    base: {position_m: [10, 0, 3], yaw_deg: 90}
    gantry:
      span_m: 60
      height_m: 50
      girder: {mass_kg: 400000, width_m: 6, depth_m: 8}
      legs: {mass_kg: 150000, width_m: 4}
      trolley: {mass_kg: 60000, size_m: [10, 8, 4], center_m: [0, 0, 2]}
      hoist_point_m: [0, 0, -1.5]
    travel: {initial_m: 5, min_m: -100, max_m: 100, max_speed_mps: 0.5, max_accel_mps2: 0.2}
    trolley: {initial_m: -6, min_m: -25, max_m: 25, max_speed_mps: 0.4, max_accel_mps2: 0.15}
    hoist: {initial_paid_out_m: 80, min_paid_out_m: 10, max_paid_out_m: 300, max_speed_mps: 0.5, max_accel_mps2: 0.25, falls: 4}
    wire: {ea_N: 2.6e8}
    rigging: {attachment_m: [6, 0, 2]}
    control:
      load_chart: {radius_m: [0, 25], capacity_kg: [200000, 200000]}
    payload: block
)";
const std::string kLowerTrolley = R"(  - id: goliath_lower
    kind: gantry
    portal: goliath
    gantry:
      height_m: 46
      trolley: {mass_kg: 40000, size_m: [8, 6, 3], center_m: [0, 0, -1.5]}
      hoist_point_m: [0, 0, -3]
    trolley: {initial_m: 4, min_m: -25, max_m: 25, max_speed_mps: 0.3, max_accel_mps2: 0.1}
    hoist: {initial_paid_out_m: 58, min_paid_out_m: 10, max_paid_out_m: 200, max_speed_mps: 0.4, max_accel_mps2: 0.2, falls: 4}
    wire: {ea_N: 2.6e8}
    rigging: {attachment_m: [-4, 0, 2]}
    control:
      load_chart: {radius_m: [0, 25], capacity_kg: [100000, 100000]}
    payload: block
)";
const std::string kTwoTrolleysPayloads = R"(payloads:
  - id: block
    shape: {type: box, size_m: [12, 10, 4]}
    mass_kg: 150000
)";
const std::string kTwoTrolleys =
    kTwoTrolleysHead + kUpperTrolley + kLowerTrolley + kTwoTrolleysPayloads;

TEST(LoaderPortalTest, ASecondTrolleyRunsOnTheFirstCranesPortal) {
  const LoadResult r = Load(kTwoTrolleys);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;  // FinalizeModel passed (CheckSharedPortal)
  ASSERT_EQ(m.cranes.size(), 2u);
  const CraneModel& upper = m.cranes[0];
  const CraneModel& lower = m.cranes[1];
  EXPECT_EQ(upper.portal_crane, -1);
  EXPECT_EQ(lower.portal_crane, 0);
  EXPECT_EQ(lower.kind, CraneKind::kGantry);
  // Inherited: the rails, the vessel (none), the span and the initial travel.
  EXPECT_EQ(lower.X_VC.p_AB, upper.X_VC.p_AB);
  EXPECT_EQ(lower.X_VC.p_AB, Vec3(10.0, 0.0, 3.0));
  EXPECT_EQ(lower.X_VC.q_AB.coeffs(), upper.X_VC.q_AB.coeffs());
  EXPECT_EQ(lower.vessel_index, -1);
  EXPECT_DOUBLE_EQ(lower.gantry.span_m, 60.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[1].travel_m, 5.0);
  // Its own: the trolley's height, body and hoist point, its trolley drive; the portal's masses
  // and the travel drive are the owner's (this one's travel limits left default).
  EXPECT_DOUBLE_EQ(lower.gantry.height_m, 46.0);
  EXPECT_EQ(lower.gantry.girder_mass_kg, 0.0);
  EXPECT_EQ(lower.gantry.leg_mass_kg, 0.0);
  EXPECT_DOUBLE_EQ(lower.gantry.trolley.mass_kg, 40000.0);
  EXPECT_EQ(lower.gantry.p_hoist_m, Vec3(0.0, 0.0, -3.0));
  EXPECT_EQ(lower.travel.max_speed, DriveLimits{}.max_speed);
  EXPECT_EQ(lower.travel.min, DriveLimits{}.min);
  EXPECT_EQ(lower.travel.max, DriveLimits{}.max);
  EXPECT_DOUBLE_EQ(lower.trolley.min, -25.0);
  EXPECT_DOUBLE_EQ(lower.trolley.max_speed, 0.3);
  EXPECT_DOUBLE_EQ(m.initial.cranes[1].trolley_m, 4.0);
  EXPECT_EQ(lower.tree.num_dofs, 2);
  EXPECT_NEAR(lower.reference_inertia.mass, 40e3, 1e-6);
  EXPECT_EQ(upper.payload_index, 0);
  EXPECT_EQ(lower.payload_index, 0);
  // The hoist points where the comment says.
  const State s = MakeInitialState(m);
  EXPECT_DOUBLE_EQ(s.cranes[1].travel.position, 5.0);
  const Vec3 p_WT0 = upper.X_VC * HoistTipInBase(upper, s.cranes[0]).p_CT;
  const Vec3 p_WT1 = lower.X_VC * HoistTipInBase(lower, s.cranes[1]).p_CT;
  EXPECT_NEAR((p_WT0 - Vec3(16.0, 5.0, 51.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((p_WT1 - Vec3(6.0, 5.0, 46.0)).norm(), 0.0, 1e-9);
  // The block hangs level between them, its centre 10 m along the rails from x = 16 by 6 : 4.
  const Vec3 p_WL = s.payloads[0].X_WL.p_AB;
  EXPECT_NEAR(p_WL.x(), 10.0, 0.05);
  EXPECT_NEAR(p_WL.y(), 5.0, 0.05);
  EXPECT_NEAR(p_WL.z(), 31.5 - 2.0, 0.1);
}

TEST(LoaderPortalTest, TheTwoHoistsShareTheBlockByTheLeverRuleAndOneDriveTravelsBoth) {
  const LoadResult r = Load(kTwoTrolleys);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  State s = MakeInitialState(m);
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  Inputs in;
  for (int i = 0; i < 1000; ++i)
    Step(m, in, &s, &out, &ws);
  // T_upper 6 m = T_lower 4 m about the block's centre of gravity, T_upper + T_lower = W.
  const double W = 150e3 * m.gravity_mps2;
  std::printf("hook loads: upper %.5e N (lever rule %.5e), lower %.5e N (%.5e)\n",
              out.cranes[0].hook_load_N, 0.4 * W, out.cranes[1].hook_load_N, 0.6 * W);
  EXPECT_NEAR(out.cranes[0].hook_load_N / (0.4 * W), 1.0, 2e-3);
  EXPECT_NEAR(out.cranes[1].hook_load_N / (0.6 * W), 1.0, 2e-3);
  // The owner's travel drive moves both trolleys; the lower one's travel command is unused.
  in.cranes[0].travel = 1.0;
  in.cranes[1].travel = -1.0;
  for (int i = 0; i < 2000; ++i)
    Step(m, in, &s, &out, &ws);
  EXPECT_NEAR(out.cranes[0].travel_m, 5.0 + 0.4, 1e-3);
  EXPECT_EQ(out.cranes[1].travel_m, out.cranes[0].travel_m);
  EXPECT_EQ(out.cranes[1].travel_force_N, 0.0);
}

TEST(LoaderPortalTest, OnAVesselTheSecondTrolleyIsCheckedWithTheOwnersRailsAndMass) {
  // The 16 m gantry on the barge of AGantryOnAVesselIsCheckedAgainstItsDeckAndMass (rails at
  // (-30, 0, 3) in V, travel 25: above (-5, 0) in V), and a lower trolley under its girder with
  // its own 1 t box (clear of box1): its hoist point at (25, 5, 15 - 1 = 14) in C, (-5, 5, 17)
  // in V.
  std::string text = Replace(Replace(kValid, R"(    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: -90, max_speed_degps: 5, max_accel_degps2: 4}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 1}
)",
                                     R"(    kind: gantry
    gantry: {span_m: 16, height_m: 20, hoist_point_m: [0, 0, -1]}
    travel: {initial_m: 25, min_m: 0, max_m: 50, max_speed_mps: 0.3, max_accel_mps2: 0.1}
    trolley: {initial_m: 0, min_m: -7, max_m: 7, max_speed_mps: 0.3, max_accel_mps2: 0.1}
)"),
                             "base: {position_m: [-30, -5, 3]}", "base: {position_m: [-30, 0, 3]}");
  text = Replace(text, "payloads:\n", R"(  - id: lower
    kind: gantry
    portal: main
    gantry:
      height_m: 15
      trolley: {mass_kg: 2000, size_m: [2, 2, 1], center_m: [0, 0, -0.5]}
      hoist_point_m: [0, 0, -1]
    trolley: {initial_m: 5, min_m: -7, max_m: 7, max_speed_mps: 0.3, max_accel_mps2: 0.1}
    hoist: {initial_paid_out_m: 5, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.25}
    wire: {ea_N: 1.0e8}
    payload: box2
payloads:
)");
  text += R"(  - id: box2
    shape: {type: box, size_m: [2, 2, 2]}
    mass_kg: 1000
)";
  LoadResult r = Load(text);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  EXPECT_EQ(r.scenario->model.cranes[1].vessel_index, 0);
  EXPECT_EQ(r.scenario->model.cranes[1].portal_crane, 0);
  EXPECT_EQ(r.scenario->model.cranes[1].X_VC.p_AB, Vec3(-30.0, 0.0, 3.0));
  // The deck check from its hoist point: on 13 m of wire box2's bottom is at 17 - 13 - 2 = 2 m,
  // below the deck (z = 3 in V).
  r = Load(Replace(text, "initial_paid_out_m: 5,", "initial_paid_out_m: 13,"));
  const ScenarioError* e = Find(r, "cranes[1].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("payload 'box2' would start inside the hull of vessel "
                                    "'barge': it hangs over the deck with its bottom at z = 2 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Resting on the deck below its hoist point, the rope just taut: 17 - (3 + 2) = 12 m.
  std::string resting = Replace(text, "initial_paid_out_m: 5, ", "");
  resting += "    initial: {on: barge, position_m: [-5, 5]}\n";
  r = Load(resting);
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  r = Load(Replace(resting,
                   "max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.25}\n    "
                   "wire: {ea_N: 1.0e8}\n    payload: box2",
                   "max_paid_out_m: 10, max_speed_mps: 0.5, max_accel_mps2: 0.25}\n    "
                   "wire: {ea_N: 1.0e8}\n    payload: box2"));
  e = Find(r, "cranes[1].hoist.initial_paid_out_m");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->message, HasSubstr("1 fall(s) x 12 m from the trolley's hoist point = 12 m"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
  // Its trolley counts in the vessel's weight with the owner's portal: 8100 t + 200 t > 8200 t,
  // reported at the last crane on the vessel with masses.
  const std::string heavy = Replace(Replace(text, "span_m: 16,",
                                            "span_m: 16, girder: {mass_kg: 8.1e6, width_m: 2, "
                                            "depth_m: 2},"),
                                    "trolley: {mass_kg: 2000,", "trolley: {mass_kg: 2.0e5,");
  r = Load(heavy);
  e = Find(r, "cranes[1].gantry");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, LineOf(heavy, "    gantry:\n      height_m: 15"));
  EXPECT_THAT(e->message, HasSubstr("weigh 8300 t in all"));
  EXPECT_EQ(r.errors.size(), 1u) << FormatErrors(r.errors);
}

TEST(LoaderPortalTest, PortalErrorsNameTheKeyLineAndWhy) {
  struct Case {
    std::string text;
    const char* key;
    const char* line_text;  // the error is on the line holding this
    const char* message;
  };
  const std::string head = kTwoTrolleysHead;
  const std::string payloads = kTwoTrolleysPayloads;
  const auto lower = [&](const std::string& from, const std::string& to) {
    return head + kUpperTrolley + Replace(kLowerTrolley, from, to) + payloads;
  };
  const std::string boom_crane = R"(  - id: quay_crane
    base: {position_m: [-40, 0, 3]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 4}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 1}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.25}
    wire: {ea_N: 1.0e8}
)";
  // A third trolley on the second one's "portal", with no payload.
  std::string third = Replace(kLowerTrolley, "id: goliath_lower", "id: goliath_third");
  third = Replace(third, "portal: goliath", "portal: goliath_lower");
  third = Replace(third, "    rigging: {attachment_m: [-4, 0, 2]}\n", "");
  third = Replace(third, "    payload: block\n", "");
  const Case cases[] = {
      // The reference.
      {lower("portal: goliath", "portal: goliat"), "cranes[1].portal", "portal: goliat",
       "no crane has the id 'goliat'; did you mean 'goliath'?"},
      {lower("portal: goliath", "portal: \"\""), "cranes[1].portal", "portal: \"\"",
       "must not be empty"},
      {lower("portal: goliath", "portal: [goliath]"), "cranes[1].portal", "portal: [goliath]",
       "expected a string"},
      {lower("portal: goliath", "portal: block"), "cranes[1].portal", "portal: block",
       "no crane has the id 'block' ('block' is the id of payload payloads[0])"},
      {lower("portal: goliath", "portal: goliath_lower"), "cranes[1].portal",
       "portal: goliath_lower", "a crane's trolley cannot run on its own portal"},
      {head + kLowerTrolley + kUpperTrolley + payloads, "cranes[0].portal", "portal: goliath",
       "crane 'goliath' (cranes[1]) comes after this crane in the cranes list; the portal's "
       "owner must come earlier"},
      {head + boom_crane + kUpperTrolley +
           Replace(kLowerTrolley, "portal: goliath", "portal: quay_crane") + payloads,
       "cranes[2].portal", "portal: quay_crane",
       "crane 'quay_crane' (cranes[0]) is a boom crane; portal names a gantry crane (kind: "
       "gantry)"},
      {head + kUpperTrolley + kLowerTrolley + third + payloads, "cranes[2].portal",
       "portal: goliath_lower",
       "crane 'goliath_lower' (cranes[1]) runs on the portal of crane 'goliath' itself; name the "
       "portal's owner: portal: goliath"},
      // What the portal's owner has, and this crane must not.
      {lower("    gantry:\n", "    base: {position_m: [10, 0, 3], yaw_deg: 90}\n    gantry:\n"),
       "cranes[1].base", "base: {position_m: [10, 0, 3], yaw_deg: 90}\n    gantry:\n      height",
       "this crane's trolley runs on the portal of crane 'goliath' (portal: goliath): the "
       "portal's rails (base) and vessel are that crane's (inherited); remove base"},
      {lower("    gantry:\n", "    vessel: barge\n    gantry:\n"), "cranes[1].vessel",
       "vessel: barge",
       "the portal's rails (base) and vessel are that crane's (inherited); "
       "remove vessel"},
      {lower("    trolley: {initial_m: 4,",
             "    travel: {initial_m: 5, min_m: -100, max_m: 100, max_speed_mps: 0.5, "
             "max_accel_mps2: 0.2}\n    trolley: {initial_m: 4,"),
       "cranes[1].travel",
       "travel: {initial_m: 5, min_m: -100, max_m: 100, max_speed_mps: 0.5, "
       "max_accel_mps2: 0.2}\n    trolley: {initial_m: 4",
       "the portal's travel drive (and initial travel) is that crane's, and moves both "
       "trolleys; remove travel"},
      {lower("      height_m: 46\n", "      span_m: 60\n      height_m: 46\n"),
       "cranes[1].gantry.span_m", "span_m: 60\n      height_m: 46",
       "the span is that crane's gantry.span_m (inherited); remove span_m"},
      {lower("      height_m: 46\n",
             "      height_m: 46\n      girder: {mass_kg: 0, width_m: 6, depth_m: 8}\n"),
       "cranes[1].gantry.girder", "girder: {mass_kg: 0",
       "the portal's girder and legs, and their masses, are that crane's (its gantry.girder); "
       "remove girder"},
      {lower("      height_m: 46\n",
             "      height_m: 46\n      legs: {mass_kg: 1000, width_m: 4}\n"),
       "cranes[1].gantry.legs", "legs: {mass_kg: 1000",
       "are that crane's (its gantry.legs); remove legs"},
      // The trolley within the owner's span.
      {lower("min_m: -25, max_m: 25, max_speed_mps: 0.3",
             "min_m: -35, max_m: 25, max_speed_mps: 0.3"),
       "cranes[1].trolley.min_m", "min_m: -35",
       "the trolley runs on the girder between the legs: |min_m| must be at most the portal's "
       "span (crane 'goliath''s gantry.span_m) / 2 = 30 m (got -35)"},
      // Only a gantry crane runs on a portal.
      {Replace(kValid, "    vessel: barge\n", "    vessel: barge\n    portal: goliath\n"),
       "cranes[0].portal", "portal: goliath",
       "portal (the gantry crane whose portal this crane's trolley runs on) is only for a gantry "
       "crane (kind: gantry); this crane is a boom crane"},
  };
  for (const Case& c : cases) {
    const LoadResult r = Load(c.text);
    EXPECT_FALSE(r.ok()) << c.key;
    const ScenarioError* e = Find(r, c.key);
    if (e == nullptr) continue;
    EXPECT_EQ(e->file, "test.yaml");
    EXPECT_EQ(e->line, LineOf(c.text, c.line_text)) << c.key;
    EXPECT_THAT(e->message, HasSubstr(c.message)) << c.key;
    EXPECT_EQ(r.errors.size(), 1u) << c.key << "\n" << FormatErrors(r.errors);
  }
}

TEST(LoaderGantryTest, TheShippedShipyardLiftLoads) {
  const LoadResult r = LoadScenarioFile(ScenarioPath("shipyard_gantry_lift.yaml"));
  ASSERT_TRUE(r.ok()) << FormatErrors(r.errors);
  const Model& m = r.scenario->model;
  EXPECT_EQ(m.name, "shipyard_gantry_lift");
  EXPECT_TRUE(m.vessels.empty());
  ASSERT_EQ(m.cranes.size(), 2u);
  const CraneModel& c = m.cranes[0];
  EXPECT_EQ(c.kind, CraneKind::kGantry);
  EXPECT_EQ(c.vessel_index, -1);
  EXPECT_EQ(c.portal_crane, -1);
  EXPECT_DOUBLE_EQ(c.gantry.span_m, 60.0);
  EXPECT_DOUBLE_EQ(c.gantry.height_m, 50.0);
  EXPECT_GE(c.rigging.wire.n_falls, 4);
  EXPECT_TRUE(c.rigging.has_hook);
  EXPECT_EQ(c.rigging.num_slings, 2);
  ASSERT_EQ(m.payloads.size(), 1u);
  EXPECT_DOUBLE_EQ(m.payloads[0].mass_kg, 150000.0);
  EXPECT_NEAR(c.reference_inertia.mass, 400e3 + 2 * 150e3 + 60e3, 1e-6);
  // The lower trolley on the goliath's portal, holding the same block.
  const CraneModel& lower = m.cranes[1];
  EXPECT_EQ(lower.kind, CraneKind::kGantry);
  EXPECT_EQ(lower.portal_crane, 0);
  EXPECT_EQ(lower.X_VC.p_AB, c.X_VC.p_AB);
  EXPECT_DOUBLE_EQ(lower.gantry.span_m, 60.0);
  EXPECT_LT(lower.gantry.height_m, c.gantry.height_m);
  EXPECT_EQ(lower.payload_index, 0);
  EXPECT_EQ(lower.rigging.num_slings, 2);
  EXPECT_NEAR(lower.reference_inertia.mass, 40e3, 1e-6);
  // The block rests on the quay (a ground box, its top at the rails' level z = 3 m), both ropes
  // just taut.
  ASSERT_EQ(m.initial.payloads.size(), 1u);
  EXPECT_TRUE(m.initial.payloads[0].resting);
  EXPECT_EQ(m.initial.payloads[0].vessel_index, -1);
  EXPECT_EQ(m.initial.payloads[0].X_PL.p_AB, Vec3(0.0, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(m.initial.cranes[0].paid_out_m, 0.0);
  EXPECT_DOUBLE_EQ(m.initial.cranes[1].paid_out_m, 0.0);
  ASSERT_EQ(m.contacts.shapes.size(), 2u);
  EXPECT_EQ(m.contacts.shapes[1].name, "ground:quay");
  EXPECT_DOUBLE_EQ(m.contacts.shapes[1].X_BS.p_AB.z() + m.contacts.shapes[1].half_extents_m.z(),
                   3.0);
  ASSERT_EQ(m.contacts.pairs.size(), 1u);
  // 60 s at rest: the block stays put on the quay, which carries its weight; the hooks carry
  // their hook blocks and ropes only.
  const double g = m.gravity_mps2;
  const double weight = 150e3 * g;
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  Inputs in;
  State run = MakeInitialState(m);
  const Vec3 p0 = run.payloads[0].X_WL.p_AB;
  EXPECT_NEAR(p0.z(), 5.0, 1e-9);
  double max_move = 0.0, contact_sum = 0.0, rest_load[2] = {0.0, 0.0};
  int n = 0;
  for (int k = 0; k < 60000; ++k) {
    Step(m, in, &run, &out, &ws);
    max_move = std::max(max_move, (run.payloads[0].X_WL.p_AB - p0).norm());
    if (k >= 10000) {
      contact_sum += out.payloads[0].contact_force_W.z();
      for (int i = 0; i < 2; ++i)
        rest_load[i] += out.cranes[i].hook_load_N;
      ++n;
    }
  }
  double hook_kg[2];
  for (int i = 0; i < 2; ++i) {
    const CraneModel& k = m.cranes[static_cast<std::size_t>(i)];
    const Vec3 p_WT = k.X_VC * HoistTipInBase(k, run.cranes[i]).p_CT;
    hook_kg[i] = rigging::HookMass(k.rigging, (run.cranes[i].rigging.hook.p_WH - p_WT).norm());
    rest_load[i] /= n;
  }
  std::printf(
      "shipyard at rest 60 s: max displacement %.3g mm, contact force / m g - 1 = %.2e, hook "
      "loads %.4e N, %.4e N (hook blocks and ropes %.4e N, %.4e N)\n",
      max_move * 1e3, contact_sum / n / weight - 1.0, rest_load[0], rest_load[1], hook_kg[0] * g,
      hook_kg[1] * g);
  EXPECT_LT(max_move, 1e-3);
  EXPECT_TRUE(out.payloads[0].in_contact);
  EXPECT_NEAR(contact_sum / n / weight, 1.0, 1e-3);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(rest_load[i] / (hook_kg[i] * g), 1.0, 0.01) << i;
  // Lift-off: both hoists up for 10 s (the hooks take up the slack, then the block), then held
  // 30 s (the loads averaged over the last 5 s). The lift points 2 m and 4 m from the block's
  // centre of gravity: 2/3 and 1/3 of it on the two hoists (the lever rule, with the hooks'
  // horizontal distances from it as the block hangs, the ropes' and slings' stretch tilting it a
  // little); each hook load also carries its hook block and the lumped share of its rope
  // (HookMass).
  in.cranes[0].hoist = 1.0;
  in.cranes[1].hoist = 1.0;
  for (int k = 0; k < 10000; ++k)
    Step(m, in, &run, &out, &ws);
  in.cranes[0].hoist = 0.0;
  in.cranes[1].hoist = 0.0;
  bool touched = false;
  double share_kg[2] = {0.0, 0.0}, arm_m[2] = {0.0, 0.0};
  n = 0;
  for (int k = 0; k < 30000; ++k) {
    Step(m, in, &run, &out, &ws);
    if (k >= 5000) touched = touched || out.payloads[0].in_contact;
    if (k < 25000) continue;
    for (int i = 0; i < 2; ++i) {
      const CraneModel& c_i = m.cranes[static_cast<std::size_t>(i)];
      const Vec3 p_WT = c_i.X_VC * HoistTipInBase(c_i, run.cranes[i]).p_CT;
      const Vec3 p_WH = run.cranes[i].rigging.hook.p_WH;
      share_kg[i] +=
          out.cranes[i].hook_load_N / g - rigging::HookMass(c_i.rigging, (p_WH - p_WT).norm());
      arm_m[i] += std::abs(p_WH.y() - run.payloads[0].X_WL.p_AB.y());
    }
    ++n;
  }
  for (int i = 0; i < 2; ++i) {
    share_kg[i] /= n;
    arm_m[i] /= n;
  }
  const double lever0 = 150e3 * arm_m[1] / (arm_m[0] + arm_m[1]);
  const double clearance = run.payloads[0].X_WL.p_AB.z() - p0.z();
  std::printf(
      "shipyard lifted: %.3f m clear of the quay; block shares %.1f kg, %.1f kg (lever rule "
      "%.1f kg, %.1f kg; arms %.4f m, %.4f m)\n",
      clearance, share_kg[0], share_kg[1], lever0, 150e3 - lever0, arm_m[0], arm_m[1]);
  EXPECT_FALSE(touched);
  EXPECT_GT(clearance, 0.3);
  EXPECT_NEAR(share_kg[0] + share_kg[1], 150e3, 0.001 * 150e3);
  // The block still swings a little across the span (some 3 cm/s) from the uneven pick-up: the
  // lever rule, a statics result, holds to its swing's shift of the arms.
  EXPECT_NEAR(share_kg[0] / lever0, 1.0, 0.01);
  EXPECT_NEAR(share_kg[0], 100e3, 0.01 * 100e3);
}

}  // namespace
}  // namespace liftsim::scenarios
