// Fuzz target: CanCommandInput (io/can_command_input.h), the joystick frames -> crane command
// path of the real-time loop, fed from a LogFrameSource (io/frame_source.h) with arbitrary frames
// under an arbitrary valid configuration: axes bound to BJM, EJM1 or DBC-profile signals with any
// gain, deadband, response curve and source address; e-stop, deadman and toggle buttons; any
// watchdog timeout, crane index, frame budget per step and step period.
// Invariants, after every Poll:
// - commands never leave their limits: slew, luff, hoist, jib, travel and trolley finite, in
//   [-1, 1], never -0.0; an unbound jib, travel or trolley is left as it was;
// - an axis moves only while its message is live: a frame of it (J1939 PGN or 11-bit id, source
//   address, DLC) was consumed less than the watchdog timeout ago; all axes are 0 while a
//   watchdog has tripped, the e-stop is latched, or a required deadman is not held; the command's
//   e-stop is the latch when the e-stop is bound;
// - other cranes are untouched; with a crane index out of range no crane is written;
// - at most max_frames_per_step frames are consumed, in log order, each due; fewer only when the
//   next frame is not due yet; the counters add up (consumed = decoded + ignored + unexpected
//   source + bad length).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "liftsim/io/can_command_input.h"
#include "liftsim/io/dbc.h"
#include "liftsim/io/frame_source.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/joystick_mapping.h"
#include "liftsim/rt_core/capacity.h"

namespace {

using namespace liftsim;
using namespace liftsim::io;
using liftsim::fuzz::FuzzBytes;

constexpr std::array<std::uint32_t, 4> kPgns{kPgnBjm1, kPgnBjm2, kPgnBjm3, kPgnEjm1};
constexpr double kSentinel = 0.25;

const DbcDatabase& Database() {
  static const DbcLoadResult dbc = LoadDbcFile(LIFTSIM_DBC_FILE);
  FUZZ_CHECK(dbc.ok());
  return dbc.database;
}

int PickSourceAddress(FuzzBytes* in) {
  const std::uint8_t pick = in->U8();
  return pick < 128 ? kAnySourceAddress : static_cast<int>(pick % 4);  // joysticks at 0..3
}

AxisBinding PickAxis(FuzzBytes* in) {
  AxisBinding b;
  const std::uint8_t kind = in->U8();
  switch (kind % 8) {
    case 0:
      return b;  // unbound
    case 1:
    case 2:
    case 3:
      b.profile = JoystickProfile::kBjm;
      b.pgn = kPgns[kind % 3];
      b.axis = (kind & 0x10) != 0 ? JoystickAxis::kX : JoystickAxis::kY;
      break;
    case 4:
    case 5:
      b.profile = JoystickProfile::kEjm;
      b.pgn = kPgnEjm1;
      b.axis = static_cast<JoystickAxis>((kind >> 4) % 3);
      break;
    default: {
      // A DBC-profile axis on one of the BJM/EJM position signals of io/dbc/liftsim.dbc.
      static const char* const kSignals[4][2] = {{"BJM1", "Js1XPosition"},
                                                 {"BJM1", "Js1YPosition"},
                                                 {"BJM2", "Js2YPosition"},
                                                 {"EJM1", "Ej1ThetaPosition"}};
      const auto& s = kSignals[(kind >> 4) % 4];
      b.profile = JoystickProfile::kDbc;
      b.dbc.message = s[0];
      b.dbc.signal = s[1];
      b.dbc.neutral = static_cast<double>(in->Range(0, 100));
      b.dbc.full = static_cast<double>(in->Range(0, 100));
      break;
    }
  }
  switch (in->U8() % 4) {
    case 0:
      b.gain = -1.0;
      break;
    case 1:
      b.gain = 1.0;
      break;
    case 2:
      b.gain = static_cast<double>(in->Range(-1000, 1000)) / 100.0;
      break;
    default:
      b.gain = in->RawDouble();
      if (!std::isfinite(b.gain)) b.gain = -1.0;
      break;
  }
  b.deadband = in->Bool() ? 0.02 : in->Unit();
  switch (in->U8() % 3) {
    case 0:
      break;
    case 1:
      b.curve = {ResponseCurveKind::kExpo, in->Unit()};
      break;
    default:
      b.curve = {ResponseCurveKind::kPower, 10.0 * (1.0 - in->Unit())};
      break;
  }
  b.source_address = PickSourceAddress(in);
  return b;
}

ButtonBinding PickButton(FuzzBytes* in) {
  ButtonBinding b;
  const std::uint8_t kind = in->U8();
  if (kind % 2 == 0) return b;  // unbound
  b.pgn = kPgns[(kind >> 1) % 3];
  b.button = 1 + (kind >> 3) % 12;
  b.source_address = PickSourceAddress(in);
  return b;
}

TimedCanFrame PickFrame(FuzzBytes* in, std::int64_t* time_ns) {
  TimedCanFrame t;
  const std::uint8_t kind = in->U8();
  const std::uint32_t pgn = kind % 8 < 4 ? kPgns[kind % 4] : (in->U32() & 0x3FFFF);
  const std::uint8_t sa = in->U8() % 8;  // 0..3 are the configured joysticks
  t.frame.id = J1939Id(static_cast<std::uint8_t>(kind >> 5), pgn, sa, in->U8());
  const std::uint8_t flags = in->U8();
  // Mostly well-formed J1939 frames; some standard, remote, error or short ones.
  t.frame.extended = (flags & 0x07) != 0;
  t.frame.remote = (flags & 0x38) == 0x08;
  t.frame.error = (flags & 0x38) == 0x10;
  t.frame.dlc = (flags & 0xC0) != 0 ? 8 : static_cast<std::uint8_t>(in->U8() % 9);
  if (!t.frame.extended) t.frame.id &= kCanSffMask;
  for (auto& b : t.frame.data)
    b = in->U8();
  *time_ns += in->Range(0, 60'000'000);  // up to 60 ms between frames
  t.time_ns = *time_ns;
  return t;
}

// Which frames feed an axis's message (as can_command_input.h describes the matching).
struct MessageKey {
  bool extended = true;
  std::uint32_t pgn = 0;
  std::uint32_t std_id = 0;
  int dlc = 8;
  int source_address = kAnySourceAddress;

