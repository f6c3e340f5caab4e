#include "liftsim/io/can_command_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "liftsim/io/bjm.h"
#include "liftsim/io/candump_log.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/joystick/ejm.h"
#include "liftsim/rt_core/step.h"
#include "test_models.h"  // rt_core/test

namespace liftsim::io {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kDtNs = 1 * kMs;  // 1 kHz loop

// A BJM frame; buttons: (number, 2-bit status) pairs, the others off.
TimedCanFrame Bjm(std::uint32_t pgn, double x, double y, std::int64_t time_ns,
                  std::uint8_t source = 0x33,
                  std::initializer_list<std::pair<int, std::uint8_t>> buttons = {}) {
  BjmFields f = BjmFieldsFromAxes(x, y);
  for (const auto& [n, status] : buttons)
    f.buttons[static_cast<std::size_t>(n - 1)] = status;
  return TimedCanFrame{EncodeBjmFrame(pgn, source, f), time_ns};
}

CanCommandInputConfig Config() {
  CanCommandInputConfig config;
  config.step_period_ns = kDtNs;
  return config;
}

// Runs steps [first, last] and returns the crane-0 commands.
std::vector<CraneCommand> RunSteps(CanCommandInput* input, std::int64_t first, std::int64_t last,
                                   Inputs* inputs) {
  std::vector<CraneCommand> out;
  for (std::int64_t step = first; step <= last; ++step) {
    input->Poll(step, static_cast<double>(step) * 1e-3, inputs);
    out.push_back(inputs->cranes[0]);
  }
  return out;
}

const double kFullRightSlew = -1.0;  // stick right: negative slew

TEST(CanCommandInputTest, LogDrivesSlewAndGoesNeutral200MsAfterTheLastFrame) {
  // A neutral frame at log time 100 s, then the reference example frame (X 50 % right) every
  // 20 ms from 100.001 s to 100.101 s.
  std::string text = "(0000000100.000000) vcan0 0CFDD633#01000100FF000000\n";
  for (int i = 0; i <= 5; ++i) {
    char line[96];
    std::snprintf(line, sizeof line, "(0000000100.%06d) vcan0 0CFDD633#107D0100FF400000\n",
                  1000 + i * 20000);
    text += line;
  }
  const CandumpLog log = ParseCandumpText(text, "joystick.log");
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(log.frames.size(), 7u);
  LogFrameSource source(log.frames);
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const std::vector<CraneCommand> commands = RunSteps(&input, 0, 400, &inputs);

  const double expected_slew = -(0.5 - 0.02) / (1 - 0.02);  // stick right: negative slew
  EXPECT_EQ(commands[0].slew, 0.0);
  // The last frame (log offset 101 ms) is consumed at step 101; live until step 300.
  for (std::int64_t step = 1; step <= 300; ++step) {
    ASSERT_DOUBLE_EQ(commands[static_cast<std::size_t>(step)].slew, expected_slew) << step;
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].luff, 0.0) << step;   // Y neutral
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].hoist, 0.0) << step;  // BJM2 never seen
  }
  for (std::int64_t step = 301; step <= 400; ++step) {
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].slew, 0.0) << step;
  }
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.frames_consumed, 7u);
  EXPECT_EQ(c.frames_decoded, 7u);
  EXPECT_EQ(c.frames_ignored, 0u);
  EXPECT_EQ(c.watchdog_trips, 1u);
  EXPECT_TRUE(c.watchdog_tripped);
  EXPECT_TRUE(c.neutral_hold);
}

TEST(CanCommandInputTest, FramesAreConsumedAtTheFirstStepAtOrAfterTheirLogTime) {
  // Neutral at offset 0, stick right at 1 ms, stick left at 10.5 ms: due at step 11.
  const std::int64_t t0 = 5'000 * kMs;
  LogFrameSource source({Bjm(kPgnBjm1, 0.0, 0.0, t0), Bjm(kPgnBjm1, 1.0, 0.0, t0 + kMs),
                         Bjm(kPgnBjm1, -1.0, 0.0, t0 + 10'500'000)});
  ConsumedCanRing consumed;
  CanCommandInput input(&source, Config(), &consumed);
  Inputs inputs;
  const std::vector<CraneCommand> commands = RunSteps(&input, 0, 20, &inputs);
  EXPECT_EQ(commands[10].slew, kFullRightSlew);
  EXPECT_EQ(commands[11].slew, 1.0);
  ConsumedCanFrame f;
  ASSERT_TRUE(consumed.TryPop(&f));
  EXPECT_EQ(f.step, 0);
  EXPECT_EQ(f.frame.time_ns, t0);  // the log's stamp is kept for the recorder
  ASSERT_TRUE(consumed.TryPop(&f));
  EXPECT_EQ(f.step, 1);
  ASSERT_TRUE(consumed.TryPop(&f));
  EXPECT_EQ(f.step, 11);
  EXPECT_FALSE(consumed.TryPop(&f));
}

TEST(CanCommandInputTest, TimeFromTimeSecondsGivesTheSameSteps) {
  const std::vector<TimedCanFrame> frames{Bjm(kPgnBjm1, 0.0, 0.0, 0), Bjm(kPgnBjm1, 1.0, 0.0, kMs),
                                          Bjm(kPgnBjm1, -1.0, 0.0, 10'500'000)};
  LogFrameSource a(frames);
  LogFrameSource b(frames);
  CanCommandInputConfig from_time = Config();
  from_time.step_period_ns = 0;  // llround(time_s * 1e9)
  CanCommandInput by_step(&a, Config());
  CanCommandInput by_time(&b, from_time);
  EXPECT_EQ(by_time.StepTimeNs(11, 11 * 1e-3), 11 * kMs);
  EXPECT_EQ(by_step.StepTimeNs(11, 99.0), 11 * kMs);  // time_s is not used
  Inputs ia;
  Inputs ib;
  const auto ca = RunSteps(&by_step, 0, 300, &ia);
  const auto cb = RunSteps(&by_time, 0, 300, &ib);
  EXPECT_EQ(ca[5].slew, kFullRightSlew);
  for (std::size_t i = 0; i < ca.size(); ++i)
    EXPECT_EQ(ca[i].slew, cb[i].slew) << i;
}

