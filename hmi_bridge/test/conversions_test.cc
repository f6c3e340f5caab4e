#include "liftsim/hmi_bridge/conversions.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

using test_support::TestSnapshot;

TEST(ConversionsTest, CopyBoundedStringCopiesAndTerminates) {
  char dst[32];
  std::memset(dst, 'x', sizeof dst);
  EXPECT_EQ(CopyBoundedString("crane1", dst), 6u);
  EXPECT_STREQ(dst, "crane1");
  for (std::size_t i = 6; i < sizeof dst; ++i)
    EXPECT_EQ(dst[i], '\0') << i;  // no stale bytes
}

TEST(ConversionsTest, CopyBoundedStringTruncatesToTheBound) {
  char dst[32];
  const std::string id(40, 'a');
  EXPECT_EQ(CopyBoundedString(id, dst), 31u);
  EXPECT_EQ(std::string(dst), std::string(31, 'a'));
  EXPECT_EQ(CopyBoundedString(std::string(31, 'b'), dst), 31u);  // exactly the bound: kept
  EXPECT_EQ(std::string(dst), std::string(31, 'b'));
}

TEST(ConversionsTest, CopyBoundedStringDoesNotSplitAUtf8Character) {
  char dst[8];
  // "abcdef" + U+00E9 (2 bytes): the 7th and 8th bytes are the character, only 7 fit.
  EXPECT_EQ(CopyBoundedString("abcdef\xC3\xA9", dst), 6u);
  EXPECT_STREQ(dst, "abcdef");
  EXPECT_EQ(CopyBoundedString("abcde\xC3\xA9z", dst), 7u);  // the character fits whole
  EXPECT_STREQ(dst, "abcde\xC3\xA9");
}

TEST(ConversionsTest, SimStatus) {
  const Snapshot snap = TestSnapshot(42);
  liftsim_SimStatus s{};
  FillSimStatus(snap, {7, 1e-3, RunMode::kFast, 5, "north sea lift"}, &s);
  EXPECT_EQ(s.sim_id, 7u);
  EXPECT_EQ(s.step, 42);
  EXPECT_DOUBLE_EQ(s.time_s, 0.042);
  EXPECT_DOUBLE_EQ(s.dt_s, 1e-3);
  EXPECT_EQ(s.mode, kModeFast);
  EXPECT_EQ(s.num_vessels, 1);
  EXPECT_EQ(s.num_cranes, 2);
  EXPECT_EQ(s.num_payloads, 1);
  EXPECT_EQ(s.overruns, 45);
  EXPECT_EQ(s.dropped_snapshots, 5);
  EXPECT_DOUBLE_EQ(s.step_cost_us, 12.387);
  EXPECT_STREQ(s.scenario, "north sea lift");

  FillSimStatus(snap, {7, 1e-3, RunMode::kRealtime, 0, ""}, &s);
  EXPECT_EQ(s.mode, kModeRealtime);
  EXPECT_EQ(kModeRealtime, 0);
  EXPECT_EQ(kModeFast, 1);
}

TEST(ConversionsTest, VesselState) {
  const Snapshot snap = TestSnapshot(3);
  const VesselOutputs& v = snap.outputs.vessels[0];
  liftsim_VesselState s{};
  FillVesselState(snap.outputs, 0, "osv", &s);
  EXPECT_STREQ(s.id, "osv");
  EXPECT_EQ(s.step, 3);
  EXPECT_DOUBLE_EQ(s.time_s, 0.003);
  EXPECT_EQ(s.position_m.x, 4.0);
  EXPECT_EQ(s.position_m.y, 5.0);
  EXPECT_EQ(s.position_m.z, 6.0);
  EXPECT_EQ(s.orientation.w, v.X_WV.q_AB.w());  // scalar first
  EXPECT_EQ(s.orientation.x, v.X_WV.q_AB.x());
  EXPECT_EQ(s.orientation.y, v.X_WV.q_AB.y());
  EXPECT_EQ(s.orientation.z, v.X_WV.q_AB.z());
  EXPECT_EQ(s.orientation.w, 0.9);
  EXPECT_EQ(s.roll_rad, v.rpy_WV.roll_rad);
  EXPECT_EQ(s.pitch_rad, 0.02);
  EXPECT_EQ(s.yaw_rad, 0.03);
  EXPECT_EQ(s.velocity_mps.z, 9.0);
  EXPECT_EQ(s.velocity_mps.x, 4.0);
  EXPECT_EQ(s.angular_velocity_radps.y, 11.0);
  EXPECT_EQ(s.angular_velocity_radps.x, 7.0);
  EXPECT_EQ(s.angular_velocity_radps.z, 9.0);
}

