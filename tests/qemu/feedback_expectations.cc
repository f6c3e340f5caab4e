#include "feedback_expectations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "liftsim/io/j1939.h"

namespace liftsim::qemu_test {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::int64_t kMs = 1'000'000;

const char* const kFastMessages[] = {"FbAngles", "FbHoist", "FbLoad"};

double WrapDeg(double deg) {
  double w = std::remainder(deg, 360.0);
  if (w >= 180.0 - 0.005) w -= 360.0;
  return w;
}

const nlohmann::json* FeedbackSummary(const RunUnderTest& run) {
  if (!run.summary.is_object() || !run.summary.contains("can_feedback")) return nullptr;
  const nlohmann::json& a = run.summary["can_feedback"];
  if (!a.is_array() || a.empty()) return nullptr;
  return &a[0];
}

}  // namespace

void ExpectFramesWellFormed(const RunUnderTest& run) {
  const DecodedCapture& c = run.capture;
  EXPECT_EQ(c.error, "");
  ASSERT_FALSE(c.feedback.empty()) << "no feedback frames in the capture";
  EXPECT_FALSE(c.joystick.empty()) << "no joystick frames";
  for (const char* m : {"FbAngles", "FbHoist", "FbLoad", "FbStatus"}) {
    EXPECT_FALSE(FrameTimes(c, m).empty()) << "no " << m << " frames";
  }
  int bad = 0;
  for (const FeedbackFrameValues& v : c.feedback) {
    const int expected_priority = v.message == "FbStatus" ? 6 : 3;
    if (v.dlc != 8 || io::J1939Priority(v.id) != expected_priority) {
      if (++bad <= 5) ADD_FAILURE() << v.message << " with DLC " << int{v.dlc} << ", id " << v.id;
    }
    // Statuses that this scenario never raises, and the placeholder.
    if (v.message == "FbStatus") {
      if (v.raw.at("FbSlackWire") != 0 || v.raw.at("FbEmergencyStop") != 0 ||
          v.raw.at("FbOverload") != 3 || v.raw.at("FbCraneIndex") != 0) {
        if (++bad <= 5) {
          ADD_FAILURE() << "status at sim time " << v.raw.at("FbSimTime") << " ms: slack "
                        << v.raw.at("FbSlackWire") << ", e-stop " << v.raw.at("FbEmergencyStop")
                        << ", overload " << v.raw.at("FbOverload") << ", crane "
                        << v.raw.at("FbCraneIndex");
        }
      }
    }
  }
  EXPECT_EQ(bad, 0) << "frames with a wrong DLC, priority or status";
}