TEST(CanCommandInputTest, DefaultMappingDrivesAllThreeAxes) {
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0), Bjm(kPgnBjm2, 0, 0, 0),
                         Bjm(kPgnBjm1, 1.0, 0.51, kMs), Bjm(kPgnBjm2, 0.9, -1.0, kMs)});
  CanCommandInput input(&source, Config());
  EXPECT_EQ(input.message_count(), 2);  // BJM1 and BJM2, any source address
  Inputs inputs;
  inputs.cranes[0].emergency_stop = true;  // set by someone else: left alone (e-stop unbound)
  inputs.cranes[0].jib = 0.25;             // jib unbound: left alone
  inputs.cranes[0].travel = -0.5;          // travel and trolley unbound: left alone
  inputs.cranes[0].trolley = 0.75;
  RunSteps(&input, 0, 1, &inputs);
  EXPECT_EQ(inputs.cranes[0].slew, -1.0);         // stick right: slew negative
  EXPECT_DOUBLE_EQ(inputs.cranes[0].luff, -0.5);  // stick forward: boom down
  EXPECT_EQ(inputs.cranes[0].hoist, 1.0);         // BJM2 stick back: hoist up
  EXPECT_TRUE(inputs.cranes[0].emergency_stop);
  EXPECT_EQ(inputs.cranes[0].jib, 0.25);
  EXPECT_EQ(inputs.cranes[0].travel, -0.5);
  EXPECT_EQ(inputs.cranes[0].trolley, 0.75);
  EXPECT_EQ(input.counters().frames_decoded, 4u);
}

TEST(CanCommandInputTest, GantryMappingDrivesTravelAndTrolley) {
  // A goliath crane's console: BJM1 X (stick right) drives the portal along +x of its rails,
  // BJM1 Y (stick forward) the trolley towards -y; BJM2 Y the hoist as by default; no slew, luff.
  CanCommandInputConfig config = Config();
  config.mapping.slew = {};
  config.mapping.luff = {};
  config.mapping.travel = J1939Axis(kPgnBjm1, JoystickAxis::kX, 1.0);
  config.mapping.trolley = J1939Axis(kPgnBjm1, JoystickAxis::kY, -1.0);
  ASSERT_EQ(CheckJoystickMapping(config.mapping), "");
  LogFrameSource source({Bjm(kPgnBjm1, 0.51, 1.0, 0), Bjm(kPgnBjm2, 0, 0, 0),  // deflected
                         Bjm(kPgnBjm1, 0, 0, 10 * kMs),                        // neutral
                         Bjm(kPgnBjm1, 0.51, 1.0, 20 * kMs), Bjm(kPgnBjm2, 0, -1.0, 20 * kMs)});
  CanCommandInput input(&source, config);
  EXPECT_EQ(input.message_count(), 2);
  Inputs inputs;
  inputs.cranes[0].jib = 0.25;  // jib unbound: left alone
  const auto c = RunSteps(&input, 0, 30, &inputs);
  // Deflected at start-up: held at 0 until seen at neutral.
  EXPECT_EQ(c[5].travel, 0.0);
  EXPECT_EQ(c[5].trolley, 0.0);
  EXPECT_DOUBLE_EQ(c[25].travel, 0.5);
  EXPECT_EQ(c[25].trolley, -1.0);
  EXPECT_EQ(c[25].hoist, 1.0);
  EXPECT_EQ(c[25].slew, 0.0);  // unbound: written as 0
  EXPECT_EQ(c[25].luff, 0.0);
  EXPECT_EQ(c[25].jib, 0.25);
}

TEST(CanCommandInputTest, EveryFunctionOnItsOwnMessageFits) {
  // Six axes and five buttons, each from its own joystick: eleven messages.
  CanCommandInputConfig config = Config();
  JoystickMapping& m = config.mapping;
  AxisBinding* axes[] = {&m.slew, &m.luff, &m.hoist, &m.jib, &m.travel, &m.trolley};
  for (int i = 0; i < 6; ++i)
    *axes[i] = J1939Axis(kPgnBjm1, JoystickAxis::kX, 1.0, 0x40 + i);
  ButtonBinding* buttons[] = {&m.emergency_stop, &m.deadman, &m.ahc_toggle,
                              &m.constant_tension_toggle, &m.mops_toggle};
  for (int i = 0; i < 5; ++i)
    *buttons[i] = BjmButton(kPgnBjm2, 1, 0x50 + i);
  ASSERT_EQ(CheckJoystickMapping(m), "");
  std::vector<TimedCanFrame> frames;  // each at neutral, then each deflected
  for (int i = 0; i < 6; ++i)
    frames.push_back(Bjm(kPgnBjm1, 0, 0, 0, static_cast<std::uint8_t>(0x40 + i)));
  for (int i = 0; i < 6; ++i) {
    frames.push_back(
        Bjm(kPgnBjm1, 0.02 + 0.98 * 0.1 * (i + 1), 0, kMs, static_cast<std::uint8_t>(0x40 + i)));
  }
  LogFrameSource source(frames);
  CanCommandInput input(&source, config);
  EXPECT_EQ(input.message_count(), 11);
  Inputs inputs;
  RunSteps(&input, 0, 2, &inputs);
  const CraneCommand& c = inputs.cranes[0];
  EXPECT_NEAR(c.slew, 0.1, 1e-9);
  EXPECT_NEAR(c.luff, 0.2, 1e-9);
  EXPECT_NEAR(c.hoist, 0.3, 1e-9);
  EXPECT_NEAR(c.jib, 0.4, 1e-9);
  EXPECT_NEAR(c.travel, 0.5, 1e-9);
  EXPECT_NEAR(c.trolley, 0.6, 1e-9);
}

