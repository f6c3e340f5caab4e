#include "status_line.h"

#include <cstdio>
#include <numbers>

namespace liftsim::app {

std::string FormatStatusLine(const Model& model, const Snapshot& s, const StatusExtras& e) {
  const Outputs& o = s.outputs;
  char buf[320];
  const double rtf = e.wall_elapsed_s > 0.0 ? o.time_s / e.wall_elapsed_s : 0.0;
  int n = std::snprintf(buf, sizeof buf, "t %7.2f s  x%-5.2f overruns %lld", o.time_s, rtf,
                        static_cast<long long>(s.overruns));
  std::string line(buf, static_cast<std::size_t>(n));
  if (!model.cranes.empty()) {
    const CraneOutputs& c = o.cranes[0];
    constexpr double kDeg = 180.0 / std::numbers::pi;
    if (model.cranes[0].kind == CraneKind::kGantry) {
      n = std::snprintf(buf, sizeof buf,
                        " | %s travel %7.2f m trolley %6.2f m paid %6.2f m T %8.1f kN cmd "
                        "%+.2f/%+.2f/%+.2f",
                        model.cranes[0].id.c_str(), c.travel_m, c.trolley_m, c.paid_out_m,
                        c.tension_N * 1e-3, c.command.travel, c.command.trolley, c.command.hoist);
    } else {
      n = std::snprintf(buf, sizeof buf,
                        " | %s slew %6.1f deg luff %5.1f deg paid %6.2f m T %8.1f kN cmd "
                        "%+.2f/%+.2f/%+.2f",
                        model.cranes[0].id.c_str(), c.slew_rad * kDeg, c.luff_rad * kDeg,
                        c.paid_out_m, c.tension_N * 1e-3, c.command.slew, c.command.luff,
                        c.command.hoist);
    }
    line.append(buf, static_cast<std::size_t>(n));
  }
  if (e.has_can) {
    if (!e.can_alarm.empty()) line += " | can: " + e.can_alarm;
    if (e.watchdog_neutral) {
      line += " | can: no joystick (neutral)";
    } else if (e.can_alarm.empty()) {
      line += " | can ok";
    }
    if (e.emergency_stop) line += " | E-STOP (release + neutral to reset)";
    if (e.neutral_hold && !e.watchdog_neutral && !e.emergency_stop) line += " | stick to neutral";
    if (e.bad_frames > 0) {
      line += " | can: " + std::to_string(e.bad_frames) + " frames ignored (source/DLC)";
    }
  }
  return line;
}

}  // namespace liftsim::app
