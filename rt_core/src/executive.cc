#include "liftsim/rt_core/executive.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "liftsim/rt_core/step.h"

namespace liftsim {
namespace {

std::int64_t MonotonicNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

timespec ToTimespec(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

// Absolute-time sleep: immune to the drift of relative sleeps; restarted after signals.
void SleepUntil(std::int64_t deadline_ns) noexcept {
  const timespec ts = ToTimespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace

const char* RunModeName(RunMode mode) {
  switch (mode) {
    case RunMode::kRealtime:
      return "realtime";
    case RunMode::kFast:
      return "fast";
  }
  return "unknown";
}

Executive::Executive(const Model& model, const State& initial, ExecutiveConfig config)
    : model_(model), config_(config), state_(initial), workspace_(MakeWorkspace(model)) {}

Executive::~Executive() {
  RequestStop();
  Join();
}

void Executive::AddInputProvider(InputProvider* provider) {
  providers_.push_back(provider);
}

void Executive::AddSink(OutputSink* sink, std::int64_t decimation, bool lossless) {
  sinks_.push_back({sink, decimation < 1 ? 1 : decimation, lossless});
}

void Executive::Start() {
  thread_ = std::thread([this] { Run(); });
}

void Executive::RequestStop() noexcept {
  stop_requested_.store(true, std::memory_order_release);
}

void Executive::Join() {
  if (thread_.joinable()) thread_.join();
}

void Executive::PublishToSinks(const Snapshot& snapshot) noexcept {
  for (const SinkEntry& entry : sinks_) {
    if (snapshot.outputs.step % entry.decimation != 0) continue;
    if (entry.sink->Publish(snapshot)) continue;
    if (config_.mode == RunMode::kFast && entry.lossless) {
      // Fast mode is not real-time: wait for a lossless consumer rather than lose data.
      while (!entry.sink->Publish(snapshot)) {
        if (stop_requested_.load(std::memory_order_acquire)) return;
        sched_yield();
      }
    } else {
      ++dropped_;
    }
  }
}

// Before the loop starts (allocation is still allowed here): real-time scheduling, locked memory
// and a pinned CPU where the system permits them.
void Executive::SetUpRealtimeThread() {
  if (config_.mode != RunMode::kRealtime || config_.fifo_priority <= 0) {
    scheduling_ = "SCHED_OTHER (not requested)";
    return;
  }
  sched_param param{};
  param.sched_priority = config_.fifo_priority;
  const int sched_err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  scheduling_ = sched_err == 0 ? "SCHED_FIFO " + std::to_string(config_.fifo_priority)
                               : std::string("SCHED_OTHER (SCHED_FIFO not permitted: ") +
                                     std::strerror(sched_err) + ")";
  scheduling_ += mlockall(MCL_CURRENT | MCL_FUTURE) == 0
                     ? ", memory locked"
                     : std::string(", memory not locked (") + std::strerror(errno) + ")";
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpus > 1) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<int>(cpus - 1), &set);
    const int aff_err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    scheduling_ += aff_err == 0 ? ", pinned to CPU " + std::to_string(cpus - 1)
                                : std::string(", not pinned (") + std::strerror(aff_err) + ")";
  }
}

// The loop: wake at t0 + n * dt (realtime) -> poll inputs -> Step -> publish.
void Executive::Run() noexcept {
  try {
    SetUpRealtimeThread();
  } catch (...) {
    scheduling_ = "unknown";
  }
  const auto period_ns = static_cast<std::int64_t>(std::llround(model_.dt_s * 1e9));
  CalcOutputs(model_, state_, inputs_, &outputs_, &workspace_);
  snapshot_.outputs = outputs_;
  PublishToSinks(snapshot_);

  const std::int64_t start_ns = MonotonicNs();
  std::int64_t next_wakeup_ns = start_ns;
  std::int64_t steps_done = 0;
  while (!stop_requested_.load(std::memory_order_acquire)) {
    if (config_.max_steps >= 0 && steps_done >= config_.max_steps) break;
    if (config_.mode == RunMode::kRealtime) {
      next_wakeup_ns += period_ns;
      SleepUntil(next_wakeup_ns);
      const std::int64_t late_ns = MonotonicNs() - next_wakeup_ns;
      wakeup_hist_.Record(late_ns);
      if (late_ns > period_ns) {
        // Overrun: count it and skip the missed ticks (the simulation stays on a step grid, the
        // wall clock is re-anchored). Catch-up policies come with the executive issue.
        overruns_.fetch_add(1, std::memory_order_relaxed);
        next_wakeup_ns += (late_ns / period_ns) * period_ns;
      }
    }
    const double time_s = static_cast<double>(state_.step) * model_.dt_s;
    inputs_.step = state_.step;
    for (InputProvider* provider : providers_)
      provider->Poll(state_.step, time_s, &inputs_);

    const std::int64_t t0 = MonotonicNs();
    Step(model_, inputs_, &state_, &outputs_, &workspace_);
    const std::int64_t cost_ns = MonotonicNs() - t0;
    step_cost_hist_.Record(cost_ns);

    snapshot_.outputs = outputs_;
    snapshot_.overruns = overruns_.load(std::memory_order_relaxed);
    snapshot_.step_cost_ns = static_cast<double>(cost_ns);
    PublishToSinks(snapshot_);
    ++steps_done;
    step_.store(state_.step, std::memory_order_relaxed);
  }
  wall_time_s_ = static_cast<double>(MonotonicNs() - start_ns) * 1e-9;
  finished_.store(true, std::memory_order_release);
}

ExecutiveReport Executive::Report() const {
  ExecutiveReport r;
  r.steps = step_cost_hist_.count();
  r.simulated_time_s = static_cast<double>(state_.step) * model_.dt_s;
  r.wall_time_s = wall_time_s_;
  r.overruns = overruns_.load(std::memory_order_relaxed);
  r.dropped_snapshots = dropped_;
  r.step_cost = step_cost_hist_.Stats();
  r.wakeup_latency = wakeup_hist_.Stats();
  r.scheduling = scheduling_;
  return r;
}

}  // namespace liftsim
