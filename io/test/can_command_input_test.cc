#include "liftsim/io/can_command_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "liftsim/io/bjm.h"
#include "liftsim/io/candump_log.h"
#include "liftsim/io/j1939.h"

namespace liftsim::io {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kDtNs = 1 * kMs;  // 1 kHz loop

TimedCanFrame Bjm(std::uint32_t pgn, double x, double y, std::int64_t time_ns,
                  std::uint8_t source = 0x33) {
  return TimedCanFrame{EncodeBjmFrame(pgn, source, BjmFieldsFromAxes(x, y)), time_ns};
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

TEST(CanCommandInputTest, LogDrivesSlewAndGoesNeutral200MsAfterTheLastFrame) {
  // The reference example frame (X 50 % right) every 20 ms from log time 100 s to 100.1 s.
  std::string text;
  for (int i = 0; i <= 5; ++i) {
    char line[96];
    std::snprintf(line, sizeof line, "(0000000100.%06d) vcan0 0CFDD633#107D0100FF400000\n",
                  i * 20000);
    text += line;
  }
  const CandumpLog log = ParseCandumpText(text, "joystick.log");
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(log.frames.size(), 6u);
  LogFrameSource source(log.frames);
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const std::vector<CraneCommand> commands = RunSteps(&input, 0, 400, &inputs);

  const double expected_slew = -(0.5 - 0.02) / (1 - 0.02);  // stick right: negative slew
  // The last frame (log offset 100 ms) is consumed at step 100; live until step 299.
  for (std::int64_t step = 0; step < 300; ++step) {
    ASSERT_DOUBLE_EQ(commands[static_cast<std::size_t>(step)].slew, expected_slew) << step;
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].luff, 0.0) << step;   // Y neutral
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].hoist, 0.0) << step;  // BJM2 never seen
  }
  for (std::int64_t step = 300; step <= 400; ++step) {
    ASSERT_EQ(commands[static_cast<std::size_t>(step)].slew, 0.0) << step;
  }
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.frames_consumed, 6u);
  EXPECT_EQ(c.frames_decoded, 6u);
  EXPECT_EQ(c.frames_ignored, 0u);
  EXPECT_EQ(c.watchdog_trips, 1u);
  EXPECT_TRUE(c.watchdog_tripped);
}

TEST(CanCommandInputTest, FramesAreConsumedAtTheFirstStepAtOrAfterTheirLogTime) {
  // Stick right from offset 0, stick left from offset 10.5 ms: due at step 11 (11 ms >= 10.5).
  LogFrameSource source(
      {Bjm(kPgnBjm1, 1.0, 0.0, 5'000 * kMs), Bjm(kPgnBjm1, -1.0, 0.0, 5'000 * kMs + 10'500'000)});
  ConsumedCanRing consumed;
  CanCommandInput input(&source, Config(), &consumed);
  Inputs inputs;
  const std::vector<CraneCommand> commands = RunSteps(&input, 0, 20, &inputs);
  EXPECT_EQ(commands[10].slew, -1.0);
  EXPECT_EQ(commands[11].slew, 1.0);
  ConsumedCanFrame f;
  ASSERT_TRUE(consumed.TryPop(&f));
  EXPECT_EQ(f.step, 0);
  EXPECT_EQ(f.frame.time_ns, 5'000 * kMs);  // the log's stamp is kept for the recorder
  ASSERT_TRUE(consumed.TryPop(&f));
  EXPECT_EQ(f.step, 11);
  EXPECT_FALSE(consumed.TryPop(&f));
}

TEST(CanCommandInputTest, TimeFromTimeSecondsGivesTheSameSteps) {
  const std::vector<TimedCanFrame> frames{Bjm(kPgnBjm1, 1.0, 0.0, 0),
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
  for (std::size_t i = 0; i < ca.size(); ++i)
    EXPECT_EQ(ca[i].slew, cb[i].slew) << i;
}

TEST(CanCommandInputTest, DefaultMappingDrivesAllThreeAxes) {
  LogFrameSource source({Bjm(kPgnBjm1, 1.0, 0.51, 0), Bjm(kPgnBjm2, 0.9, -1.0, 0)});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  inputs.cranes[0].emergency_stop = true;  // set by someone else: left alone
  input.Poll(0, 0.0, &inputs);
  EXPECT_EQ(inputs.cranes[0].slew, -1.0);         // stick right: slew negative
  EXPECT_DOUBLE_EQ(inputs.cranes[0].luff, -0.5);  // stick forward: boom down
  EXPECT_EQ(inputs.cranes[0].hoist, 1.0);         // BJM2 stick back: hoist up
  EXPECT_TRUE(inputs.cranes[0].emergency_stop);
  EXPECT_EQ(input.counters().frames_decoded, 2u);
}

TEST(CanCommandInputTest, SilentBjm2AfterItWasSeenNeutralisesEverything) {
  std::vector<TimedCanFrame> frames;
  frames.push_back(Bjm(kPgnBjm2, 0.0, 1.0, 0));  // BJM2 once, then never again
  for (std::int64_t t = 0; t <= 1000 * kMs; t += 20 * kMs)
    frames.push_back(Bjm(kPgnBjm1, 1.0, 0, t));
  LogFrameSource source(frames);
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 400, &inputs);
  EXPECT_EQ(commands[199].hoist, -1.0);
  EXPECT_EQ(commands[199].slew, -1.0);
  EXPECT_EQ(commands[200].hoist, 0.0);
  EXPECT_EQ(commands[200].slew, 0.0);  // BJM1 is still arriving, but the alarm stops all axes
  EXPECT_EQ(commands[400].slew, 0.0);
  EXPECT_TRUE(input.counters().watchdog_tripped);
  EXPECT_EQ(input.counters().watchdog_trips, 1u);
}

TEST(CanCommandInputTest, RecoversWhenFramesReturn) {
  LogFrameSource source({Bjm(kPgnBjm1, 1.0, 0, 0), Bjm(kPgnBjm1, 1.0, 0, 500 * kMs)});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 600, &inputs);
  EXPECT_EQ(commands[199].slew, -1.0);
  EXPECT_EQ(commands[200].slew, 0.0);
  EXPECT_EQ(commands[499].slew, 0.0);
  EXPECT_EQ(commands[500].slew, -1.0);
  EXPECT_FALSE(input.counters().watchdog_tripped);
  EXPECT_EQ(input.counters().watchdog_trips, 1u);
}

