#include "liftsim/io/joystick_mapping.h"

#include <algorithm>
#include <cmath>

namespace liftsim::io {
namespace {

bool IsBjmPgn(std::uint32_t pgn) {
  return pgn == kPgnBjm1 || pgn == kPgnBjm2 || pgn == kPgnBjm3;
}

std::string CheckSourceAddress(int sa) {
  if (sa == kAnySourceAddress || (sa >= 0 && sa <= 255)) return "";
  return "source address must be 0..255 or any";
}

std::string CheckDbc(const DbcBinding& dbc) {
  if (!dbc.resolved) return "DBC message '" + dbc.message + "' not resolved (no DBC file given?)";
  return "";
}

std::string CheckAxis(const AxisBinding& b) {
  if (!IsBound(b)) return "";
  switch (b.profile) {
    case JoystickProfile::kBjm:
      if (!IsBjmPgn(b.pgn)) return "PGN must be BJM1, BJM2 or BJM3";
      if (b.axis == JoystickAxis::kTheta) return "a BJM has no theta axis (EJM1 has)";
      break;
    case JoystickProfile::kEjm:
      if (b.pgn != kPgnEjm1) return "the EJM profile needs PGN EJM1";
      break;
    case JoystickProfile::kDbc: {
      if (std::string e = CheckDbc(b.dbc); !e.empty()) return e;
      if (!std::isfinite(b.dbc.neutral) || !std::isfinite(b.dbc.full) ||
          b.dbc.full == b.dbc.neutral) {
        return "DBC axis: neutral and full must be finite and differ";
      }
      break;
    }
  }
  if (!std::isfinite(b.gain)) return "gain must be finite";
  if (!(b.deadband >= 0.0 && b.deadband < 1.0)) return "deadband must be in [0, 1)";
  if (const char* e = CheckResponseCurve(b.curve); *e != '\0') return e;
  return CheckSourceAddress(b.source_address);
}

std::string CheckButton(const ButtonBinding& b) {
  if (!IsBound(b)) return "";
  switch (b.profile) {
    case JoystickProfile::kBjm:
      if (!IsBjmPgn(b.pgn)) return "PGN must be BJM1, BJM2 or BJM3";
      if (b.button < 1 || b.button > 12) return "button must be 1..12";
      break;
    case JoystickProfile::kEjm:
      return "EJM1 has no buttons";
    case JoystickProfile::kDbc:
      if (std::string e = CheckDbc(b.dbc); !e.empty()) return e;
      break;
  }
  return CheckSourceAddress(b.source_address);
}

std::string Resolve(const DbcDatabase& db, DbcBinding* dbc) {
  const std::string e = ResolveDbcSignal(db, dbc->message, dbc->signal, &dbc->ref, &dbc->field);
  dbc->resolved = e.empty();
  return e;
}

}  // namespace

bool IsBound(const AxisBinding& b) {
  return b.profile == JoystickProfile::kDbc ? !b.dbc.message.empty() : b.pgn != 0;
}

bool IsBound(const ButtonBinding& b) {
  return b.profile == JoystickProfile::kDbc ? !b.dbc.message.empty() : b.pgn != 0;
}

double StickValue(const JoystickReading& reading, JoystickAxis axis) {
  if (axis == JoystickAxis::kX) return reading.x_valid ? reading.x : 0.0;
  if (axis == JoystickAxis::kY) return reading.y_valid ? reading.y : 0.0;
  return 0.0;
}

double ShapeAxis(const AxisBinding& binding, double stick) noexcept {
  const double shaped = ApplyResponseCurve(binding.curve, ApplyDeadband(stick, binding.deadband));
  const double v = binding.gain * shaped;
  if (!(v == v)) return 0.0;
  return std::clamp(v, -1.0, 1.0) + 0.0;  // + 0.0 turns -0.0 into 0.0
}

double MapAxis(const AxisBinding& binding, const JoystickReading& reading) {
  if (!IsBound(binding) || binding.profile != JoystickProfile::kBjm) return 0.0;
  return ShapeAxis(binding, StickValue(reading, binding.axis));
}

std::string ResolveDbcBindings(const DbcDatabase& db, JoystickMapping* m) {
  struct Named {
    const char* name;
    DbcBinding* dbc;
    bool is_dbc;
  };
  const Named all[] = {
      {"slew", &m->slew.dbc, m->slew.profile == JoystickProfile::kDbc},
      {"luff", &m->luff.dbc, m->luff.profile == JoystickProfile::kDbc},
      {"hoist", &m->hoist.dbc, m->hoist.profile == JoystickProfile::kDbc},
      {"jib", &m->jib.dbc, m->jib.profile == JoystickProfile::kDbc},
      {"travel", &m->travel.dbc, m->travel.profile == JoystickProfile::kDbc},
      {"trolley", &m->trolley.dbc, m->trolley.profile == JoystickProfile::kDbc},
      {"emergency_stop", &m->emergency_stop.dbc,
       m->emergency_stop.profile == JoystickProfile::kDbc},
      {"deadman", &m->deadman.dbc, m->deadman.profile == JoystickProfile::kDbc},
      {"ahc", &m->ahc_toggle.dbc, m->ahc_toggle.profile == JoystickProfile::kDbc},
      {"constant_tension", &m->constant_tension_toggle.dbc,
       m->constant_tension_toggle.profile == JoystickProfile::kDbc},
      {"mops", &m->mops_toggle.dbc, m->mops_toggle.profile == JoystickProfile::kDbc},
  };
  for (const Named& n : all) {
    if (!n.is_dbc || n.dbc->message.empty()) continue;
    if (std::string e = Resolve(db, n.dbc); !e.empty()) return std::string(n.name) + ": " + e;
  }
  return "";
}

std::string CheckJoystickMapping(const JoystickMapping& m) {
  const struct {
    const char* name;
    const AxisBinding* b;
  } axes[] = {{"slew", &m.slew}, {"luff", &m.luff},     {"hoist", &m.hoist},
              {"jib", &m.jib},   {"travel", &m.travel}, {"trolley", &m.trolley}};
  for (const auto& a : axes) {
    if (std::string e = CheckAxis(*a.b); !e.empty()) return std::string(a.name) + ": " + e;
  }
  const struct {
    const char* name;
    const ButtonBinding* b;
  } buttons[] = {{"emergency_stop", &m.emergency_stop},
                 {"deadman", &m.deadman},
                 {"ahc", &m.ahc_toggle},
                 {"constant_tension", &m.constant_tension_toggle},
                 {"mops", &m.mops_toggle}};
  for (const auto& b : buttons) {
    if (std::string e = CheckButton(*b.b); !e.empty()) return std::string(b.name) + ": " + e;
  }
  if (m.deadman_required && !IsBound(m.deadman)) {
    return "deadman: required but no deadman button is bound";
  }
  return "";
}

}  // namespace liftsim::io
