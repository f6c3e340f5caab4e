#include "liftsim/io/can_command_input.h"

#include <cmath>

#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"
#include "liftsim/rt_core/capacity.h"

namespace liftsim::io {
namespace {

bool Binds(const JoystickMapping& m, std::uint32_t pgn) {
  return m.slew.pgn == pgn || m.luff.pgn == pgn || m.hoist.pgn == pgn;
}

}  // namespace

CanCommandInput::CanCommandInput(FrameSource* source, CanCommandInputConfig config,
                                 ConsumedCanRing* consumed)
    : source_(source), config_(config), consumed_(consumed) {
  const std::uint32_t pgns[kMessages] = {kPgnBjm1, kPgnBjm2, kPgnBjm3};
  for (int i = 0; i < kMessages; ++i) {
    Message& m = messages_[static_cast<std::size_t>(i)];
    m.pgn = pgns[i];
    m.used = Binds(config_.mapping, m.pgn);
    m.watchdog = Watchdog(config_.watchdog_timeout_ns);
  }
  if (config_.max_frames_per_step < 1) config_.max_frames_per_step = 1;
}

std::int64_t CanCommandInput::StepTimeNs(std::int64_t step, double time_s) const noexcept {
  if (config_.step_period_ns > 0) return step * config_.step_period_ns;
  return static_cast<std::int64_t>(std::llround(time_s * 1e9));
}

void CanCommandInput::Consume(const TimedCanFrame& timed, std::int64_t now_ns) noexcept {
  frames_consumed_.fetch_add(1, std::memory_order_relaxed);
  const CanFrame& frame = timed.frame;
  if (!IsJ1939Frame(frame) ||
      !AcceptsSourceAddress(config_.mapping, J1939SourceAddress(frame.id))) {
    frames_ignored_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  for (Message& m : messages_) {
    if (!m.used || !J1939MatchesPgn(frame.id, m.pgn)) continue;
    if (DecodeBjm(frame, &m.reading) != BjmDecodeStatus::kOk) {
      // The reading is now "no motion"; the watchdog is not fed.
      wrong_length_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    m.watchdog.Feed(now_ns);
    frames_decoded_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  frames_ignored_.fetch_add(1, std::memory_order_relaxed);
}

double CanCommandInput::Axis(const AxisBinding& binding, bool all_neutral) const noexcept {
  if (all_neutral || binding.pgn == 0) return 0.0;
  for (const Message& m : messages_) {
    if (m.pgn == binding.pgn) {
      return m.watchdog.live() ? MapAxis(binding, config_.mapping.deadband, m.reading) : 0.0;
    }
  }
  return 0.0;
}

void CanCommandInput::Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept {
  const std::int64_t now_ns = StepTimeNs(step, time_s);
  TimedCanFrame timed;
  for (int n = 0; n < config_.max_frames_per_step && source_->Next(now_ns, &timed); ++n) {
    Consume(timed, now_ns);
    if (consumed_ != nullptr && !consumed_->TryPush(ConsumedCanFrame{timed, step})) {
      recorder_overflows_.fetch_add(1, std::memory_order_relaxed);
    }
  }

  bool any_tripped = false;
  std::uint64_t trips = 0;
  for (Message& m : messages_) {
    if (!m.used) continue;
    m.watchdog.Update(now_ns);
    any_tripped = any_tripped || m.watchdog.tripped();
    trips += static_cast<std::uint64_t>(m.watchdog.trip_count());
  }
  watchdog_trips_.store(trips, std::memory_order_relaxed);
  watchdog_tripped_.store(any_tripped, std::memory_order_relaxed);

  if (config_.crane_index < 0 || config_.crane_index >= kMaxCranes) return;
  CraneCommand& command = inputs->cranes[static_cast<std::size_t>(config_.crane_index)];
  command.slew = Axis(config_.mapping.slew, any_tripped);
  command.luff = Axis(config_.mapping.luff, any_tripped);
  command.hoist = Axis(config_.mapping.hoist, any_tripped);
}

CanCommandInputCounters CanCommandInput::counters() const noexcept {
  CanCommandInputCounters c;
  c.frames_consumed = frames_consumed_.load(std::memory_order_relaxed);
  c.frames_decoded = frames_decoded_.load(std::memory_order_relaxed);
  c.frames_ignored = frames_ignored_.load(std::memory_order_relaxed);
  c.wrong_length = wrong_length_.load(std::memory_order_relaxed);
  c.watchdog_trips = watchdog_trips_.load(std::memory_order_relaxed);
  c.watchdog_tripped = watchdog_tripped_.load(std::memory_order_relaxed);
  c.recorder_overflows = recorder_overflows_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace liftsim::io
