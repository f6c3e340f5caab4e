#include "liftsim/io/feedback_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "liftsim/io/dbc.h"
#include "liftsim/io/j1939.h"

#ifndef LIFTSIM_DBC_FILE
#error "LIFTSIM_DBC_FILE must name io/dbc/liftsim.dbc"
#endif

namespace liftsim::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class FeedbackFramesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const DbcLoadResult r = LoadDbcFile(LIFTSIM_DBC_FILE);
    ASSERT_TRUE(r.ok()) << r.error;
    db_ = r.database;
  }

  // The DBC message of a frame, matched on the PGN (any source address and priority).
  const DbcMessage* MessageOf(const CanFrame& frame) const {
    for (const DbcMessage& m : db_.messages) {
      if (m.extended() && J1939Pgn(m.can_id()) == J1939Pgn(frame.id)) return &m;
    }
    return nullptr;
  }

  double Physical(const CanFrame& frame, const char* signal) const {
    const DbcMessage* m = MessageOf(frame);
    EXPECT_NE(m, nullptr);
    if (m == nullptr) return std::nan("");
    const DbcSignal* s = m->FindSignal(signal);
    EXPECT_NE(s, nullptr) << signal;
    if (s == nullptr) return std::nan("");
    return DecodePhysical(*s, frame.data);
  }

  std::int64_t Raw(const CanFrame& frame, const char* signal) const {
    const DbcMessage* m = MessageOf(frame);
    const DbcSignal* s = m == nullptr ? nullptr : m->FindSignal(signal);
    EXPECT_NE(s, nullptr) << signal;
    return s == nullptr ? -1 : DecodeRaw(*s, frame.data);
  }

  double Resolution(FeedbackFrame kind, const char* signal) const {
    const DbcMessage* m = db_.FindMessage(FeedbackFrameName(kind));
    return m->FindSignal(signal)->factor;
  }

  DbcDatabase db_;
};

TEST_F(FeedbackFramesTest, TheDbcDescribesEveryFeedbackFrame) {
  for (FeedbackFrame kind : kAllFeedbackFrames) {
    SCOPED_TRACE(FeedbackFrameName(kind));
    const DbcMessage* m = db_.FindMessage(FeedbackFrameName(kind));
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->extended());
    EXPECT_EQ(m->dlc, 8);
    EXPECT_EQ(m->transmitter, "liftsim");
    // The DBC's id is crane 0's frame with the default priority and source address.
    const std::uint32_t pgn = FeedbackPgn(kind);
    EXPECT_GE(pgn, 0xFF00U);  // Proprietary B
    EXPECT_LE(pgn, 0xFFFFU);
    EXPECT_EQ(m->can_id(),
              J1939Id(DefaultFeedbackPriority(kind), pgn, kDefaultFeedbackSourceAddress));
    EXPECT_EQ(J1939SourceAddress(m->can_id()), 0x80);
    EXPECT_EQ(static_cast<std::int64_t>(m->cycle_time_ms) * 1'000'000,
              DefaultFeedbackPeriodNs(kind));
    FeedbackFrame back;
    ASSERT_TRUE(FeedbackFrameOfId(m->can_id(), &back));
    EXPECT_EQ(back, kind);
    for (const DbcSignal& s : m->signals) {
      SCOPED_TRACE(s.name);
      EXPECT_TRUE(s.little_endian);
      EXPECT_EQ(s.offset, 0.0);
      EXPECT_LE(s.start_bit + s.length, 64);
      if (s.length == 2) {
        ASSERT_EQ(s.values.size(), 4u);  // alarm statuses
        EXPECT_EQ(s.values.at(0), "Off");
        EXPECT_EQ(s.values.at(1), "On");
        EXPECT_EQ(s.values.at(2), "Error");
        EXPECT_EQ(s.values.at(3), "NotAvailable");
      } else if (s.name != "FbCraneIndex") {
        // Numeric signals keep one raw value for "not available".
        const FeedbackScaling scaling{s.start_bit, s.length, s.is_signed, s.factor};
        ASSERT_EQ(s.values.size(), 1u);
        EXPECT_EQ(s.values.begin()->first, FeedbackNotAvailableRaw(scaling));
        EXPECT_EQ(s.values.begin()->second, "NotAvailable");
      }
    }
  }
  EXPECT_EQ(db_.FindMessage("FbAngles")->signals.size(), 4u);
  EXPECT_EQ(db_.FindMessage("FbHoist")->signals.size(), 3u);
  EXPECT_EQ(db_.FindMessage("FbLoad")->signals.size(), 3u);
  EXPECT_EQ(db_.FindMessage("FbStatus")->signals.size(), 7u);
}

