#pragma once
// The HIL feedback sender: an OutputSink that sends every crane's feedback frames
// (feedback_frames.h) through CAN transmitters (can_transmitter.h) at configured rates.
//
// Threads: Publish() runs on the loop thread; it copies the crane values of the snapshot (and
// the joystick alarm statuses, read from lock-free counters) into a fixed-size sample and pushes
// it into an SpscRing; nothing else. The sender's own thread pops the samples, decides which
// frames are due, encodes them and hands them to the transmitters.
//
// Timing is simulation time: a frame with period P is sent from the first sample whose time
// (step * step_period_ns) is at or past k * P, for k = 0, 1, 2, ...; its TimedCanFrame::time_ns
// is that sample's time. So a fast-mode run recorded to a candump log has the same frames and
// stamps on every run, and in realtime mode the frames go out as the loop produces the samples.
// Register the sink with Decimation() so that a sample falls on every frame's grid.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "liftsim/io/can_command_input.h"
#include "liftsim/io/can_source.h"
#include "liftsim/io/can_transmitter.h"
#include "liftsim/io/feedback_frames.h"
#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/spsc_ring.h"

namespace liftsim::io {

struct FeedbackSenderConfig {
  // Crane i sends from source_address + i (source_address + cranes - 1 <= 253).
  std::uint8_t source_address = kDefaultFeedbackSourceAddress;
  // Period of each frame kind, indexed by FeedbackFrame [ns]; 0: that frame is not sent.
  std::array<std::int64_t, kFeedbackFrameCount> period_ns{20'000'000, 20'000'000, 20'000'000,
                                                          100'000'000};
  std::array<std::uint8_t, kFeedbackFrameCount> priority{3, 3, 3, 6};
  // Simulation time of a snapshot: step * step_period_ns (> 0; pass llround(model dt * 1e9)).
  std::int64_t step_period_ns = 1'000'000;
  // How long the sender thread sleeps when the ring is empty [us]; 0: a quarter of the interval
  // between samples (Decimation() steps), within 0.5..5 ms. Frames go out at most this late.
  int idle_sleep_us = 0;
};

// Empty if usable, else a one-line reason (source address range for `num_cranes`, negative
// periods, priorities above 7, a step period <= 0).
std::string CheckFeedbackConfig(const FeedbackSenderConfig& config, int num_cranes);

// `--can-feedback` SPEC: a transmitter SPEC (can_transmitter.h) with optional settings after '?':
//   SPEC[?KEY=VALUE[&KEY=VALUE...]]
//   sa=N           source address of crane 0 (decimal or 0x hex; default 0x80)
//   rate=HZ        rate of FbAngles, FbHoist and FbLoad (default 50; 0: not sent)
//   status-rate=HZ rate of FbStatus (default 10; 0: not sent)
// e.g. `can:vcan0`, `udp://127.0.0.1:20001?rate=100`, `candump:fb.log?sa=0x90&status-rate=5`.
// Rates are at most 1000 Hz and at most the loop rate in effect (one frame per sample).
struct FeedbackSpec {
  CanSpec transport;
  std::string text;             // as given
  FeedbackSenderConfig config;  // step_period_ns is left at its default: the caller sets it
};
struct FeedbackSpecResult {
  FeedbackSpec spec;
  std::string error;  // one line naming the spec; empty on success
  bool ok() const { return error.empty(); }
};
FeedbackSpecResult ParseFeedbackSpec(std::string_view text, CanSpecOptions options = {});

// The joystick statuses of FbStatus for each crane. Called on the loop thread (from Publish):
// must be lock-free, non-blocking and must not allocate.
class FeedbackAlarmSource {
 public:
  virtual ~FeedbackAlarmSource() = default;
  // joystick_lost and neutral_hold of crane `crane`; the other fields are ignored.
  virtual FeedbackAlarms JoystickAlarms(int crane) const noexcept = 0;
};

// From the application's CAN inputs: crane i is driven by inputs[i] (nullptr or past the end: no
// joystick, both statuses not available). joystick_lost = the input's watchdog alarm;
// neutral_hold = the input holds its commands at neutral (today: exactly while the watchdog
// alarm is on).
class CanInputAlarmSource final : public FeedbackAlarmSource {
 public:
  explicit CanInputAlarmSource(std::vector<const CanCommandInput*> inputs)
      : inputs_(std::move(inputs)) {}
  FeedbackAlarms JoystickAlarms(int crane) const noexcept override;