TEST(CanCommandInputTest, SilentBjm2AfterItWasSeenNeutralisesEverything) {
  std::vector<TimedCanFrame> frames;
  frames.push_back(Bjm(kPgnBjm2, 0.0, 0.0, 0));  // BJM2 twice, then never again
  frames.push_back(Bjm(kPgnBjm2, 0.0, 1.0, kMs));
  frames.push_back(Bjm(kPgnBjm1, 0.0, 0.0, 0));
  for (std::int64_t t = 20 * kMs; t <= 1000 * kMs; t += 20 * kMs)
    frames.push_back(Bjm(kPgnBjm1, 1.0, 0, t));
  LogFrameSource source(frames);
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 400, &inputs);
  EXPECT_EQ(commands[200].hoist, -1.0);
  EXPECT_EQ(commands[200].slew, -1.0);
  EXPECT_EQ(commands[201].hoist, 0.0);  // 200 ms after BJM2's last frame at step 1
  EXPECT_EQ(commands[201].slew, 0.0);   // BJM1 is still arriving, but the alarm stops all axes
  EXPECT_EQ(commands[400].slew, 0.0);
  EXPECT_TRUE(input.counters().watchdog_tripped);
  EXPECT_EQ(input.counters().watchdog_trips, 1u);
}

// Watchdog trip, then the frames return with the stick still deflected: no motion until the
// stick has been seen at neutral.
TEST(CanCommandInputTest, AfterAWatchdogTripMotionResumesOnlyAfterNeutral) {
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0), Bjm(kPgnBjm1, 1.0, 0, kMs),
                         Bjm(kPgnBjm1, 1.0, 0, 500 * kMs), Bjm(kPgnBjm1, 1.0, 0, 520 * kMs),
                         Bjm(kPgnBjm1, 0.01, 0, 540 * kMs),  // inside the deadband
                         Bjm(kPgnBjm1, 1.0, 0, 560 * kMs)});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 600, &inputs);
  EXPECT_EQ(commands[0].slew, 0.0);
  EXPECT_EQ(commands[200].slew, kFullRightSlew);
  EXPECT_EQ(commands[201].slew, 0.0);  // tripped 200 ms after the frame at step 1
  EXPECT_TRUE(input.counters().watchdog_trips == 1u);
  EXPECT_EQ(commands[500].slew, 0.0);  // live again, deflected: held
  EXPECT_EQ(commands[539].slew, 0.0);
  EXPECT_EQ(commands[540].slew, 0.0);  // at neutral: armed
  EXPECT_EQ(commands[559].slew, 0.0);
  EXPECT_EQ(commands[560].slew, kFullRightSlew);
  EXPECT_FALSE(input.counters().watchdog_tripped);
}

TEST(CanCommandInputTest, AStickDeflectedAtStartUpDoesNotDrive) {
  LogFrameSource source({Bjm(kPgnBjm1, 0.8, -0.6, 0), Bjm(kPgnBjm1, 0.8, 0.0, 50 * kMs),
                         Bjm(kPgnBjm1, 0.0, -0.6, 100 * kMs), Bjm(kPgnBjm1, 0.8, -0.6, 150 * kMs)});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 160, &inputs);
  EXPECT_EQ(commands[10].slew, 0.0);
  EXPECT_EQ(commands[10].luff, 0.0);
  EXPECT_EQ(commands[60].slew, 0.0);  // Y went to neutral, X still deflected
  EXPECT_EQ(commands[60].luff, 0.0);
  EXPECT_EQ(commands[110].slew, 0.0);  // X at neutral now; Y (armed at 50 ms) drives
  EXPECT_DOUBLE_EQ(commands[110].luff, (0.6 - 0.02) / 0.98);  // stick back: boom up
  EXPECT_DOUBLE_EQ(commands[155].slew, -(0.8 - 0.02) / 0.98);
  EXPECT_DOUBLE_EQ(commands[155].luff, (0.6 - 0.02) / 0.98);
  EXPECT_FALSE(input.counters().neutral_hold);
}

TEST(CanCommandInputTest, ErrorOrNotAvailableAxisStopsAndNeedsNeutral) {
  BjmFields error = BjmFieldsFromAxes(1.0, 0.5);
  error.x.position = kBjmPositionError;
  BjmFields not_available = BjmFieldsFromAxes(1.0, 0.5);
  not_available.x.position = kBjmPositionNotAvailable;
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0),
                         Bjm(kPgnBjm1, 1.0, 0.5, 10 * kMs),
                         {EncodeBjmFrame(kPgnBjm1, 0x33, error), 20 * kMs},
                         Bjm(kPgnBjm1, 1.0, 0.5, 30 * kMs),
                         Bjm(kPgnBjm1, 0.0, 0.5, 40 * kMs),
                         Bjm(kPgnBjm1, 1.0, 0.5, 50 * kMs),
                         {EncodeBjmFrame(kPgnBjm1, 0x33, not_available), 60 * kMs},
                         Bjm(kPgnBjm1, 1.0, 0.5, 70 * kMs)});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 80, &inputs);
  const double luff = -(0.5 - 0.02) / 0.98;
  EXPECT_EQ(commands[15].slew, kFullRightSlew);
  EXPECT_EQ(commands[25].slew, 0.0);          // 1022: no motion
  EXPECT_DOUBLE_EQ(commands[25].luff, luff);  // Y is not affected
  EXPECT_EQ(commands[35].slew, 0.0);          // valid again but not seen at neutral
  EXPECT_EQ(commands[45].slew, 0.0);          // neutral
  EXPECT_EQ(commands[55].slew, kFullRightSlew);
  EXPECT_EQ(commands[65].slew, 0.0);  // 1023
  EXPECT_EQ(commands[75].slew, 0.0);
  EXPECT_DOUBLE_EQ(commands[75].luff, luff);
  EXPECT_EQ(input.counters().watchdog_trips, 0u);
}