TEST_F(FeedbackFramesTest, IdsArePriorityPgnAndSourceAddress) {
  const CraneFeedback v;
  EXPECT_EQ(EncodeFeedbackFrame(FeedbackFrame::kAngles, v, 0x80, 3).id, 0x0CFF5080U);
  EXPECT_EQ(EncodeFeedbackFrame(FeedbackFrame::kHoist, v, 0x80, 3).id, 0x0CFF5180U);
  EXPECT_EQ(EncodeFeedbackFrame(FeedbackFrame::kLoad, v, 0x81, 3).id, 0x0CFF5281U);
  EXPECT_EQ(EncodeFeedbackFrame(FeedbackFrame::kStatus, v, 0x80, 6).id, 0x18FF5380U);
  const CanFrame f = EncodeFeedbackFrame(FeedbackFrame::kStatus, v, 0x90, 7);
  EXPECT_TRUE(f.extended);
  EXPECT_FALSE(f.remote);
  EXPECT_EQ(f.dlc, 8);
  EXPECT_EQ(J1939Priority(f.id), 7);
  EXPECT_EQ(J1939SourceAddress(f.id), 0x90);
  EXPECT_EQ(J1939Pgn(f.id), kPgnFeedbackStatus);
  FeedbackFrame kind;
  EXPECT_FALSE(FeedbackFrameOfId(J1939Id(3, kPgnBjm1, 0x80), &kind));
}

// Encoding random values and decoding the frames through the DBC gives the values back within
// half a resolution step.
TEST_F(FeedbackFramesTest, DecodingThroughTheDbcGivesTheValuesBack) {
  std::mt19937_64 rng(42);
  const auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (int trial = 0; trial < 5000; ++trial) {
    CraneFeedback v;
    v.slew_rad = uniform(-720.0, 720.0) * kDeg;  // any angle: sent wrapped
    v.slew_rate_radps = uniform(-30.0, 30.0) * kDeg;
    v.luff_rad = uniform(-90.0, 90.0) * kDeg;
    v.luff_rate_radps = uniform(-30.0, 30.0) * kDeg;
    v.paid_out_m = uniform(0.0, 16000.0);
    v.paid_out_rate_mps = uniform(-30.0, 30.0);
    v.hook_height_m = uniform(-8000.0, 8000.0);
    v.tension_N = uniform(0.0, 1.6e8);
    v.max_tension_N = uniform(0.0, 1.6e8);
    v.daf = uniform(0.0, 60.0);
    v.sim_time_ns = static_cast<std::int64_t>(uniform(0.0, 4.0e15));
    v.crane_index = static_cast<std::uint8_t>(trial % 4);
    const int sa = 0x80 + v.crane_index;
    const auto frame = [&](FeedbackFrame k) {
      return EncodeFeedbackFrame(k, v, static_cast<std::uint8_t>(sa), DefaultFeedbackPriority(k));
    };
    const auto tol = [&](FeedbackFrame k, const char* s) { return Resolution(k, s) / 2 + 1e-9; };
    const CanFrame angles = frame(FeedbackFrame::kAngles);
    const CanFrame hoist = frame(FeedbackFrame::kHoist);
    const CanFrame load = frame(FeedbackFrame::kLoad);
    const CanFrame status = frame(FeedbackFrame::kStatus);

    // The slew angle is wrapped to [-180, 180): compare on the circle.
    const double slew_deg = Physical(angles, "FbSlewAngle");
    EXPECT_GE(slew_deg, -180.0);
    EXPECT_LT(slew_deg, 180.0);
    EXPECT_NEAR(std::remainder(slew_deg - v.slew_rad / kDeg, 360.0), 0.0,
                tol(FeedbackFrame::kAngles, "FbSlewAngle"));
    EXPECT_NEAR(Physical(angles, "FbSlewRate"), v.slew_rate_radps / kDeg,
                tol(FeedbackFrame::kAngles, "FbSlewRate"));
    EXPECT_NEAR(Physical(angles, "FbBoomAngle"), v.luff_rad / kDeg,
                tol(FeedbackFrame::kAngles, "FbBoomAngle"));
    EXPECT_NEAR(Physical(angles, "FbBoomRate"), v.luff_rate_radps / kDeg,
                tol(FeedbackFrame::kAngles, "FbBoomRate"));
    EXPECT_NEAR(Physical(hoist, "FbPaidOut"), v.paid_out_m,
                tol(FeedbackFrame::kHoist, "FbPaidOut"));
    EXPECT_NEAR(Physical(hoist, "FbHookHeight"), v.hook_height_m,
                tol(FeedbackFrame::kHoist, "FbHookHeight"));
    EXPECT_NEAR(Physical(hoist, "FbPaidOutRate"), v.paid_out_rate_mps,
                tol(FeedbackFrame::kHoist, "FbPaidOutRate"));
    EXPECT_NEAR(Physical(load, "FbWireTension"), v.tension_N * 1e-3,
                tol(FeedbackFrame::kLoad, "FbWireTension"));
    EXPECT_NEAR(Physical(load, "FbMaxTension"), v.max_tension_N * 1e-3,
                tol(FeedbackFrame::kLoad, "FbMaxTension"));
    EXPECT_NEAR(Physical(load, "FbDaf"), v.daf, tol(FeedbackFrame::kLoad, "FbDaf"));
    // Milliseconds, truncated.
    EXPECT_EQ(Raw(status, "FbSimTime"), v.sim_time_ns / 1'000'000);
    EXPECT_EQ(Raw(status, "FbCraneIndex"), v.crane_index);
    if (HasFailure()) break;
  }
}

