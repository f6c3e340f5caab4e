#include "liftsim/io/can_command_input.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/joystick/ejm.h"
#include "liftsim/rt_core/capacity.h"

namespace liftsim::io {
namespace {

// Axis indices (the order of the constructor's list).
constexpr int kJibAxis = 3;
constexpr int kTravelAxis = 4;
constexpr int kTrolleyAxis = 5;

constexpr int kEstop = 0;
constexpr int kDeadman = 1;
constexpr int kAhc = 2;
constexpr int kConstantTension = 3;
constexpr int kMops = 4;

}  // namespace

CanCommandInput::CanCommandInput(FrameSource* source, CanCommandInputConfig config,
                                 ConsumedCanRing* consumed)
    : source_(source), config_(std::move(config)), consumed_(consumed) {
  if (config_.max_frames_per_step < 1) config_.max_frames_per_step = 1;
  JoystickMapping& m = config_.mapping;
  AxisBinding* axes[kAxes] = {&m.slew, &m.luff, &m.hoist, &m.jib, &m.travel, &m.trolley};
  for (int i = 0; i < kAxes; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    axes_[k] = nullptr;
    axis_message_[k] = -1;
    if (!IsBound(*axes[i])) continue;
    axes_[k] = axes[i];
    axis_message_[k] =
        AddMessage(axes[i]->profile, axes[i]->pgn, axes[i]->dbc, axes[i]->source_address);
  }
  ButtonBinding* buttons[kButtons] = {&m.emergency_stop, &m.deadman, &m.ahc_toggle,
                                      &m.constant_tension_toggle, &m.mops_toggle};
  for (int i = 0; i < kButtons; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    buttons_[k] = nullptr;
    button_message_[k] = -1;
    previous_button_[k] = ButtonRead::kUnknown;
    if (!IsBound(*buttons[i])) continue;
    buttons_[k] = buttons[i];
    button_message_[k] = AddMessage(buttons[i]->profile, buttons[i]->pgn, buttons[i]->dbc,
                                    buttons[i]->source_address);
  }
}

int CanCommandInput::AddMessage(JoystickProfile profile, std::uint32_t pgn, const DbcBinding& dbc,
                                int source_address) {
  Message key;
  key.profile = profile;
  key.source_address = source_address;
  if (profile == JoystickProfile::kDbc) {
    key.extended = dbc.ref.extended;
    key.pgn = dbc.ref.extended ? J1939Pgn(dbc.ref.can_id) : 0;
    key.std_id = dbc.ref.extended ? 0 : dbc.ref.can_id;
    key.dlc = dbc.ref.dlc;
    if (!key.extended) key.source_address = kAnySourceAddress;  // 11-bit ids carry none
  } else {
    key.pgn = pgn;
  }
  for (int i = 0; i < message_count_; ++i) {
    const Message& m = messages_[static_cast<std::size_t>(i)];
    if (m.profile == key.profile && m.extended == key.extended && m.pgn == key.pgn &&
        m.std_id == key.std_id && m.dlc == key.dlc && m.source_address == key.source_address) {
      return i;
    }
  }
  // At most kAxes + kButtons bindings, so there is always room.
  key.watchdog = Watchdog(config_.watchdog_timeout_ns);
  messages_[static_cast<std::size_t>(message_count_)] = key;
  return message_count_++;
}

std::int64_t CanCommandInput::StepTimeNs(std::int64_t step, double time_s) const noexcept {
  if (config_.step_period_ns > 0) return step * config_.step_period_ns;
  return static_cast<std::int64_t>(std::llround(time_s * 1e9));
}

void CanCommandInput::Consume(const TimedCanFrame& timed, std::int64_t now_ns) noexcept {
  frames_consumed_.fetch_add(1, std::memory_order_relaxed);
  const CanFrame& frame = timed.frame;
  bool id_match = false;
  bool source_match = false;
  bool used = false;
  if (!frame.remote && !frame.error) {
    for (int i = 0; i < message_count_; ++i) {
      Message& m = messages_[static_cast<std::size_t>(i)];
      if (m.extended != frame.extended) continue;
      if (m.extended ? !J1939MatchesPgn(frame.id, m.pgn) : frame.id != m.std_id) continue;
      id_match = true;
      if (m.source_address != kAnySourceAddress &&
          m.source_address != static_cast<int>(J1939SourceAddress(frame.id))) {
        continue;
      }
      source_match = true;
      if (frame.dlc != m.dlc) continue;  // counted below, the payload is left as it was
      if (m.fresh) frames_superseded_.fetch_add(1, std::memory_order_relaxed);
      m.data = frame.data;
      m.fresh = true;
      m.watchdog.Feed(now_ns);
      used = true;
    }
  }
  if (used) {
    frames_decoded_.fetch_add(1, std::memory_order_relaxed);
  } else if (!id_match) {
    frames_ignored_.fetch_add(1, std::memory_order_relaxed);
  } else if (!source_match) {
    unexpected_source_.fetch_add(1, std::memory_order_relaxed);
  } else {
    bad_length_.fetch_add(1, std::memory_order_relaxed);
  }
}

bool CanCommandInput::ReadAxis(int i, double* stick) const noexcept {
  *stick = 0.0;
  const AxisBinding& b = *axes_[static_cast<std::size_t>(i)];
  const Message& m =
      messages_[static_cast<std::size_t>(axis_message_[static_cast<std::size_t>(i)])];
  if (!m.watchdog.live()) return false;
  switch (b.profile) {
    case JoystickProfile::kBjm: {
      const BjmFields f = UnpackBjm(m.data);
      return InterpretBjmAxis(b.axis == JoystickAxis::kX ? f.x : f.y, stick);
    }
    case JoystickProfile::kEjm: {
      const EjmFields f = UnpackEjm(m.data);
      const BjmAxisFields& a =
          b.axis == JoystickAxis::kX ? f.x : (b.axis == JoystickAxis::kY ? f.y : f.theta);
      return InterpretBjmAxis(a, stick);
    }
    case JoystickProfile::kDbc: {
      double physical = 0.0;
      if (!DecodeDbcField(b.dbc.field, m.data, &physical)) return false;
      *stick = std::clamp((physical - b.dbc.neutral) / (b.dbc.full - b.dbc.neutral), -1.0, 1.0);
      return true;
    }
  }
  return false;
}

CanCommandInput::ButtonRead CanCommandInput::ReadButton(int i) const noexcept {
  const ButtonBinding* b = buttons_[static_cast<std::size_t>(i)];
  if (b == nullptr) return ButtonRead::kUnknown;
  const Message& m =
      messages_[static_cast<std::size_t>(button_message_[static_cast<std::size_t>(i)])];
  if (!m.watchdog.live()) return ButtonRead::kUnknown;
  if (b->profile == JoystickProfile::kDbc) {
    double physical = 0.0;
    std::int64_t raw = 0;
    if (!DecodeDbcField(b->dbc.field, m.data, &physical, &raw)) return ButtonRead::kUnknown;
    return raw == b->dbc.pressed_raw ? ButtonRead::kPressed : ButtonRead::kReleased;
  }
  switch (BjmButtonStatus(m.data, b->button)) {
    case kStatusOn:
      return ButtonRead::kPressed;
    case kStatusOff:
      return ButtonRead::kReleased;
    default:
      return ButtonRead::kUnknown;  // error, not available: neither pressed nor released
  }
}

void CanCommandInput::Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept {
  const std::int64_t now_ns = StepTimeNs(step, time_s);

  // 1. Drain, bounded.
  TimedCanFrame timed;
  std::int64_t monotonic_ns = 0;  // read once per step, at the first frame (vDSO clocks)
  std::int64_t realtime_ns = 0;
  for (int n = 0; n < config_.max_frames_per_step && source_->Next(now_ns, &timed); ++n) {
    if (config_.measure_latency) {
      if (n == 0) {
        timespec ts{};
        clock_gettime(CLOCK_MONOTONIC, &ts);
        monotonic_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
        clock_gettime(CLOCK_REALTIME, &ts);
        realtime_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
      }
      const std::int64_t latency = timed.kernel_time_ns != 0 ? realtime_ns - timed.kernel_time_ns
                                                             : monotonic_ns - timed.time_ns;
      latency_.Record(std::max<std::int64_t>(latency, 0));
    }
    Consume(timed, now_ns);
    if (consumed_ != nullptr && !consumed_->TryPush(ConsumedCanFrame{timed, step})) {
      recorder_overflows_.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // Watchdogs. A new trip disarms every axis and forgets the button states (a button held
  // through a loss must not toggle when the frames return).
  bool any_tripped = false;
  bool new_trip = false;
  std::uint64_t trips = 0;
  for (int i = 0; i < message_count_; ++i) {
    Message& m = messages_[static_cast<std::size_t>(i)];
    m.watchdog.Update(now_ns);
    m.fresh = false;
    any_tripped = any_tripped || m.watchdog.tripped();
    new_trip = new_trip || m.watchdog.trip_count() != m.trips_seen;
    m.trips_seen = m.watchdog.trip_count();
    trips += static_cast<std::uint64_t>(m.watchdog.trip_count());
  }
  if (new_trip) {
    armed_.fill(false);
    previous_button_.fill(ButtonRead::kUnknown);
  }

  // 2./3. Buttons, then the axes under the safety rules.
  std::array<ButtonRead, kButtons> button{};
  for (int i = 0; i < kButtons; ++i)
    button[static_cast<std::size_t>(i)] = ReadButton(i);
  if (button[kEstop] == ButtonRead::kPressed && !estop_latched_) {
    estop_latched_ = true;
    emergency_stops_.fetch_add(1, std::memory_order_relaxed);
  }
  const bool deadman_held = button[kDeadman] == ButtonRead::kPressed;
  const bool deadman_ok = !config_.mapping.deadman_required || deadman_held;
  const bool motion_allowed = !any_tripped && deadman_ok && !estop_latched_;

  std::array<double, kAxes> out{};
  bool all_neutral = true;  // every bound axis valid and at neutral (for the e-stop reset)
  bool holding = false;     // a deflected axis held at 0
  for (int i = 0; i < kAxes; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (axes_[k] == nullptr) continue;
    double stick = 0.0;
    const bool valid = ReadAxis(i, &stick);
    const bool at_neutral = valid && !(std::fabs(stick) > axes_[k]->deadband);
    all_neutral = all_neutral && at_neutral;
    if (!valid || !motion_allowed) {
      armed_[k] = false;
    } else if (at_neutral) {
      armed_[k] = true;
    }
    if (armed_[k] && motion_allowed) {
      out[k] = ShapeAxis(*axes_[k], stick);
    } else {
      holding = holding || (valid && !at_neutral);
    }
  }
  // The deliberate e-stop reset: button seen released and every axis seen at neutral.
  if (estop_latched_ && button[kEstop] == ButtonRead::kReleased && all_neutral) {
    estop_latched_ = false;
  }
  // Toggles on a press (released -> pressed).
  if (previous_button_[kAhc] == ButtonRead::kReleased && button[kAhc] == ButtonRead::kPressed) {
    ahc_enabled_ = !ahc_enabled_;
  }
  if (previous_button_[kConstantTension] == ButtonRead::kReleased &&
      button[kConstantTension] == ButtonRead::kPressed) {
    constant_tension_enabled_ = !constant_tension_enabled_;
  }
  if (previous_button_[kMops] == ButtonRead::kReleased && button[kMops] == ButtonRead::kPressed) {
    mops_triggered_ = !mops_triggered_;
  }
  previous_button_ = button;

  watchdog_trips_.store(trips, std::memory_order_relaxed);
  watchdog_tripped_.store(any_tripped, std::memory_order_relaxed);
  neutral_hold_.store(any_tripped || estop_latched_ || holding, std::memory_order_relaxed);
  estop_latched_flag_.store(estop_latched_, std::memory_order_relaxed);
  deadman_held_.store(deadman_held, std::memory_order_relaxed);

  // 4. Write this crane's command.
  if (config_.crane_index < 0 || config_.crane_index >= kMaxCranes) return;
  CraneCommand& command = inputs->cranes[static_cast<std::size_t>(config_.crane_index)];
  command.slew = out[0];
  command.luff = out[1];
  command.hoist = out[2];
  if (axes_[kJibAxis] != nullptr) command.jib = out[kJibAxis];
  if (axes_[kTravelAxis] != nullptr) command.travel = out[kTravelAxis];
  if (axes_[kTrolleyAxis] != nullptr) command.trolley = out[kTrolleyAxis];
  if (buttons_[kEstop] != nullptr) command.emergency_stop = estop_latched_;
  if (buttons_[kDeadman] != nullptr) command.deadman = deadman_held;
  if (buttons_[kAhc] != nullptr) command.ahc_enabled = ahc_enabled_;
  if (buttons_[kConstantTension] != nullptr) {
    command.constant_tension_enabled = constant_tension_enabled_;
  }
  if (buttons_[kMops] != nullptr) command.mops_triggered = mops_triggered_;
}

CanCommandInputCounters CanCommandInput::counters() const noexcept {
  CanCommandInputCounters c;
  c.frames_consumed = frames_consumed_.load(std::memory_order_relaxed);
  c.frames_decoded = frames_decoded_.load(std::memory_order_relaxed);
  c.frames_ignored = frames_ignored_.load(std::memory_order_relaxed);
  c.unexpected_source = unexpected_source_.load(std::memory_order_relaxed);
  c.bad_length = bad_length_.load(std::memory_order_relaxed);
  c.frames_superseded = frames_superseded_.load(std::memory_order_relaxed);
  c.watchdog_trips = watchdog_trips_.load(std::memory_order_relaxed);
  c.emergency_stops = emergency_stops_.load(std::memory_order_relaxed);
  c.watchdog_tripped = watchdog_tripped_.load(std::memory_order_relaxed);
  c.neutral_hold = neutral_hold_.load(std::memory_order_relaxed);
  c.emergency_stop_latched = estop_latched_flag_.load(std::memory_order_relaxed);
  c.deadman_held = deadman_held_.load(std::memory_order_relaxed);
  c.recorder_overflows = recorder_overflows_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace liftsim::io