void ExpectConfiguredRates(const RunUnderTest& run) {
  const DecodedCapture& c = run.capture;
  // Simulation time: each frame's is k * its cycle time (FeedbackFrameValues::sim_time_ns). The
  // status frames carry theirs (FbSimTime): the same, and the batch that each one closes holds
  // one frame of each 50 Hz message of that same time. So no slot was skipped, no sample lost.
  const std::vector<FeedbackBatch> batches = Batches(c);
  ASSERT_GE(batches.size(), 20u) << "too few status frames";
  int wrong = 0;
  for (const FeedbackBatch& b : batches) {
    for (const auto& [name, frame] : b.frames) {
      if (frame->sim_time_ns != b.sim_time_ms * kMs && ++wrong <= 5) {
        ADD_FAILURE() << name << " frame of simulation time " << frame->sim_time_ns * 1e-6
                      << " ms in the batch of status " << b.sim_time_ms << " ms";
      }
    }
    if (b.frames.size() != 4 && &b != &batches.front() && ++wrong <= 5) {
      ADD_FAILURE() << "the batch of status " << b.sim_time_ms << " ms has " << b.frames.size()
                    << " frames";
    }
  }
  EXPECT_EQ(wrong, 0);
  const std::size_t n_status = FrameTimes(c, "FbStatus").size();
  for (const char* m : kFastMessages) {
    const std::size_t n = FrameTimes(c, m).size();
    EXPECT_GE(n, 5 * (n_status - 1) + 1) << m;
    EXPECT_LE(n, 5 * n_status + 4) << m;
  }

  if (!run.wall_clock) {
    // A candump:FILE transmitter stamps the frames with their simulation time: exact.
    for (const FeedbackFrameValues& v : c.feedback) {
      ASSERT_EQ(v.time_ns, v.sim_time_ns) << v.message;
    }
    return;
  }
  // Wall clock (candump's receive stamps). The loop's real-time factor over the capture: when the
  // guest keeps real time (factor 1) the frames must come at their rates on the wall clock too.
  // An emulated guest on a busy host may fall behind (the executive skips ticks); then the
  // simulation-time checks above are what holds, and the factor is reported.
  const std::vector<std::int64_t> status_wall = FrameTimes(c, "FbStatus");
  const std::vector<std::int64_t> status_sim = FrameSimTimes(c, "FbStatus");
  const double rtf = static_cast<double>(status_sim.back() - status_sim.front()) /
                     static_cast<double>(status_wall.back() - status_wall.front());
  std::printf("rates: real-time factor of the loop over the capture: %.3f\n", rtf);
  EXPECT_GE(rtf, 0.5) << "the loop ran at less than half of real time";
  const bool real_time = rtf >= 0.95;
  for (const char* m : {"FbAngles", "FbHoist", "FbLoad", "FbStatus"}) {
    const double period_ms = std::string(m) == "FbStatus" ? 100.0 : 20.0;
    const IntervalStats s = Intervals(FrameTimes(c, m), period_ms);
    std::printf(
        "rates: %-8s %4zu intervals, median %6.2f ms, mean rate %5.2f Hz, %5.1f %% within "
        "+-50 %% of %.0f ms\n",
        m, s.intervals, s.median_ms, s.mean_rate_hz, 100.0 * s.within_half_period, period_ms);
    if (!real_time) continue;
    EXPECT_NEAR(s.median_ms, period_ms, run.rate_tolerance * period_ms) << m;
    EXPECT_NEAR(s.mean_rate_hz, 1000.0 / period_ms, run.rate_tolerance * 1000.0 / period_ms) << m;
    EXPECT_GE(s.within_half_period, 0.9) << m;
  }
  if (!real_time) {
    std::printf(
        "rates: NOTE: the emulated guest did not keep real time (factor %.2f): wall-clock "
        "rates not checked, simulation-time rates checked exactly\n",
        rtf);
  }
}

void ExpectCountersMatchCapture(const RunUnderTest& run) {
  const nlohmann::json* fb = FeedbackSummary(run);
  ASSERT_NE(fb, nullptr) << "no can_feedback in the summary:\n" << run.summary.dump(2);
  EXPECT_EQ((*fb)["frames_dropped"].get<std::uint64_t>(), 0u);
  // Realtime: a full ring would have dropped samples (fast mode retries, see dropped_snapshots).
  if (run.wall_clock) {
    EXPECT_EQ((*fb)["ring_full"].get<std::uint64_t>(), 0u);
  }
  EXPECT_EQ((*fb)["send_errors"].get<std::uint64_t>(), 0u);
  EXPECT_EQ((*fb)["source_address"].get<int>(), 0x80);
  // Everything liftsim sent is on the bus (candump saw it), nothing more.
  EXPECT_EQ((*fb)["frames_sent"].get<std::uint64_t>(), run.capture.feedback.size());
  for (const char* m : {"FbAngles", "FbHoist", "FbLoad", "FbStatus"}) {
    EXPECT_EQ((*fb)["frames"][m]["encoded"].get<std::uint64_t>(), FrameTimes(run.capture, m).size())
        << m;
  }
  EXPECT_EQ(run.summary["dropped_snapshots"].get<std::int64_t>(), 0);
}