TEST(CanCommandInputTest, DeadmanRequired) {
  CanCommandInputConfig config = Config();
  config.mapping.deadman = BjmButton(kPgnBjm1, 2);
  config.mapping.deadman_required = true;
  ASSERT_EQ(CheckJoystickMapping(config.mapping), "");
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0),                                   // no deadman
                         Bjm(kPgnBjm1, 1.0, 0, 10 * kMs),                          // no deadman
                         Bjm(kPgnBjm1, 1.0, 0, 20 * kMs, 0x33, {{2, kStatusOn}}),  // deflected
                         Bjm(kPgnBjm1, 0.0, 0, 30 * kMs, 0x33, {{2, kStatusOn}}),
                         Bjm(kPgnBjm1, 1.0, 0, 40 * kMs, 0x33, {{2, kStatusOn}}),  // drives
                         Bjm(kPgnBjm1, 1.0, 0, 50 * kMs),                          // released
                         Bjm(kPgnBjm1, 1.0, 0, 60 * kMs, 0x33, {{2, kStatusOn}}),
                         Bjm(kPgnBjm1, 1.0, 0, 70 * kMs, 0x33, {{2, kStatusError}}),
                         Bjm(kPgnBjm1, 0.0, 0, 80 * kMs, 0x33, {{2, kStatusOn}}),
                         Bjm(kPgnBjm1, 1.0, 0, 90 * kMs, 0x33, {{2, kStatusOn}})});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 100, &inputs);
  EXPECT_EQ(commands[15].slew, 0.0);
  EXPECT_FALSE(commands[15].deadman);
  EXPECT_EQ(commands[25].slew, 0.0);  // deadman held, but the stick was not seen at neutral
  EXPECT_TRUE(commands[25].deadman);
  EXPECT_EQ(commands[45].slew, kFullRightSlew);
  EXPECT_EQ(commands[55].slew, 0.0);  // deadman released
  EXPECT_FALSE(commands[55].deadman);
  EXPECT_EQ(commands[65].slew, 0.0);  // held again, still deflected: needs neutral
  EXPECT_EQ(commands[75].slew, 0.0);  // deadman status "error" is not "held"
  EXPECT_EQ(commands[85].slew, 0.0);
  EXPECT_EQ(commands[95].slew, kFullRightSlew);
}

TEST(CanCommandInputTest, OptionalDeadmanOnlyReported) {
  CanCommandInputConfig config = Config();
  config.mapping.deadman = BjmButton(kPgnBjm1, 2);  // not required
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0), Bjm(kPgnBjm1, 1.0, 0, 10 * kMs)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 20, &inputs);
  EXPECT_EQ(commands[15].slew, kFullRightSlew);
  EXPECT_FALSE(commands[15].deadman);
}

TEST(CanCommandInputTest, EmergencyStopLatchesUntilReleasedAndNeutral) {
  CanCommandInputConfig config = Config();
  config.mapping.emergency_stop = BjmButton(kPgnBjm2, 1);
  const auto e = [](double y, std::int64_t t, std::uint8_t estop) {
    return Bjm(kPgnBjm2, 0.0, y, t, 0x33, {{1, estop}});
  };
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0), e(0, 0, kStatusOff),
                         Bjm(kPgnBjm1, 1.0, 0, 10 * kMs), e(1.0, 10 * kMs, kStatusOff),
                         e(1.0, 20 * kMs, kStatusOn),      // e-stop pressed
                         e(1.0, 30 * kMs, kStatusOff),     // released, hoist still deflected
                         e(0.0, 40 * kMs, kStatusOn),      // neutral, but pressed
                         Bjm(kPgnBjm1, 0.0, 0, 50 * kMs),  // both sticks neutral, e-stop off
                         e(0.0, 50 * kMs, kStatusOff), Bjm(kPgnBjm1, 1.0, 0, 60 * kMs),
                         e(1.0, 60 * kMs, kStatusOff)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  auto commands = RunSteps(&input, 0, 45, &inputs);
  EXPECT_TRUE(input.counters().emergency_stop_latched);
  EXPECT_TRUE(input.counters().neutral_hold);
  const auto rest = RunSteps(&input, 46, 70, &inputs);
  commands.insert(commands.end(), rest.begin(), rest.end());
  EXPECT_EQ(commands[15].slew, kFullRightSlew);
  EXPECT_EQ(commands[15].hoist, -1.0);
  EXPECT_FALSE(commands[15].emergency_stop);
  EXPECT_FALSE(commands[19].emergency_stop);
  EXPECT_TRUE(commands[20].emergency_stop);  // at the step that consumes the press
  EXPECT_EQ(commands[20].slew, 0.0);
  EXPECT_EQ(commands[20].hoist, 0.0);
  EXPECT_TRUE(commands[35].emergency_stop);  // released while deflected: still latched
  EXPECT_TRUE(commands[45].emergency_stop);
  EXPECT_EQ(commands[49].slew, 0.0);
  EXPECT_FALSE(commands[50].emergency_stop);  // released + every axis at neutral
  EXPECT_EQ(commands[65].slew, kFullRightSlew);
  EXPECT_EQ(commands[65].hoist, -1.0);
  EXPECT_EQ(input.counters().emergency_stops, 1u);
  EXPECT_FALSE(input.counters().emergency_stop_latched);
}

