#include "liftsim/io/feedback_sender.h"

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"

namespace liftsim::io {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Keeps every frame it is given (the sender thread writes, the test reads after Stop()).
class MemoryTransmitter final : public CanTransmitter {
 public:
  bool Send(std::span<const TimedCanFrame> frames, std::string* /*error*/) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    frames_.insert(frames_.end(), frames.begin(), frames.end());
    ++calls_;
    CountSent(frames.size());
    return true;
  }
  bool Close(std::string* /*error*/) override {
    closed_ = true;
    return true;
  }
  std::string Describe() const override { return "memory"; }

  std::vector<TimedCanFrame> frames() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
  }
  bool closed() const { return closed_; }

 private:
  mutable std::mutex mutex_;
  std::vector<TimedCanFrame> frames_;
  int calls_ = 0;
  bool closed_ = false;
};

class FixedAlarms final : public FeedbackAlarmSource {
 public:
  FeedbackAlarms JoystickAlarms(int crane) const noexcept override {
    FeedbackAlarms a;
    a.joystick_lost = crane == 0 ? kStatusOn : kStatusOff;
    a.neutral_hold = kStatusOn;
    return a;
  }
};

FeedbackSample Sample(std::int64_t step, std::int64_t dt_ns, int cranes = 1) {
  FeedbackSample s;
  s.step = step;
  s.time_ns = step * dt_ns;
  s.num_cranes = cranes;
  for (int c = 0; c < cranes; ++c) {
    s.cranes[static_cast<std::size_t>(c)].slew_rad = 0.001 * static_cast<double>(step);
    s.cranes[static_cast<std::size_t>(c)].crane_index = static_cast<std::uint8_t>(c);
    s.cranes[static_cast<std::size_t>(c)].sim_time_ns = s.time_ns;
  }
  return s;
}

Snapshot SnapshotAt(std::int64_t step, double dt_s, int cranes = 1) {
  Snapshot s;
  s.outputs.step = step;
  s.outputs.time_s = static_cast<double>(step) * dt_s;
  s.outputs.num_cranes = cranes;
  for (int c = 0; c < cranes; ++c) {
    CraneOutputs& o = s.outputs.cranes[static_cast<std::size_t>(c)];
    o.slew_rad = -0.0001 * static_cast<double>(step);
    o.paid_out_m = 20.0 + 0.001 * static_cast<double>(step);
    o.p_WA = Vec3(0, 0, 10.0 - 0.001 * static_cast<double>(step));
  }
  return s;
}

int CountPgn(const std::vector<TimedCanFrame>& frames, std::uint32_t pgn, int sa = -1) {
  int n = 0;
  for (const TimedCanFrame& f : frames) {
    if (J1939MatchesPgn(f.frame.id, pgn) && (sa < 0 || J1939SourceAddress(f.frame.id) == sa)) ++n;
  }
  return n;
}

// --- spec and configuration --------------------------------------------------------------------

TEST(FeedbackSpecTest, DefaultsAndKeys) {
  FeedbackSpecResult r = ParseFeedbackSpec("can:vcan0");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.spec.transport.kind, CanSpecKind::kSocketCan);
  EXPECT_EQ(r.spec.transport.iface, "vcan0");
  EXPECT_EQ(r.spec.config.source_address, 0x80);
  EXPECT_EQ(r.spec.config.period_ns,
            (std::array<std::int64_t, 4>{20 * kMs, 20 * kMs, 20 * kMs, 100 * kMs}));
  EXPECT_EQ(r.spec.config.priority, (std::array<std::uint8_t, 4>{3, 3, 3, 6}));

  r = ParseFeedbackSpec("candump:/tmp/fb.log?sa=0x90&rate=100&status-rate=5");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.spec.transport.kind, CanSpecKind::kCandump);
  EXPECT_EQ(r.spec.transport.path, "/tmp/fb.log");
  EXPECT_EQ(r.spec.config.source_address, 0x90);
  EXPECT_EQ(r.spec.config.period_ns,
            (std::array<std::int64_t, 4>{10 * kMs, 10 * kMs, 10 * kMs, 200 * kMs}));

  r = ParseFeedbackSpec("udp://127.0.0.1:20001?sa=129&status-rate=0");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.spec.transport.port, 20001);
  EXPECT_EQ(r.spec.config.source_address, 129);
  EXPECT_EQ(r.spec.config.period_ns[3], 0);
}

