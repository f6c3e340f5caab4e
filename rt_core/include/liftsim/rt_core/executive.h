#pragma once
// The real-time executive: a fixed-step loop on its own thread, paced with
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) in realtime mode, or as fast as possible in fast
// mode. It exchanges data with other threads only through InputProvider and OutputSink objects,
// whose methods run on the loop thread and must be lock-free, allocation-free and non-blocking.

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/rt_core/inputs.h"
#include "liftsim/rt_core/latency_histogram.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/outputs.h"
#include "liftsim/rt_core/state.h"
#include "liftsim/rt_core/workspace.h"

namespace liftsim {

enum class RunMode { kRealtime, kFast };

const char* RunModeName(RunMode mode);

// Called on the loop thread at the start of each step; writes the commands for this step into
// *inputs (which holds the previous step's values on entry).
class InputProvider {
 public:
  virtual ~InputProvider() = default;
  virtual void Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept = 0;
};

// What a sink sees of one step.
struct Snapshot {
  Outputs outputs;
  std::int64_t overruns = 0;
  double step_cost_ns = 0.0;  // cost of this step (Step() only)
};

// Receives every `decimation`-th step's snapshot on the loop thread. Publish() must not block: it
// returns false when it could not take the snapshot (a full ring). A lossless sink in fast mode
// makes the loop wait and retry (fast mode is not real-time, and CSV output must be complete); in
// realtime mode the snapshot is dropped and counted.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual bool Publish(const Snapshot& snapshot) noexcept = 0;
};

struct ExecutiveConfig {
  RunMode mode = RunMode::kRealtime;
  std::int64_t max_steps = -1;  // stop after this many steps; -1 runs until RequestStop()
  // Realtime mode: try SCHED_FIFO at this priority (0: do not try), lock memory (mlockall) and
  // pin the loop thread to the last CPU. What is not permitted is reported and the run goes on.
  int fifo_priority = 80;
};

struct ExecutiveReport {
  std::int64_t steps = 0;
  double simulated_time_s = 0.0;
  double wall_time_s = 0.0;
  std::int64_t overruns = 0;           // steps that started after their deadline + one period
  std::int64_t dropped_snapshots = 0;  // sink refusals in realtime mode
  LatencyStats step_cost;              // of Step() alone [ns]
  LatencyStats wakeup_latency;         // realtime mode: actual minus planned wake-up [ns]
  std::string scheduling;              // what the loop thread got, e.g. "SCHED_FIFO 80, ..."
};

class Executive {
 public:
  Executive(const Model& model, const State& initial, ExecutiveConfig config);
  ~Executive();
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  // Configuration, before Start().
  void AddInputProvider(InputProvider* provider);
  void AddSink(OutputSink* sink, std::int64_t decimation, bool lossless);

  void Start();
  void RequestStop() noexcept;
  void Join();
  bool finished() const noexcept { return finished_.load(std::memory_order_acquire); }

  // Live counters, readable from any thread.
  std::int64_t current_step() const noexcept { return step_.load(std::memory_order_relaxed); }
  std::int64_t overruns() const noexcept { return overruns_.load(std::memory_order_relaxed); }

  // After Join(): the final state and the run report.
  const State& final_state() const { return state_; }
  ExecutiveReport Report() const;

 private:
  struct SinkEntry {
    OutputSink* sink;
    std::int64_t decimation;
    bool lossless;
  };
  void Run() noexcept;
  void SetUpRealtimeThread();
  void PublishToSinks(const Snapshot& snapshot) noexcept;

  const Model& model_;
  ExecutiveConfig config_;
  State state_;
  Inputs inputs_;
  Outputs outputs_;
  Workspace workspace_;
  Snapshot snapshot_;
  std::vector<InputProvider*> providers_;
  std::vector<SinkEntry> sinks_;
  LatencyHistogram step_cost_hist_;
  LatencyHistogram wakeup_hist_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> finished_{false};
  std::atomic<std::int64_t> step_{0};
  std::atomic<std::int64_t> overruns_{0};
  std::int64_t dropped_ = 0;
  double wall_time_s_ = 0.0;
  std::string scheduling_;
  std::thread thread_;
};

}  // namespace liftsim