TEST(CanCommandInputTest, FloodIsBoundedPerStep) {
  std::vector<TimedCanFrame> flood;
  for (int i = 0; i < 1000; ++i)
    flood.push_back(Bjm(kPgnBjm1, 1.0, 0, 0));
  LogFrameSource source(flood);
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const std::uint64_t expected[] = {256, 512, 768, 1000, 1000};
  for (int step = 0; step < 5; ++step) {
    input.Poll(step, step * 1e-3, &inputs);
    EXPECT_EQ(input.counters().frames_consumed, expected[step]) << step;
  }
  CanCommandInputConfig small = Config();
  small.max_frames_per_step = 10;
  LogFrameSource source2(flood);
  CanCommandInput limited(&source2, small);
  limited.Poll(0, 0, &inputs);
  EXPECT_EQ(limited.counters().frames_consumed, 10u);
}

TEST(CanCommandInputTest, CountsIgnoredAndWrongLengthFrames) {
  TimedCanFrame short_bjm1 = Bjm(kPgnBjm1, 1.0, 0, 10 * kMs);
  short_bjm1.frame.dlc = 7;
  CanFrame standard;
  standard.id = 0x6D6;
  standard.dlc = 8;
  LogFrameSource source({Bjm(kPgnBjm1, 1.0, 0, 0),
                         Bjm(kPgnEjm1, 1.0, 0, 0),    // not used by the mapping
                         Bjm(kPgnBjm3, 1.0, 0, 0),    // not bound by default
                         TimedCanFrame{standard, 0},  // not J1939
                         short_bjm1});
  CanCommandInput input(&source, Config());
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 250, &inputs);
  EXPECT_EQ(commands[9].slew, -1.0);
  EXPECT_EQ(commands[10].slew, 0.0);  // DLC 7: no motion on BJM1's axes
  const CanCommandInputCounters c = input.counters();
  EXPECT_EQ(c.frames_consumed, 5u);
  EXPECT_EQ(c.frames_decoded, 1u);
  EXPECT_EQ(c.frames_ignored, 3u);
  EXPECT_EQ(c.wrong_length, 1u);
  // The short frame did not feed the watchdog: tripped 200 ms after the frame at step 0.
  EXPECT_EQ(c.watchdog_trips, 1u);
}

TEST(CanCommandInputTest, SourceAddressRestriction) {
  CanCommandInputConfig config = Config();
  config.mapping.source_address = 0x40;
  LogFrameSource source({Bjm(kPgnBjm1, 1.0, 0, 0, 0x33), Bjm(kPgnBjm1, -1.0, 0, 5 * kMs, 0x40)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  const auto commands = RunSteps(&input, 0, 10, &inputs);
  EXPECT_EQ(commands[4].slew, 0.0);  // 0x33 is not our joystick
  EXPECT_EQ(commands[5].slew, 1.0);
  EXPECT_EQ(input.counters().frames_ignored, 1u);
}

TEST(CanCommandInputTest, WritesOnlyItsCrane) {
  CanCommandInputConfig config = Config();
  config.crane_index = 1;
  LogFrameSource source({Bjm(kPgnBjm1, 1.0, 0, 0)});
  CanCommandInput input(&source, config);
  Inputs inputs;
  inputs.cranes[0].slew = 0.25;
  input.Poll(0, 0.0, &inputs);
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
  for (std::size_t i = 0; i < ca.size(); ++i) {
    ASSERT_EQ(ca[i].slew, cb[i].slew);
    ASSERT_EQ(ca[i].luff, cb[i].luff);
    ASSERT_EQ(ca[i].hoist, cb[i].hoist);
  }
}

}  // namespace
}  // namespace liftsim::io