TEST(FeedbackSpecTest, ErrorsNameTheSpec) {
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?sa=254").error,
            "CAN feedback spec 'can:vcan0?sa=254': sa '254' is not a source address in 0..253");
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?rate=fast").error,
            "CAN feedback spec 'can:vcan0?rate=fast': rate 'fast' is not a rate in 0..1000 Hz "
            "(0: not sent)");
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?rate=2000").error,
            "CAN feedback spec 'can:vcan0?rate=2000': rate '2000' is not a rate in 0..1000 Hz "
            "(0: not sent)");
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?prio=3").error,
            "CAN feedback spec 'can:vcan0?prio=3': unknown key 'prio' (expected sa, rate or "
            "status-rate)");
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?").error,
            "CAN feedback spec 'can:vcan0?': expected KEY=VALUE after '?'");
  EXPECT_EQ(ParseFeedbackSpec("can:vcan0?rate").error,
            "CAN feedback spec 'can:vcan0?rate': expected KEY=VALUE, got 'rate'");
  EXPECT_EQ(ParseFeedbackSpec("udp://127.0.0.1:0").error,
            "CAN feedback spec 'udp://127.0.0.1:0': port 0: a UDP destination needs a port in "
            "1..65535");
  // The network rule, from ParseCanSpec.
  EXPECT_NE(ParseFeedbackSpec("udp://192.168.1.2:20001").error.find("not a loopback address"),
            std::string::npos);
  EXPECT_FALSE(ParseFeedbackSpec("serial:/dev/ttyS0").ok());
}

TEST(FeedbackConfigTest, Checks) {
  FeedbackSenderConfig c;
  EXPECT_EQ(CheckFeedbackConfig(c, 1), "");
  c.source_address = 252;
  EXPECT_EQ(CheckFeedbackConfig(c, 2), "");
  EXPECT_EQ(CheckFeedbackConfig(c, 3),
            "source address 252 for 3 crane(s) leaves the range 0..253 (crane i sends from source "
            "address + i)");
  c = FeedbackSenderConfig{};
  c.period_ns[0] = 500'000;  // 2 kHz on a 1 kHz loop
  EXPECT_EQ(CheckFeedbackConfig(c, 1), "FbAngles: rate 2000 Hz is above the loop rate 1000 Hz");
  c = FeedbackSenderConfig{};
  c.priority[3] = 8;
  EXPECT_EQ(CheckFeedbackConfig(c, 1), "FbStatus: priority 8 is out of 0..7");
  c = FeedbackSenderConfig{};
  c.step_period_ns = 0;
  EXPECT_EQ(CheckFeedbackConfig(c, 1), "the step period must be positive");
}

// --- scheduling --------------------------------------------------------------------------------

TEST(FeedbackSchedulerTest, DefaultRatesOnA1kHzLoop) {
  FeedbackSenderConfig config;
  FeedbackScheduler scheduler(config);
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> out{};
  std::vector<TimedCanFrame> all;
  for (std::int64_t step = 0; step <= 1000; ++step) {
    const int n = scheduler.Due(Sample(step, kMs, 2), &out);
    all.insert(all.end(), out.begin(), out.begin() + n);
  }
  // 1 s, both ends included: 51 frames at 50 Hz and 11 at 10 Hz, per crane.
  for (int sa : {0x80, 0x81}) {
    EXPECT_EQ(CountPgn(all, kPgnFeedbackAngles, sa), 51);
    EXPECT_EQ(CountPgn(all, kPgnFeedbackHoist, sa), 51);
    EXPECT_EQ(CountPgn(all, kPgnFeedbackLoad, sa), 51);
    EXPECT_EQ(CountPgn(all, kPgnFeedbackStatus, sa), 11);
  }
  for (const TimedCanFrame& f : all) {
    const std::int64_t period = J1939MatchesPgn(f.frame.id, kPgnFeedbackStatus) ? 100 : 20;
    EXPECT_EQ(f.time_ns % (period * kMs), 0) << f.time_ns;
    EXPECT_EQ(J1939Priority(f.frame.id), period == 100 ? 6 : 3);
  }
  // Order within a sample: crane 0 angles, hoist, load, status, then crane 1.
  ASSERT_GE(all.size(), 8u);
  EXPECT_EQ(all[0].frame.id, 0x0CFF5080U);
  EXPECT_EQ(all[1].frame.id, 0x0CFF5180U);
  EXPECT_EQ(all[2].frame.id, 0x0CFF5280U);
  EXPECT_EQ(all[3].frame.id, 0x18FF5380U);
  EXPECT_EQ(all[4].frame.id, 0x0CFF5081U);
  EXPECT_EQ(all[7].frame.id, 0x18FF5381U);
}