// The e-stop frame consumed at step k: rt_core's Step at step k sees emergency_stop and every
// drive speed of the crane is exactly 0 after it.
TEST(CanCommandInputTest, EmergencyStopStopsAllDrivesWithinOneStep) {
  Model model = testing::FixedCraneModel();
  ASSERT_EQ(FinalizeModel(&model), "");
  State state = MakeInitialState(model);
  Workspace ws = MakeWorkspace(model);
  Outputs out;
  CanCommandInputConfig config = Config();
  config.step_period_ns = std::llround(model.dt_s * 1e9);
  config.mapping.emergency_stop = BjmButton(kPgnBjm1, 1);
  std::vector<TimedCanFrame> frames{Bjm(kPgnBjm1, 0, 0, 0, 0x33, {{1, kStatusOff}}),
                                    Bjm(kPgnBjm2, 0, 0, 0)};
  const std::int64_t estop_step = 1500;
  const std::int64_t period = config.step_period_ns;
  for (std::int64_t k = 1; k < estop_step; k += 20) {
    // Slew right, boom up (stick back), hoist up (stick back): every drive moves.
    frames.push_back(Bjm(kPgnBjm1, 1.0, -1.0, k * period, 0x33, {{1, kStatusOff}}));
    frames.push_back(Bjm(kPgnBjm2, 0.0, -1.0, k * period));
  }
  frames.push_back(Bjm(kPgnBjm1, 1.0, -1.0, estop_step * period, 0x33, {{1, kStatusOn}}));
  LogFrameSource source(frames);
  CanCommandInput input(&source, config);
  Inputs inputs;
  for (std::int64_t step = 0; step <= estop_step; ++step) {
    inputs.step = step;
    input.Poll(step, static_cast<double>(step) * model.dt_s, &inputs);
    if (step < estop_step) {
      ASSERT_FALSE(inputs.cranes[0].emergency_stop) << step;
    } else {
      ASSERT_TRUE(inputs.cranes[0].emergency_stop);
      // Before the e-stop step every drive is moving.
      EXPECT_NE(state.cranes[0].slew.speed, 0.0);
      EXPECT_NE(state.cranes[0].luff.speed, 0.0);
      EXPECT_NE(state.cranes[0].rigging.winch.speed_mps, 0.0);
    }
    Step(model, inputs, &state, &out, &ws);
  }
  EXPECT_EQ(state.cranes[0].slew.speed, 0.0);
  EXPECT_EQ(state.cranes[0].luff.speed, 0.0);
  EXPECT_EQ(state.cranes[0].rigging.winch.speed_mps, 0.0);
  EXPECT_TRUE(out.cranes[0].command.emergency_stop);
  // And they stay stopped while it is latched.
  const double slew = state.cranes[0].slew.position;
  for (std::int64_t step = estop_step + 1; step <= estop_step + 100; ++step) {
    input.Poll(step, 0.0, &inputs);
    Step(model, inputs, &state, &out, &ws);
  }
  EXPECT_EQ(state.cranes[0].slew.position, slew);
  EXPECT_EQ(state.cranes[0].rigging.winch.speed_mps, 0.0);
}