TEST_F(FeedbackFramesTest, AlarmStatusesAndReservedBits) {
  for (int bits = 0; bits < 1024; ++bits) {
    CraneFeedback v;
    v.alarms.joystick_lost = static_cast<std::uint8_t>(bits & 3);
    v.alarms.neutral_hold = static_cast<std::uint8_t>((bits >> 2) & 3);
    v.alarms.slack_wire = static_cast<std::uint8_t>((bits >> 4) & 3);
    v.alarms.emergency_stop = static_cast<std::uint8_t>((bits >> 6) & 3);
    v.alarms.overload = static_cast<std::uint8_t>((bits >> 8) & 3);
    const CanFrame f = EncodeFeedbackFrame(FeedbackFrame::kStatus, v, 0x80, 6);
    ASSERT_EQ(Raw(f, "FbJoystickLost"), v.alarms.joystick_lost);
    ASSERT_EQ(Raw(f, "FbNeutralHold"), v.alarms.neutral_hold);
    ASSERT_EQ(Raw(f, "FbSlackWire"), v.alarms.slack_wire);
    ASSERT_EQ(Raw(f, "FbEmergencyStop"), v.alarms.emergency_stop);
    ASSERT_EQ(Raw(f, "FbOverload"), v.alarms.overload);
    ASSERT_EQ(ExtractBits(f.data, 10, 6, true), 0x3FU);  // reserved: 1
    ASSERT_EQ(f.data[3], 0xFF);
  }
}

TEST_F(FeedbackFramesTest, NotAvailableAndClamping) {
  CraneFeedback v;
  v.slew_rad = std::nan("");
  v.slew_rate_radps = 1e9;  // clamps to the largest valid raw value
  v.luff_rad = -1e9;        // clamps to the smallest valid raw value (not "not available")
  v.luff_rate_radps = -std::numeric_limits<double>::infinity();
  v.paid_out_m = -5.0;  // below the range: 0
  v.hook_height_m = std::nan("");
  v.tension_N = 1e15;
  v.daf = std::nan("");
  const CanFrame angles = EncodeFeedbackFrame(FeedbackFrame::kAngles, v, 0x80, 3);
  const CanFrame hoist = EncodeFeedbackFrame(FeedbackFrame::kHoist, v, 0x80, 3);
  const CanFrame load = EncodeFeedbackFrame(FeedbackFrame::kLoad, v, 0x80, 3);
  EXPECT_EQ(Raw(angles, "FbSlewAngle"), -32768);
  EXPECT_EQ(Raw(angles, "FbSlewRate"), 32767);
  EXPECT_EQ(Raw(angles, "FbBoomAngle"), -32767);
  EXPECT_EQ(Raw(angles, "FbBoomRate"), -32767);
  EXPECT_EQ(Raw(hoist, "FbPaidOut"), 0);
  EXPECT_EQ(Raw(hoist, "FbHookHeight"), -8388608);
  EXPECT_EQ(Raw(load, "FbWireTension"), 16777214);
  EXPECT_EQ(Raw(load, "FbDaf"), 65535);
  EXPECT_EQ(db_.FindMessage("FbLoad")->FindSignal("FbDaf")->values.at(65535), "NotAvailable");
}