TEST(FeedbackSchedulerTest, DecimatedSamplesGiveTheSameFrames) {
  FeedbackSenderConfig config;
  FeedbackScheduler every(config);
  FeedbackScheduler decimated(config);
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> out{};
  std::vector<TimedCanFrame> a;
  std::vector<TimedCanFrame> b;
  for (std::int64_t step = 0; step <= 2000; ++step) {
    int n = every.Due(Sample(step, kMs), &out);
    a.insert(a.end(), out.begin(), out.begin() + n);
    if (step % 20 != 0) continue;
    n = decimated.Due(Sample(step, kMs), &out);
    b.insert(b.end(), out.begin(), out.begin() + n);
  }
  EXPECT_EQ(a, b);
}

TEST(FeedbackSchedulerTest, AStepThatDoesNotDivideThePeriod) {
  FeedbackSenderConfig config;
  config.step_period_ns = 3 * kMs;
  FeedbackScheduler scheduler(config);
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> out{};
  std::vector<std::int64_t> times;
  for (std::int64_t step = 0; step <= 334; ++step) {
    const int n = scheduler.Due(Sample(step, 3 * kMs), &out);
    for (int i = 0; i < n; ++i) {
      if (J1939MatchesPgn(out[static_cast<std::size_t>(i)].frame.id, kPgnFeedbackAngles)) {
        times.push_back(out[static_cast<std::size_t>(i)].time_ns);
      }
    }
  }
  // One frame per 20 ms slot k, from the first sample at or after k * 20 ms.
  ASSERT_EQ(times.size(), 51u);  // 0 .. 1.002 s
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_GE(times[k], static_cast<std::int64_t>(k) * 20 * kMs);
    EXPECT_LT(times[k], static_cast<std::int64_t>(k) * 20 * kMs + 3 * kMs);
  }
}

TEST(FeedbackSchedulerTest, DisabledFramesAreNotSent) {
  FeedbackSenderConfig config;
  config.period_ns = {0, 0, 50 * kMs, 0};
  FeedbackScheduler scheduler(config);
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> out{};
  std::vector<TimedCanFrame> all;
  for (std::int64_t step = 0; step < 1000; ++step) {
    const int n = scheduler.Due(Sample(step, kMs), &out);
    all.insert(all.end(), out.begin(), out.begin() + n);
  }
  EXPECT_EQ(all.size(), 20u);
  EXPECT_EQ(CountPgn(all, kPgnFeedbackLoad), 20);
}

// --- the sender --------------------------------------------------------------------------------

TEST(FeedbackSenderTest, Decimation) {
  const auto decimation = [](std::int64_t step_ns, std::array<std::int64_t, 4> periods) {
    FeedbackSenderConfig c;
    c.step_period_ns = step_ns;
    c.period_ns = periods;
    return FeedbackSender(c, {}).Decimation();
  };
  EXPECT_EQ(decimation(kMs, {20 * kMs, 20 * kMs, 20 * kMs, 100 * kMs}), 20);
  EXPECT_EQ(decimation(kMs / 2, {20 * kMs, 20 * kMs, 20 * kMs, 100 * kMs}), 40);
  EXPECT_EQ(decimation(3 * kMs, {20 * kMs, 20 * kMs, 20 * kMs, 100 * kMs}), 1);
  EXPECT_EQ(decimation(kMs, {0, 0, 0, 100 * kMs}), 100);
  EXPECT_EQ(decimation(kMs, {0, 0, 0, 0}), 1);
  EXPECT_EQ(decimation(kMs, {10 * kMs, 20 * kMs, 20 * kMs, 25 * kMs}), 5);
}