TEST(CanCommandInputTest, TogglesFlipOnEachPress) {
  CanCommandInputConfig config = Config();
  config.mapping.ahc_toggle = BjmButton(kPgnBjm2, 3);
  config.mapping.constant_tension_toggle = BjmButton(kPgnBjm2, 4);
  const auto b = [](std::int64_t t, std::uint8_t ahc, std::uint8_t ct) {
    return Bjm(kPgnBjm2, 0, 0, t, 0x33, {{3, ahc}, {4, ct}});
  };
  LogFrameSource source({b(0, kStatusOn, kStatusOff),  // held at start-up: no toggle
                         b(10 * kMs, kStatusOff, kStatusOff), b(20 * kMs, kStatusOn, kStatusOff),
                         b(30 * kMs, kStatusOn, kStatusOn), b(40 * kMs, kStatusOff, kStatusOff),
                         b(50 * kMs, kStatusOn, kStatusOff),
                         // silence until 400 ms: a trip at 250 ms
                         b(400 * kMs, kStatusOff, kStatusOff), b(410 * kMs, kStatusOn, kStatusOff),
                         b(600 * kMs, kStatusOn, kStatusOff)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto c = RunSteps(&input, 0, 650, &inputs);
  EXPECT_FALSE(c[5].ahc_enabled);
  EXPECT_FALSE(c[15].ahc_enabled);
  EXPECT_TRUE(c[25].ahc_enabled);
  EXPECT_TRUE(c[35].ahc_enabled);  // held: no second toggle
  EXPECT_TRUE(c[35].constant_tension_enabled);
  EXPECT_TRUE(c[45].ahc_enabled);
  EXPECT_FALSE(c[55].ahc_enabled);
  EXPECT_FALSE(c[300].ahc_enabled);  // the mode is kept through a watchdog trip
  EXPECT_TRUE(c[300].constant_tension_enabled);
  EXPECT_TRUE(c[415].ahc_enabled);  // released at 400 ms after the trip, pressed at 410 ms
  // The frame at 600 ms (still held, watchdog still live): no toggle.
  EXPECT_TRUE(c[605].ahc_enabled);
  EXPECT_EQ(input.counters().watchdog_trips, 1u);
}

// The MOPS button toggles CraneCommand::mops_triggered on each press, like the mode switches;
// unbound, the command's flag is left alone.
TEST(CanCommandInputTest, MopsButtonTogglesTheTrigger) {
  CanCommandInputConfig config = Config();
  config.mapping.mops_toggle = BjmButton(kPgnBjm2, 5);
  const auto b = [](std::int64_t t, std::uint8_t mops) {
    return Bjm(kPgnBjm2, 0, 0, t, 0x33, {{5, mops}});
  };
  LogFrameSource source({b(0, kStatusOff), b(10 * kMs, kStatusOn), b(20 * kMs, kStatusOn),
                         b(30 * kMs, kStatusOff), b(40 * kMs, kStatusOn)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto c = RunSteps(&input, 0, 50, &inputs);
  EXPECT_FALSE(c[5].mops_triggered);
  EXPECT_TRUE(c[15].mops_triggered);
  EXPECT_TRUE(c[25].mops_triggered);  // held: no second toggle
  EXPECT_TRUE(c[35].mops_triggered);
  EXPECT_FALSE(c[45].mops_triggered);  // pressed again: off

  LogFrameSource unbound_source({b(0, kStatusOff), b(10 * kMs, kStatusOn)});
  CanCommandInput unbound(&unbound_source, Config());
  Inputs set;
  set.cranes[0].mops_triggered = true;  // e.g. from an instructor station
  const auto u = RunSteps(&unbound, 0, 20, &set);
  EXPECT_TRUE(u[15].mops_triggered);
}

TEST(CanCommandInputTest, CountsIgnoredBadLengthAndUnexpectedSourceFrames) {
  TimedCanFrame short_bjm1 = Bjm(kPgnBjm1, 0.0, 0, 10 * kMs);
  short_bjm1.frame.dlc = 7;
  CanFrame standard;
  standard.id = 0x6D6;
  standard.dlc = 8;
  TimedCanFrame remote = Bjm(kPgnBjm1, 0, 0, 0);
  remote.frame.remote = true;
  LogFrameSource source({Bjm(kPgnBjm1, 0.0, 0, 0), Bjm(kPgnBjm1, 1.0, 0, kMs),
                         Bjm(kPgnEjm1, 1.0, 0, 0),    // not used by the mapping
                         Bjm(kPgnBjm3, 1.0, 0, 0),    // not bound by default
                         TimedCanFrame{standard, 0},  // not J1939
                         remote, short_bjm1});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 250, &inputs);
  EXPECT_EQ(commands[9].slew, kFullRightSlew);
  EXPECT_EQ(commands[10].slew, kFullRightSlew);  // the short frame is ignored
  EXPECT_EQ(commands[201].slew, 0.0);            // it did not feed the watchdog either
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.frames_consumed, 7u);
  EXPECT_EQ(c.frames_decoded, 2u);
  EXPECT_EQ(c.frames_ignored, 4u);
  EXPECT_EQ(c.bad_length, 1u);
  EXPECT_EQ(c.unexpected_source, 0u);  // any source address by default
  EXPECT_EQ(c.watchdog_trips, 1u);
}

TEST(CanCommandInputTest, SourceAddressRestrictionCountsUnexpectedSources) {
  CanCommandInputConfig config = Config();
  config.mapping.slew.source_address = 0x40;
  config.mapping.luff.source_address = 0x40;
  config.mapping.hoist.source_address = 0x40;
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0, 0x33), Bjm(kPgnBjm1, 0, 0, 0, 0x40),
                         Bjm(kPgnBjm1, 1.0, 0, 5 * kMs, 0x33), Bjm(kPgnBjm2, 0, 1.0, 5 * kMs, 0x41),
                         Bjm(kPgnBjm1, -1.0, 0, 7 * kMs, 0x40)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 10, &inputs);
  EXPECT_EQ(commands[6].slew, 0.0);  // 0x33 is not our joystick
  EXPECT_EQ(commands[6].hoist, 0.0);
  EXPECT_EQ(commands[7].slew, 1.0);
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.unexpected_source, 3u);
  EXPECT_EQ(c.frames_decoded, 2u);
  EXPECT_EQ(c.frames_ignored, 0u);
}

TEST(CanCommandInputTest, SeveralJoysticksBySourceAddress) {
  // Two BJM1 joysticks: 0x40 drives slew, 0x41 (its Y) drives hoist; an EJM1 twist drives jib.
  CanCommandInputConfig config = Config();
  config.mapping.slew = J1939Axis(kPgnBjm1, JoystickAxis::kX, -1.0, 0x40);
  config.mapping.luff = {};
  config.mapping.hoist = J1939Axis(kPgnBjm1, JoystickAxis::kY, -1.0, 0x41);
  config.mapping.jib = J1939Axis(kPgnEjm1, JoystickAxis::kTheta, 1.0);
  config.mapping.jib.curve = {ResponseCurveKind::kPower, 2.0};
  ASSERT_EQ(CheckJoystickMapping(config.mapping), "");
  const auto ejm = [](double theta, std::int64_t t) {
    return TimedCanFrame{EncodeEjmFrame(0x42, EjmFieldsFromAxes(0.7, 0.7, theta)), t};
  };
  std::vector<TimedCanFrame> frames{Bjm(kPgnBjm1, 0, 0, 0, 0x40), Bjm(kPgnBjm1, 0, 0, 0, 0x41),
                                    ejm(0.0, 0)};
  for (std::int64_t t = 20 * kMs; t <= 100 * kMs; t += 20 * kMs) {
    frames.push_back(Bjm(kPgnBjm1, 0.51, 1.0, t, 0x40));   // its Y is not bound
    frames.push_back(Bjm(kPgnBjm1, 1.0, -0.51, t, 0x41));  // its X is not bound
    frames.push_back(ejm(-0.51, t));
  }
  for (std::int64_t t = 120 * kMs; t <= 400 * kMs; t += 20 * kMs)
    frames.push_back(Bjm(kPgnBjm1, 0.51, 1.0, t, 0x40));  // 0x41 and the EJM1 fall silent
  LogFrameSource source(frames);
  CanCommandInput input(&source, config);
  EXPECT_EQ(input.message_count(), 3);
  Inputs inputs;
  const auto c = RunSteps(&input, 0, 400, &inputs);
  EXPECT_DOUBLE_EQ(c[50].slew, -0.5);
  EXPECT_EQ(c[50].luff, 0.0);
  EXPECT_DOUBLE_EQ(c[50].hoist, 0.5);
  EXPECT_DOUBLE_EQ(c[50].jib, -0.25);  // -(0.5^2)
  EXPECT_EQ(c[300].slew, 0.0);         // 0x41 lost: everything neutral, alarm on
  EXPECT_EQ(c[300].hoist, 0.0);
  EXPECT_EQ(c[300].jib, 0.0);
  EXPECT_TRUE(input.counters().watchdog_tripped);
  EXPECT_EQ(input.counters().watchdog_trips, 2u);  // 0x41 and the EJM1
}