void ExpectValuesMatchTheCraneState(const RunUnderTest& run) {
  ASSERT_EQ(run.csv.error, "");
  const int slew = run.csv.Column("main.slew_rad");
  const int luff = run.csv.Column("main.luff_rad");
  const int paid = run.csv.Column("main.paid_out_m");
  const int tension = run.csv.Column("main.tension_N");
  ASSERT_TRUE(slew >= 0 && luff >= 0 && paid >= 0 && tension >= 0) << "CSV columns missing";
  const std::vector<FeedbackBatch> batches = Batches(run.capture);
  int compared = 0;
  int mismatched = 0;
  for (const FeedbackBatch& b : batches) {
    if (b.frames.size() != 4) continue;  // a batch cut by the start or end of the capture
    const std::int64_t step = std::llround(static_cast<double>(b.sim_time_ms) * 1e-3 / run.dt_s);
    const auto row = run.csv.rows.find(step);
    if (row == run.csv.rows.end()) continue;
    const std::vector<double>& r = row->second;
    const auto& angles = b.frames.at("FbAngles")->physical;
    const auto& hoist = b.frames.at("FbHoist")->physical;
    const auto& load = b.frames.at("FbLoad")->physical;
    const auto far = [&](double got, double want, double resolution, const char* what) {
      if (std::abs(got - want) <= resolution / 2 + 1e-9) return;
      ++mismatched;
      ADD_FAILURE() << what << " at step " << step << ": frame " << got << ", state " << want;
    };
    const double slew_deg = WrapDeg(r[static_cast<std::size_t>(slew)] * kRadToDeg);
    far(std::remainder(angles.at("FbSlewAngle") - slew_deg, 360.0), 0.0, 0.01, "slew angle");
    far(angles.at("FbBoomAngle"), r[static_cast<std::size_t>(luff)] * kRadToDeg, 0.01,
        "boom angle");
    far(hoist.at("FbPaidOut"), r[static_cast<std::size_t>(paid)], 0.001, "paid-out length");
    far(load.at("FbWireTension"), r[static_cast<std::size_t>(tension)] * 1e-3, 0.01, "tension");
    ++compared;
    if (mismatched > 10) break;
  }
  std::printf("values: %d feedback samples compared with the CSV state, %d mismatched\n", compared,
              mismatched);
  EXPECT_GE(compared, static_cast<int>(batches.size()) - 2);
  EXPECT_GT(compared, 0);
}

void ExpectCommandedDirections(const RunUnderTest& run) {
  const DecodedCapture& c = run.capture;
  // All in simulation time: phases from the joystick frames' capture times mapped onto it.
  const std::vector<Phase> phases = JoystickPhases(JoystickInSimTime(c));
  const std::vector<Point> slew = Series(c, "FbAngles", "FbSlewAngle");
  const std::vector<Point> slew_rate = Series(c, "FbAngles", "FbSlewRate");
  const std::vector<Point> boom = Series(c, "FbAngles", "FbBoomAngle");
  const std::vector<Point> paid = Series(c, "FbHoist", "FbPaidOut");
  const std::vector<Point> paid_rate = Series(c, "FbHoist", "FbPaidOutRate");
  const std::vector<Point> hook = Series(c, "FbHoist", "FbHookHeight");
  int seen_slew = 0;
  int seen_up = 0;
  int seen_lower = 0;
  for (const Phase& p : phases) {
    const double duration_s = static_cast<double>(p.end_ns - p.begin_ns) * 1e-9;
    // The commanded axis: its whole phase. The others: after 500 ms (the previous motion has
    // ramped down), they must stay put.
    const std::int64_t settled = p.begin_ns + 500 * kMs;
    const auto delta = [&](const std::vector<Point>& s, std::int64_t from) {
      return ValueAt(s, p.end_ns) - ValueAt(s, from);
    };
    const double d_slew = delta(slew, p.begin_ns);
    const double d_boom = delta(boom, p.begin_ns);
    const double d_paid = delta(paid, p.begin_ns);
    const double d_hook = delta(hook, p.begin_ns);
    const double still_slew = delta(slew, settled);
    const double still_boom = delta(boom, settled);
    const double still_paid = delta(paid, settled);
    const double mid = static_cast<double>(p.begin_ns + p.end_ns) / 2;
    std::printf(
        "phase %-14s %5.2f s (%3d joystick frames): slew %+7.3f deg, boom %+7.3f deg, "
        "paid out %+7.3f m, hook %+7.3f m\n",
        CommandName(p.command), duration_s, p.frames, d_slew, d_boom, d_paid, d_hook);
    // Phases before the first feedback frame (liftsim not up yet) or too short to judge.
    if (p.end_ns - p.begin_ns < 500 * kMs || std::isnan(d_slew) || std::isnan(d_paid)) continue;
    SCOPED_TRACE(std::string("phase ") + CommandName(p.command));
    switch (p.command) {
      case Command::kSlewRight:
        // Stick right: clockwise seen from above, the slew angle decreases.
        ++seen_slew;
        EXPECT_LT(d_slew, -0.3 * run.slew_speed_degps * duration_s);
        EXPECT_LT(ValueAt(slew_rate, static_cast<std::int64_t>(mid)), -0.5 * run.slew_speed_degps);
        EXPECT_NEAR(still_boom, 0.0, 0.02);
        EXPECT_NEAR(still_paid, 0.0, 0.002);
        break;
      case Command::kBoomUp:
        ++seen_up;
        EXPECT_GT(d_boom, 0.3 * run.luff_speed_degps * duration_s);
        EXPECT_GT(d_hook, 0.0);  // the tip rises, so does the hook
        EXPECT_NEAR(still_slew, 0.0, 0.02);
        EXPECT_NEAR(still_paid, 0.0, 0.002);
        break;
      case Command::kLower:
        ++seen_lower;
        EXPECT_GT(d_paid, 0.3 * run.hoist_speed_mps * duration_s);
        EXPECT_GT(ValueAt(paid_rate, static_cast<std::int64_t>(mid)), 0.5 * run.hoist_speed_mps);
        EXPECT_LT(d_hook, 0.0);
        EXPECT_NEAR(still_slew, 0.0, 0.02);
        EXPECT_NEAR(still_boom, 0.0, 0.02);
        break;
      case Command::kNeutral:
        EXPECT_NEAR(still_slew, 0.0, 0.02);
        EXPECT_NEAR(still_boom, 0.0, 0.02);
        EXPECT_NEAR(still_paid, 0.0, 0.002);
        break;
      case Command::kOther:
        ADD_FAILURE() << "unexpected joystick command";
        break;
    }
  }
  EXPECT_EQ(seen_slew, 2) << "expected two slew-right phases";
  EXPECT_EQ(seen_up, 1) << "expected one boom-up phase";
  EXPECT_EQ(seen_lower, 1) << "expected one lower-the-hook phase";
}