TEST(FeedbackSenderTest, SendsFramesFromTheSenderThreadToEveryTransmitter) {
  auto memory_a = std::make_unique<MemoryTransmitter>();
  auto memory_b = std::make_unique<MemoryTransmitter>();
  MemoryTransmitter* a = memory_a.get();
  MemoryTransmitter* b = memory_b.get();
  std::vector<std::unique_ptr<CanTransmitter>> transmitters;
  transmitters.push_back(std::move(memory_a));
  transmitters.push_back(std::move(memory_b));
  FeedbackSenderConfig config;
  FixedAlarms alarms;
  FeedbackSender sender(config, std::move(transmitters), &alarms);
  sender.Start();
  const std::int64_t decimation = sender.Decimation();
  for (std::int64_t step = 0; step <= 2000; ++step) {
    if (step % decimation != 0) continue;
    const Snapshot s = SnapshotAt(step, 1e-3, 2);
    while (!sender.Publish(s))
      std::this_thread::yield();
  }
  ASSERT_TRUE(sender.Stop());
  EXPECT_TRUE(a->closed());
  const std::vector<TimedCanFrame> frames = a->frames();
  EXPECT_EQ(frames, b->frames());
  EXPECT_EQ(CountPgn(frames, kPgnFeedbackAngles, 0x80), 101);
  EXPECT_EQ(CountPgn(frames, kPgnFeedbackStatus, 0x81), 21);
  const FeedbackSenderCounters c = sender.counters();
  EXPECT_EQ(c.samples, 101u);
  EXPECT_EQ(c.frames[0], 202u);  // two cranes
  EXPECT_EQ(c.frames[3], 42u);
  EXPECT_EQ(c.send_errors, 0u);
  EXPECT_EQ(a->counters().frames_sent, frames.size());

  // The same frames as the pure scheduler makes from the same samples, with the alarm statuses
  // of the source and the values of the snapshots.
  FeedbackScheduler scheduler(config);
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> out{};
  std::vector<TimedCanFrame> expected;
  for (std::int64_t step = 0; step <= 2000; step += decimation) {
    const Snapshot s = SnapshotAt(step, 1e-3, 2);
    FeedbackSample sample;
    sample.step = step;
    sample.time_ns = step * kMs;
    sample.num_cranes = 2;
    for (int crane = 0; crane < 2; ++crane) {
      sample.cranes[static_cast<std::size_t>(crane)] =
          CraneFeedbackFromOutputs(s.outputs.cranes[static_cast<std::size_t>(crane)], crane,
                                   sample.time_ns, alarms.JoystickAlarms(crane));
    }
    const int n = scheduler.Due(sample, &out);
    expected.insert(expected.end(), out.begin(), out.begin() + n);
  }
  EXPECT_EQ(frames, expected);
  // Crane 0's status says "joystick lost", crane 1's does not.
  for (const TimedCanFrame& f : frames) {
    if (!J1939MatchesPgn(f.frame.id, kPgnFeedbackStatus)) continue;
    const int sa = J1939SourceAddress(f.frame.id);
    EXPECT_EQ(f.frame.data[0] & 3, sa == 0x80 ? kStatusOn : kStatusOff);
    EXPECT_EQ((f.frame.data[0] >> 2) & 3, kStatusOn);
    EXPECT_EQ(f.frame.data[2], sa - 0x80);
  }
}

TEST(FeedbackSenderTest, AFullRingRefusesAndCounts) {
  FeedbackSender sender(FeedbackSenderConfig{}, {});
  int accepted = 0;
  for (int i = 0; i < 600; ++i)
    accepted += sender.Publish(SnapshotAt(i, 1e-3)) ? 1 : 0;
  EXPECT_EQ(accepted, static_cast<int>(FeedbackSender::Ring::kCapacity));
  EXPECT_EQ(sender.counters().ring_full, 600u - FeedbackSender::Ring::kCapacity);
  // Stop() without Start() still sends (here: to nobody) what is in the ring.
  EXPECT_TRUE(sender.Stop());
  EXPECT_EQ(sender.counters().samples, FeedbackSender::Ring::kCapacity);
}

TEST(CanInputAlarmSourceTest, FollowsTheWatchdog) {
  // A joystick that sends one frame at t = 0 and then goes silent.
  LogFrameSource source(
      {TimedCanFrame{EncodeBjmFrame(kPgnBjm1, 0x33, BjmFieldsFromAxes(0.0, 0.0)), 0}});
  CanCommandInputConfig config;
  config.step_period_ns = kMs;
  CanCommandInput input(&source, config);
  CanInputAlarmSource alarms({&input});
  Inputs inputs;
  input.Poll(0, 0.0, &inputs);
  EXPECT_EQ(alarms.JoystickAlarms(0).joystick_lost, kStatusOff);
  EXPECT_EQ(alarms.JoystickAlarms(0).neutral_hold, kStatusOff);
  for (std::int64_t step = 1; step <= 200; ++step)
    input.Poll(step, static_cast<double>(step) * 1e-3, &inputs);
  EXPECT_EQ(alarms.JoystickAlarms(0).joystick_lost, kStatusOn);  // 200 ms of silence
  EXPECT_EQ(alarms.JoystickAlarms(0).neutral_hold, kStatusOn);
  // A crane without a CAN input: not available.
  EXPECT_EQ(alarms.JoystickAlarms(1).joystick_lost, kStatusNotAvailable);
  EXPECT_EQ(alarms.JoystickAlarms(1).neutral_hold, kStatusNotAvailable);
}

}  // namespace
}  // namespace liftsim::io
