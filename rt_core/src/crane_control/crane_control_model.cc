#include "liftsim/rt_core/crane_control/crane_control_model.h"

#include <cmath>
#include <cstddef>
#include <string>

namespace liftsim::crane_control {
namespace {

bool Finite(double x) {
  return std::isfinite(x);
}

std::string CheckTable(const std::string& what, const std::vector<double>& xs,
                       const std::vector<double>& ys, double y_max) {
  if (xs.size() != ys.size()) return what + ": abscissae and values differ in count";
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!Finite(xs[i]) || xs[i] < 0.0) return what + ": abscissa " + std::to_string(i) + " < 0";
    if (i > 0 && !(xs[i] > xs[i - 1])) {
      return what + ": abscissae not strictly increasing at " + std::to_string(i);
    }
    if (!Finite(ys[i]) || ys[i] < 0.0 || ys[i] > y_max) {
      return what + ": value " + std::to_string(i) + " out of range";
    }
  }
  return {};
}

std::string Positive(const std::string& what, double x) {
  return Finite(x) && x > 0.0 ? std::string() : what + " must be > 0";
}

std::string NonNegative(const std::string& what, double x) {
  return Finite(x) && x >= 0.0 ? std::string() : what + " must be >= 0";
}

}  // namespace

std::string CheckCraneControlModel(const CraneControlModel& m) {
  // No chart: a crane without a load-moment indicator (the step skips the LMI).
  for (const auto& c : m.charts) {
    if (c.radius_m.empty()) return "crane_control: chart '" + c.configuration + "' is empty";
    std::string e = CheckTable("crane_control: chart '" + c.configuration + "'", c.radius_m,
                               c.capacity_N, 1e300);
    if (!e.empty()) return e;
  }
  if (!m.charts.empty() &&
      (m.configuration < 0 || m.configuration >= static_cast<int>(m.charts.size()))) {
    return "crane_control: configuration index out of range";
  }
  std::string e = CheckTable("crane_control: derating", m.derating.hs_m, m.derating.factor, 1.0);
  if (!e.empty()) return e;
  for (int k = 0; k < kLmiLevels; ++k) {
    if (!Finite(m.lmi.threshold[k]) || m.lmi.threshold[k] <= 0.0 ||
        (k > 0 && !(m.lmi.threshold[k] > m.lmi.threshold[k - 1]))) {
      return "crane_control: LMI thresholds must be > 0 and increasing";
    }
  }
  if (!Finite(m.lmi.hysteresis) || m.lmi.hysteresis < 0.0 ||
      m.lmi.hysteresis >= m.lmi.threshold[0]) {
    return "crane_control: LMI hysteresis must be in [0, first threshold)";
  }
  if (m.lmi.cutout_level < 0 || m.lmi.cutout_level >= kLmiLevels) {
    return "crane_control: LMI cutout_level out of range";
  }
  for (const std::string& s :
       {NonNegative("crane_control: aops.set_point_N", m.aops.set_point_N),
        NonNegative("crane_control: aops.gain_mps_per_N", m.aops.gain_mps_per_N),
        NonNegative("crane_control: aops.max_render_speed_mps", m.aops.max_render_speed_mps),
        NonNegative("crane_control: mops.set_point_N", m.mops.set_point_N),
        NonNegative("crane_control: mops.gain_mps_per_N", m.mops.gain_mps_per_N),
        NonNegative("crane_control: mops.max_speed_mps", m.mops.max_speed_mps)}) {
    if (!s.empty()) return s;
  }
  if (m.has_ahc) {
    for (const std::string& s :
         {Positive("crane_control: ahc.max_speed_mps", m.ahc.max_speed_mps),
          Positive("crane_control: ahc.max_accel_mps2", m.ahc.max_accel_mps2),
          Positive("crane_control: ahc.stroke_m", m.ahc.stroke_m),
          NonNegative("crane_control: ahc.position_gain_per_s", m.ahc.position_gain_per_s),
          NonNegative("crane_control: ahc.accel_lookahead_s", m.ahc.accel_lookahead_s),
          Positive("crane_control: ahc.accel_filter_s", m.ahc.accel_filter_s),
          NonNegative("crane_control: ahc.operator_speed_mps", m.ahc.operator_speed_mps)}) {
      if (!s.empty()) return s;
    }
  }
  if (m.has_mops) {
    for (const std::string& s :
         {Positive("crane_control: mops.gain_mps_per_N", m.mops.gain_mps_per_N),
          Positive("crane_control: mops.max_speed_mps", m.mops.max_speed_mps)}) {
      if (!s.empty()) return s;
    }
  }
  if (m.has_constant_tension) {
    for (const std::string& s :
         {NonNegative("crane_control: constant_tension.set_point_N",
                      m.constant_tension.set_point_N),
          NonNegative("crane_control: constant_tension.kp", m.constant_tension.kp_mps_per_N),
          NonNegative("crane_control: constant_tension.ki", m.constant_tension.ki_mps_per_Ns),
          Positive("crane_control: constant_tension.max_speed_mps",
                   m.constant_tension.max_speed_mps),
          Positive("crane_control: constant_tension.max_accel_mps2",
                   m.constant_tension.max_accel_mps2)}) {
      if (!s.empty()) return s;
    }
  }
  if (m.aops.enabled && m.aops.set_point_N <= 0.0) {
    return "crane_control: aops enabled without a set point";
  }
  const double ff = m.constant_tension.tip_velocity_feedforward;
  if (!Finite(ff) || ff < 0.0 || ff > 1.0) {
    return "crane_control: constant_tension.tip_velocity_feedforward must be in [0, 1]";
  }
  return {};
}

}  // namespace liftsim::crane_control