TEST(ConversionsTest, CraneState) {
  const Snapshot snap = TestSnapshot(10);
  liftsim_CraneState s{};
  FillCraneState(snap.outputs, 1, "crane_b", &s);  // the second crane: base value 210
  EXPECT_STREQ(s.id, "crane_b");
  EXPECT_EQ(s.step, 10);
  EXPECT_DOUBLE_EQ(s.slew_rad, 210.1);
  EXPECT_DOUBLE_EQ(s.slew_rate_radps, 210.2);
  EXPECT_DOUBLE_EQ(s.luff_rad, 210.3);
  EXPECT_DOUBLE_EQ(s.luff_rate_radps, 210.4);
  EXPECT_DOUBLE_EQ(s.paid_out_m, 210.5);
  EXPECT_DOUBLE_EQ(s.paid_out_rate_mps, 210.6);
  EXPECT_DOUBLE_EQ(s.tension_N, 210.7);
  EXPECT_DOUBLE_EQ(s.max_tension_N, 210.8);
  EXPECT_DOUBLE_EQ(s.static_load_N, 210.9);
  EXPECT_DOUBLE_EQ(s.daf, 211.0);
  EXPECT_FALSE(s.slack);  // (10 + 1) odd
  EXPECT_DOUBLE_EQ(s.boom_tip_m.x, 211.1);
  EXPECT_DOUBLE_EQ(s.boom_tip_m.y, 211.2);
  EXPECT_DOUBLE_EQ(s.boom_tip_m.z, 211.3);
  EXPECT_DOUBLE_EQ(s.hook_m.x, 211.4);
  EXPECT_DOUBLE_EQ(s.hook_m.y, 211.5);
  EXPECT_DOUBLE_EQ(s.hook_m.z, 211.6);
  EXPECT_EQ(s.slew_cmd, 0.25);
  EXPECT_EQ(s.luff_cmd, -0.5);
  EXPECT_EQ(s.hoist_cmd, -0.75);
  EXPECT_TRUE(s.emergency_stop);

  FillCraneState(snap.outputs, 0, "crane_a", &s);
  EXPECT_TRUE(s.slack);
  EXPECT_FALSE(s.emergency_stop);
  EXPECT_DOUBLE_EQ(s.tension_N, 110.7);
}

TEST(ConversionsTest, PayloadState) {
  const Snapshot snap = TestSnapshot(2);
  const PayloadOutputs& p = snap.outputs.payloads[0];
  liftsim_PayloadState s{};
  FillPayloadState(snap.outputs, 0, std::string(40, 'p'), &s);
  EXPECT_EQ(std::string(s.id), std::string(31, 'p'));
  EXPECT_EQ(s.step, 2);
  EXPECT_EQ(s.position_m.z, -5.0);
  EXPECT_EQ(s.orientation.w, 0.5);
  EXPECT_EQ(s.orientation.z, p.X_WL.q_AB.z());
  EXPECT_EQ(s.roll_rad, -0.1);
  EXPECT_EQ(s.yaw_rad, -2.3);
  EXPECT_EQ(s.velocity_mps.x, -6.0);
  EXPECT_EQ(s.angular_velocity_radps.z, -11.0);
}

}  // namespace
}  // namespace liftsim::hmi_bridge
