#include "liftsim/rt_core/crane_control/load_chart.h"

#include <cmath>
#include <cstddef>

#include "liftsim/rt_core/crane_kinematics.h"

namespace liftsim::crane_control {
namespace {

// y(x) on the polyline (xs, ys), x inside [xs.front(), xs.back()].
double Interpolate(const std::vector<double>& xs, const std::vector<double>& ys,
                   double x) noexcept {
  std::size_t i = 1;
  while (i + 1 < xs.size() && x > xs[i])
    ++i;
  const double t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

}  // namespace

double ChartCapacity(const LoadChart& chart, double radius_m) noexcept {
  const auto& r = chart.radius_m;
  const auto& c = chart.capacity_N;
  if (r.empty() || c.size() != r.size()) return 0.0;
  if (!(radius_m <= r.back())) return 0.0;  // beyond the chart (or NaN)
  if (radius_m <= r.front() || r.size() == 1) return c.front();
  return Interpolate(r, c, radius_m);
}

double SeaStateDeratingFactor(const SeaStateDerating& derating, double hs_m) noexcept {
  const auto& h = derating.hs_m;
  const auto& f = derating.factor;
  if (h.empty() || f.size() != h.size()) return 1.0;
  if (!(hs_m <= h.back())) return 0.0;
  if (hs_m <= h.front() || h.size() == 1) return f.front();
  return Interpolate(h, f, hs_m);
}

double SafeWorkingLoad(const CraneControlModel& model, double radius_m, double hs_m) noexcept {
  if (model.configuration < 0 || model.configuration >= static_cast<int>(model.charts.size())) {
    return 0.0;
  }
  return SeaStateDeratingFactor(model.derating, hs_m) *
         ChartCapacity(model.charts[static_cast<std::size_t>(model.configuration)], radius_m);
}

double HookRadius(const CraneModel& crane, const CraneState& state) noexcept {
  return HookRadiusOfTip(crane, HoistTipInBase(crane, state).p_CT);
}

double HookRadiusOfTip(const CraneModel& crane, const Vec3& p_CT) noexcept {
  if (crane.kind == CraneKind::kGantry) return std::abs(p_CT.y());
  return std::hypot(p_CT.x(), p_CT.y());
}

}  // namespace liftsim::crane_control