TEST(CanCommandInputTest, GenericDbcProfile) {
  const DbcLoadResult db = ParseDbc(R"(BO_ 1280 Console: 8 C
 SG_ Jib : 0|16@1- (0.01,0) [-100|100] "%" liftsim
 SG_ Stop : 16|1@1+ (1,0) [0|1] "" liftsim
VAL_ 1280 Jib -32768 "NotAvailable" ;
)",
                                    "console.dbc");
  ASSERT_TRUE(db.ok()) << db.error;
  CanCommandInputConfig config = Config();
  config.mapping.jib.profile = JoystickProfile::kDbc;
  config.mapping.jib.dbc.message = "Console";
  config.mapping.jib.dbc.signal = "Jib";
  config.mapping.jib.dbc.full = 100.0;  // 100 % = full positive deflection
  config.mapping.jib.deadband = 0.0;
  config.mapping.emergency_stop.profile = JoystickProfile::kDbc;
  config.mapping.emergency_stop.dbc.message = "Console";
  config.mapping.emergency_stop.dbc.signal = "Stop";
  ASSERT_EQ(ResolveDbcBindings(db.database, &config.mapping), "");
  ASSERT_EQ(CheckJoystickMapping(config.mapping), "");
  const auto console = [](std::uint16_t jib_raw, bool stop, std::int64_t t, std::uint8_t dlc = 8) {
    CanFrame f;
    f.id = 0x500;
    f.dlc = dlc;
    f.data = {static_cast<std::uint8_t>(jib_raw & 0xFF),
              static_cast<std::uint8_t>(jib_raw >> 8),
              static_cast<std::uint8_t>(stop ? 1 : 0),
              0,
              0,
              0,
              0,
              0};
    return TimedCanFrame{f, t};
  };
  LogFrameSource source(
      {console(0, false, 0), console(static_cast<std::uint16_t>(-2500), false, 10 * kMs),  // -25 %
       console(0x8000, false, 20 * kMs),  // not available
       console(5000, false, 30 * kMs), console(0, false, 40 * kMs), console(5000, false, 50 * kMs),
       console(5000, false, 60 * kMs, 4), console(5000, true, 70 * kMs)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto c = RunSteps(&input, 0, 80, &inputs);
  EXPECT_DOUBLE_EQ(c[15].jib, -0.25);
  EXPECT_EQ(c[25].jib, 0.0);
  EXPECT_EQ(c[35].jib, 0.0);  // not seen at neutral since the "not available"
  EXPECT_DOUBLE_EQ(c[55].jib, 0.5);
  EXPECT_DOUBLE_EQ(c[65].jib, 0.5);  // DLC 4 ignored
  EXPECT_TRUE(c[75].emergency_stop);
  EXPECT_EQ(c[75].jib, 0.0);
  EXPECT_EQ(input.counters().bad_length, 1u);
  EXPECT_EQ(input.counters().frames_decoded, 7u);
}

// 1e5 frames queued at once: each step takes at most max_frames_per_step (the loop's cost is
// bounded by the drain limit), the newest frame of each message wins, and every command stays in
// [-1, 1] whatever the payloads.
TEST(CanCommandInputTest, FloodIsBoundedPerStep) {
  constexpr int kFrames = 100'000;
  std::vector<TimedCanFrame> flood;
  flood.reserve(kFrames);
  std::uint32_t state = 5;
  for (int i = 0; i < kFrames; ++i) {
    CanFrame f;
    f.extended = true;
    f.id = J1939Id(3, i % 2 == 0 ? kPgnBjm1 : kPgnBjm2, 0x33);
    f.dlc = 8;
    for (auto& b : f.data) {
      state = state * 1664525U + 1013904223U;
      b = static_cast<std::uint8_t>(state >> 24);
    }
    if (i % 7 == 0) f = EncodeBjmFrame(kPgnBjm1, 0x33, BjmFieldsFromAxes(0, 0));  // neutrals
    flood.push_back({f, 0});
  }
  LogFrameSource source(flood);
  CanCommandInputConfig config = Config();
  config.mapping.emergency_stop = BjmButton(kPgnBjm2, 5);
  config.mapping.ahc_toggle = BjmButton(kPgnBjm1, 6);
  CanCommandInput input(&source, config);
  Inputs inputs;
  std::uint64_t previous = 0;
  int steps = 0;
  while (!source.finished()) {
    input.Poll(steps, steps * 1e-3, &inputs);
    const std::uint64_t consumed = input.counters().frames_consumed;
    ASSERT_EQ(consumed - previous,
              std::min<std::uint64_t>(kDefaultMaxFramesPerStep, kFrames - previous));
    previous = consumed;
    for (double v : {inputs.cranes[0].slew, inputs.cranes[0].luff, inputs.cranes[0].hoist}) {
      ASSERT_GE(v, -1.0);
      ASSERT_LE(v, 1.0);
    }
    ++steps;
  }
  EXPECT_EQ(steps, (kFrames + kDefaultMaxFramesPerStep - 1) / kDefaultMaxFramesPerStep);
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.frames_consumed, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(c.frames_decoded, static_cast<std::uint64_t>(kFrames));
  // Two messages per step are used, the rest of each step's frames were superseded.
  EXPECT_EQ(c.frames_superseded, static_cast<std::uint64_t>(kFrames - 2 * steps));
  std::printf("flood: %d frames in %d steps (limit %d per step), %llu superseded\n", kFrames, steps,
              kDefaultMaxFramesPerStep, static_cast<unsigned long long>(c.frames_superseded));

  CanCommandInputConfig small = Config();
  small.max_frames_per_step = 10;
  LogFrameSource source2(flood);
  CanCommandInput limited(&source2, small);
  limited.Poll(0, 0, &inputs);
  EXPECT_EQ(limited.counters().frames_consumed, 10u);
}

TEST(CanCommandInputTest, WritesOnlyItsCrane) {
  CanCommandInputConfig config = Config();
  config.crane_index = 1;
  LogFrameSource source({Bjm(kPgnBjm1, 0, 0, 0), Bjm(kPgnBjm1, 1.0, 0, kMs)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  inputs.cranes[0].slew = 0.25;
  input.Poll(0, 0.0, &inputs);
  input.Poll(1, 1e-3, &inputs);
  EXPECT_EQ(inputs.cranes[0].slew, 0.25);
  EXPECT_EQ(inputs.cranes[1].slew, -1.0);
}

TEST(CanCommandInputTest, RecorderRingOverflowIsCounted) {
  std::vector<TimedCanFrame> frames(9000, Bjm(kPgnBjm1, 0.0, 0.0, 0));
  LogFrameSource source(frames);
  auto consumed = std::make_unique<ConsumedCanRing>();  // nobody drains it in this test
  CanCommandInput input(&source, Config(), consumed.get());
  Inputs inputs;
  RunSteps(&input, 0, 40, &inputs);
  EXPECT_EQ(input.counters().frames_consumed, 9000u);
  EXPECT_EQ(input.counters().recorder_overflows, 9000u - ConsumedCanRing::kCapacity);
  EXPECT_EQ(consumed->size(), ConsumedCanRing::kCapacity);
}

TEST(CanCommandInputTest, SameLogSameCommands) {
  std::vector<TimedCanFrame> frames;
  for (int i = 0; i < 200; ++i) {
    frames.push_back(Bjm(i % 3 == 0 ? kPgnBjm2 : kPgnBjm1, std::sin(i * 0.1), std::cos(i * 0.07),
                         i * 7'300'000LL));
  }
  LogFrameSource a(frames);
  LogFrameSource b(frames);
  CanCommandInput ia(&a, Config());
  CanCommandInput ib(&b, Config());
  Inputs xa;
  Inputs xb;
  const auto ca = RunSteps(&ia, 0, 2000, &xa);
  const auto cb = RunSteps(&ib, 0, 2000, &xb);
  int moving = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    ASSERT_EQ(ca[i].slew, cb[i].slew);
    ASSERT_EQ(ca[i].luff, cb[i].luff);
    ASSERT_EQ(ca[i].hoist, cb[i].hoist);
    moving += ca[i].slew != 0.0 ? 1 : 0;
  }
  EXPECT_GT(moving, 100);
}

}  // namespace
}  // namespace liftsim::io