  bool Matches(const CanFrame& f) const {
    if (f.remote || f.error || f.extended != extended) return false;
    if (extended ? !J1939MatchesPgn(f.id, pgn) : f.id != std_id) return false;
    if (extended && source_address != kAnySourceAddress &&
        source_address != static_cast<int>(J1939SourceAddress(f.id))) {
      return false;
    }
    return f.dlc == dlc;
  }
};

MessageKey KeyOf(const AxisBinding& b) {
  MessageKey k;
  k.source_address = b.source_address;
  if (b.profile == JoystickProfile::kDbc) {
    k.extended = b.dbc.ref.extended;
    k.pgn = k.extended ? J1939Pgn(b.dbc.ref.can_id) : 0;
    k.std_id = k.extended ? 0 : b.dbc.ref.can_id;
    k.dlc = b.dbc.ref.dlc;
  } else {
    k.pgn = b.pgn;
  }
  return k;
}

bool Ok(double v) {
  return liftsim::fuzz::InUnitInterval(v) && !(v == 0.0 && std::signbit(v));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzBytes in(data, size);

  CanCommandInputConfig config;
  JoystickMapping& mapping = config.mapping;
  mapping.slew = PickAxis(&in);
  mapping.luff = PickAxis(&in);
  mapping.hoist = PickAxis(&in);
  mapping.jib = PickAxis(&in);
  mapping.travel = PickAxis(&in);
  mapping.trolley = PickAxis(&in);
  mapping.emergency_stop = PickButton(&in);
  mapping.deadman = PickButton(&in);
  mapping.ahc_toggle = PickButton(&in);
  mapping.constant_tension_toggle = PickButton(&in);
  mapping.deadman_required = IsBound(mapping.deadman) && in.Bool();
  if (!ResolveDbcBindings(Database(), &mapping).empty()) return 0;
  if (!CheckJoystickMapping(mapping).empty()) return 0;  // e.g. DBC neutral == full
  config.watchdog_timeout_ns = in.Bool() ? kDefaultWatchdogTimeoutNs : in.Range(1, 1'000'000'000);
  const std::uint8_t crane_pick = in.U8();
  config.crane_index =
      crane_pick < 240 ? crane_pick % kMaxCranes : (crane_pick % 2 == 0 ? -1 : kMaxCranes);
  config.max_frames_per_step = static_cast<int>(in.Range(1, 300));
  config.step_period_ns = in.Bool() ? in.Range(1, 100'000'000) : 0;
  const double dt_s = 0.001 * static_cast<double>(in.Range(1, 100));  // when step_period_ns is 0
  const int steps = static_cast<int>(in.Range(1, 200));

  std::vector<TimedCanFrame> frames;
  std::int64_t time_ns = static_cast<std::int64_t>(in.U32()) * 1000;
  while (in.remaining() >= 14 && frames.size() < 1000)
    frames.push_back(PickFrame(&in, &time_ns));

  auto consumed = std::make_unique<ConsumedCanRing>();
  LogFrameSource source(frames);
  CanCommandInput input(&source, config, consumed.get());

  constexpr std::size_t kAxes = 6;
  const AxisBinding* axes[kAxes] = {&mapping.slew, &mapping.luff,   &mapping.hoist,
                                    &mapping.jib,  &mapping.travel, &mapping.trolley};
  std::array<MessageKey, kAxes> keys;
  std::array<bool, kAxes> fed{};
  std::array<std::int64_t, kAxes> last_fed_ns{};
  for (std::size_t a = 0; a < kAxes; ++a)
    keys[a] = KeyOf(*axes[a]);

  Inputs inputs;
  for (CraneCommand& c : inputs.cranes)
    c.slew = c.luff = c.hoist = c.jib = c.travel = c.trolley = kSentinel;
  std::size_t next_frame = 0;
  std::uint64_t total_consumed = 0;
  const std::int64_t first_ns = frames.empty() ? 0 : frames.front().time_ns;

  for (std::int64_t step = 0; step < steps; ++step) {
    const double time_s = static_cast<double>(step) * dt_s;
    const std::int64_t now_ns = config.step_period_ns > 0
                                    ? step * config.step_period_ns
                                    : static_cast<std::int64_t>(std::llround(time_s * 1e9));
    FUZZ_CHECK(input.StepTimeNs(step, time_s) == now_ns);
    const Inputs before = inputs;
    input.Poll(step, time_s, &inputs);

    // The frames this step consumed: in log order, due, within the budget.
    int this_step = 0;
    ConsumedCanFrame c;
    while (consumed->TryPop(&c)) {
      FUZZ_CHECK(c.step == step);
      FUZZ_CHECK(next_frame < frames.size() && c.frame == frames[next_frame]);
      FUZZ_CHECK(c.frame.time_ns - first_ns <= now_ns);
      ++next_frame;
      ++this_step;
      for (std::size_t a = 0; a < kAxes; ++a) {
        if (IsBound(*axes[a]) && keys[a].Matches(c.frame.frame)) {
          fed[a] = true;
          last_fed_ns[a] = now_ns;
        }
      }
    }
    total_consumed += static_cast<std::uint64_t>(this_step);
    FUZZ_CHECK(this_step <= config.max_frames_per_step);
    if (this_step < config.max_frames_per_step && next_frame < frames.size()) {
      FUZZ_CHECK(frames[next_frame].time_ns - first_ns > now_ns);  // the next one is not due
    }

    const CanCommandInputCounters k = input.counters();
    FUZZ_CHECK(k.frames_consumed == total_consumed);
    FUZZ_CHECK(k.frames_consumed ==
               k.frames_decoded + k.frames_ignored + k.unexpected_source + k.bad_length);
    FUZZ_CHECK(k.recorder_overflows == 0);

    const bool in_range = config.crane_index >= 0 && config.crane_index < kMaxCranes;
    for (int crane = 0; crane < kMaxCranes; ++crane) {
      const CraneCommand& now = inputs.cranes[static_cast<std::size_t>(crane)];
      const CraneCommand& was = before.cranes[static_cast<std::size_t>(crane)];
      if (!in_range || crane != config.crane_index) {
        FUZZ_CHECK(now.slew == was.slew && now.luff == was.luff && now.hoist == was.hoist &&
                   now.jib == was.jib && now.travel == was.travel && now.trolley == was.trolley &&
                   now.emergency_stop == was.emergency_stop && now.deadman == was.deadman &&
                   now.ahc_enabled == was.ahc_enabled &&
                   now.constant_tension_enabled == was.constant_tension_enabled &&
                   now.mops_triggered == was.mops_triggered);
        continue;
      }
      const double commands[kAxes] = {now.slew, now.luff,   now.hoist,
                                      now.jib,  now.travel, now.trolley};
      const double previous[kAxes] = {was.slew, was.luff,   was.hoist,
                                      was.jib,  was.travel, was.trolley};
      const bool stopped = k.watchdog_tripped || k.emergency_stop_latched ||
                           (mapping.deadman_required && !k.deadman_held);
      for (std::size_t a = 0; a < kAxes; ++a) {
        if (a >= 3 && !IsBound(*axes[a])) {
          // An unbound jib, travel or trolley is left to other providers.
          FUZZ_CHECK(commands[a] == previous[a]);
          continue;
        }
        FUZZ_CHECK(Ok(commands[a]));
        const bool live =
            IsBound(*axes[a]) && fed[a] && now_ns - last_fed_ns[a] < config.watchdog_timeout_ns;
        if (!live || stopped) FUZZ_CHECK(commands[a] == 0.0);
      }
      if (IsBound(mapping.emergency_stop)) {
        FUZZ_CHECK(now.emergency_stop == k.emergency_stop_latched);
      }
    }
  }
  return 0;
}