TEST_F(FeedbackFramesTest, SlewAngleWraps) {
  CraneFeedback v;
  const auto slew = [&](double deg) {
    v.slew_rad = deg * kDeg;
    return Physical(EncodeFeedbackFrame(FeedbackFrame::kAngles, v, 0x80, 3), "FbSlewAngle");
  };
  EXPECT_NEAR(slew(190.0), -170.0, 1e-9);
  EXPECT_NEAR(slew(-190.0), 170.0, 1e-9);
  EXPECT_NEAR(slew(180.0), -180.0, 1e-9);
  EXPECT_NEAR(slew(179.996), -180.0, 1e-9);  // rounds to the grid point 180.00 = -180.00
  EXPECT_NEAR(slew(179.994), 179.99, 1e-9);
  EXPECT_NEAR(slew(-180.0), -180.0, 1e-9);
  EXPECT_NEAR(slew(725.5), 5.5, 1e-9);
  EXPECT_NEAR(slew(-0.004), 0.0, 1e-9);
}

TEST(FeedbackFromOutputsTest, TakesCraneValuesAndAlarms) {
  CraneOutputs c;
  c.slew_rad = 0.1;
  c.slew_rate_radps = -0.01;
  c.luff_rad = 0.9;
  c.luff_rate_radps = 0.02;
  c.paid_out_m = 25.0;
  c.paid_out_rate_mps = -0.3;
  c.p_WA = Vec3(1.0, 2.0, 7.5);
  c.tension_N = 98000.0;
  c.max_tension_N = 120000.0;
  c.static_load_N = 98066.5;
  c.daf = 1.2237;
  c.slack = true;
  c.command.emergency_stop = true;
  FeedbackAlarms joystick;
  joystick.joystick_lost = kStatusOn;
  joystick.neutral_hold = kStatusOn;
  const CraneFeedback f = CraneFeedbackFromOutputs(c, 2, 123'456'789, joystick);
  EXPECT_EQ(f.slew_rad, 0.1);
  EXPECT_EQ(f.slew_rate_radps, -0.01);
  EXPECT_EQ(f.luff_rad, 0.9);
  EXPECT_EQ(f.luff_rate_radps, 0.02);
  EXPECT_EQ(f.paid_out_m, 25.0);
  EXPECT_EQ(f.paid_out_rate_mps, -0.3);
  EXPECT_EQ(f.hook_height_m, 7.5);
  EXPECT_EQ(f.tension_N, 98000.0);
  EXPECT_EQ(f.max_tension_N, 120000.0);
  EXPECT_EQ(f.daf, 1.2237);
  EXPECT_EQ(f.alarms.joystick_lost, kStatusOn);
  EXPECT_EQ(f.alarms.neutral_hold, kStatusOn);
  EXPECT_EQ(f.alarms.slack_wire, kStatusOn);
  EXPECT_EQ(f.alarms.emergency_stop, kStatusOn);
  EXPECT_EQ(f.alarms.overload, kStatusNotAvailable);
  EXPECT_EQ(f.crane_index, 2);
  EXPECT_EQ(f.sim_time_ns, 123'456'789);

  c.static_load_N = 0.0;  // nothing on the hook: no DAF
  c.slack = false;
  c.command.emergency_stop = false;
  const CraneFeedback g = CraneFeedbackFromOutputs(c, 0, 0, FeedbackAlarms{});
  EXPECT_TRUE(std::isnan(g.daf));
  EXPECT_EQ(g.alarms.slack_wire, kStatusOff);
  EXPECT_EQ(g.alarms.emergency_stop, kStatusOff);
  EXPECT_EQ(g.alarms.joystick_lost, kStatusNotAvailable);
}

}  // namespace
}  // namespace liftsim::io