namespace liftsim::io {
namespace {

std::int64_t Now(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Live transports: the arrival-to-step latency of each consumed frame, from the receiver's
// monotonic stamp, or from the kernel's (CLOCK_REALTIME) where the transport has one.
TEST(CanCommandInputLatencyTest, MeasuresArrivalToStepForLiveSources) {
  auto ring = std::make_unique<CanRxRing>();
  RingFrameSource source(ring.get());
  CanCommandInputConfig config = Config();
  config.measure_latency = true;
  CanCommandInput input(&source, config, nullptr);
  TimedCanFrame a = Bjm(kPgnBjm1, 0.0, 0.0, Now(CLOCK_MONOTONIC) - 20 * kMs);
  TimedCanFrame b = Bjm(kPgnBjm1, 0.0, 0.0, 0);
  b.kernel_time_ns = Now(CLOCK_REALTIME) - 20 * kMs;
  ASSERT_TRUE(ring->TryPush(a));
  ASSERT_TRUE(ring->TryPush(b));
  Inputs inputs{};
  input.Poll(0, 0.0, &inputs);
  const LatencyStats s = input.frame_latency();
  EXPECT_EQ(s.count, 2);
  // 20 ms plus the few microseconds to here, within the histogram's 1/64 resolution.
  EXPECT_GT(s.min_ns, 19.5 * kMs);
  EXPECT_LT(s.max_ns, 25.0 * kMs);
}

TEST(CanCommandInputLatencyTest, NotMeasuredForLogs) {
  auto ring = std::make_unique<CanRxRing>();
  RingFrameSource source(ring.get());
  CanCommandInput input(&source, Config(), nullptr);  // measure_latency false (a log's times)
  ASSERT_TRUE(ring->TryPush(Bjm(kPgnBjm1, 0.0, 0.0, 5)));
  Inputs inputs{};
  input.Poll(0, 0.0, &inputs);
  EXPECT_EQ(input.frame_latency().count, 0);
}

}  // namespace
}  // namespace liftsim::io