void ExpectWatchdogAlarmAndStop(const RunUnderTest& run) {
  const DecodedCapture& c = run.capture;
  ASSERT_FALSE(c.joystick.empty());
  const std::vector<io::TimedCanFrame> joystick = JoystickInSimTime(c);  // simulation time
  const std::int64_t first = joystick.front().time_ns;
  const std::int64_t last = joystick.back().time_ns;
  int live_ok = 0;
  int live_bad = 0;
  int lost_ok = 0;
  int lost_bad = 0;
  for (const FeedbackFrameValues& v : c.feedback) {
    if (v.message != "FbStatus") continue;
    const std::int64_t lost = v.raw.at("FbJoystickLost");
    const std::int64_t hold = v.raw.at("FbNeutralHold");
    // While frames arrive (every 20 ms, from the first on): no alarm. From 200 ms after the last
    // frame (plus a margin for mapping capture times onto simulation time): joystick lost,
    // commands held at neutral.
    if (v.sim_time_ns > first + 100 * kMs && v.sim_time_ns < last) {
      (lost == 0 && hold == 0 ? live_ok : live_bad)++;
    } else if (v.sim_time_ns > last + 300 * kMs) {
      (lost == 1 && hold == 1 ? lost_ok : lost_bad)++;
    }
  }
  EXPECT_GT(live_ok, 10);
  EXPECT_EQ(live_bad, 0) << "alarm on while the joystick was live";
  EXPECT_GT(lost_ok, 0) << "no status frame after the joystick went silent";
  EXPECT_EQ(lost_bad, 0) << "no alarm after the joystick went silent";
  // The last phase slews right until the frames stop: the watchdog brings the slew to a halt.
  const std::vector<Point> rate = Series(c, "FbAngles", "FbSlewRate");
  const std::vector<Point> slew = Series(c, "FbAngles", "FbSlewAngle");
  EXPECT_LT(ValueAt(rate, last), -1.0) << "slewing when the frames stopped";
  const std::int64_t stopped = last + 700 * kMs;  // trip at 200 ms, then a 0.3 s ramp down
  if (!slew.empty() && slew.back().time_ns > stopped + 200 * kMs) {
    EXPECT_EQ(ValueAt(rate, stopped), 0.0);
    EXPECT_NEAR(slew.back().value - ValueAt(slew, stopped), 0.0, 1e-9);
  } else {
    ADD_FAILURE() << "the capture ends too soon after the joystick went silent";
  }
}

}  // namespace liftsim::qemu_test