 private:
  std::vector<const CanCommandInput*> inputs_;
};

// What the loop thread hands to the sender thread for one snapshot.
struct FeedbackSample {
  std::int64_t step = 0;
  std::int64_t time_ns = 0;
  int num_cranes = 0;
  std::array<CraneFeedback, kMaxCranes> cranes{};
};

// Pure scheduling logic (no threads, no I/O): which frames a sample makes due.
class FeedbackScheduler {
 public:
  static constexpr int kMaxFramesPerSample = kFeedbackFrameCount * kMaxCranes;
  explicit FeedbackScheduler(const FeedbackSenderConfig& config);
  // Writes the frames due at `sample` into out (crane 0's angles, hoist, load, status, then crane
  // 1's, ...) and returns how many. Sample times must not decrease.
  int Due(const FeedbackSample& sample, std::array<TimedCanFrame, kMaxFramesPerSample>* out);

 private:
  FeedbackSenderConfig config_;
  std::array<std::int64_t, kFeedbackFrameCount> next_due_ns_{};
};

struct FeedbackSenderCounters {
  std::uint64_t samples = 0;  // popped by the sender thread
  // Publish() refusals, the ring being full. In fast mode the executive waits and retries (no
  // sample is lost); in realtime mode it drops the snapshot and counts it (dropped_snapshots).
  std::uint64_t ring_full = 0;
  std::array<std::uint64_t, kFeedbackFrameCount> frames{};  // encoded, per kind (all cranes)
  std::uint64_t send_errors = 0;  // failed transmitter Send() calls, all transmitters
};

class FeedbackSender final : public OutputSink {
 public:
  using Ring = SpscRing<FeedbackSample, 512>;

  // `alarms` (may be null: joystick statuses not available) must outlive the sender.
  FeedbackSender(FeedbackSenderConfig config,
                 std::vector<std::unique_ptr<CanTransmitter>> transmitters,
                 const FeedbackAlarmSource* alarms = nullptr);
  ~FeedbackSender() override;  // Stop()
  FeedbackSender(const FeedbackSender&) = delete;
  FeedbackSender& operator=(const FeedbackSender&) = delete;

  // Loop thread.
  bool Publish(const Snapshot& snapshot) noexcept override;

  // The decimation to register the sink with, for a loop period of step_period_ns: the largest
  // that divides every enabled period in whole steps (1 if none does).
  std::int64_t Decimation() const;

  void Start();
  // Sends what is left in the ring, joins the thread and closes the transmitters. Idempotent.
  // False when a transmitter failed to close (e.g. a write error of a candump log).
  bool Stop();

  FeedbackSenderCounters counters() const;
  const std::vector<std::unique_ptr<CanTransmitter>>& transmitters() const { return transmitters_; }
  // The last send or close error (diagnostics; takes a mutex: not for the loop thread).
  std::string last_error() const;
  const FeedbackSenderConfig& config() const { return config_; }

 private:
  void Run();
  bool Drain();  // false when the ring was empty
  void Process(const FeedbackSample& sample);
  void SetError(const std::string& error);

  FeedbackSenderConfig config_;
  std::vector<std::unique_ptr<CanTransmitter>> transmitters_;
  const FeedbackAlarmSource* alarms_;
  std::unique_ptr<Ring> ring_;
  FeedbackSample publish_scratch_;           // loop thread only
  std::unique_ptr<FeedbackSample> current_;  // sender thread only
  FeedbackScheduler scheduler_;
  std::array<TimedCanFrame, FeedbackScheduler::kMaxFramesPerSample> due_{};
  std::atomic<bool> stop_{false};
  bool stopped_ = false;
  bool close_ok_ = true;
  std::thread thread_;
  std::atomic<std::uint64_t> samples_{0};
  std::array<std::atomic<std::uint64_t>, kFeedbackFrameCount> frames_{};
  std::atomic<std::uint64_t> send_errors_{0};
  mutable std::mutex error_mutex_;
  std::string last_error_;
};

}  // namespace liftsim::io
