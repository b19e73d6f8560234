#include "core/navigation/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ptnav {

void SampleStats::add(double x) {
  ++count;
  sum += x;
  sum_sq += x * x;
  min = std::min(min, x);
  max = std::max(max, x);
}

double SampleStats::stddev() const {
  if (count == 0) return 0.0;
  const double m = mean();
  return std::sqrt(std::max(0.0, sum_sq / static_cast<double>(count) - m * m));
}

void ArrivalTracker::set_target(const Eigen::Vector2d& target_W, double t, double T_planned) {
  if (active && target_W == target && t == t0) return;
  if (active && !arrived_now) ++superseded;
  ++targets;
  active = true;
  arrived_now = false;
  target = target_W;
  t0 = t;
  T = T_planned;
  r_at_T_recorded = false;
}

void ArrivalTracker::update(const Eigen::Vector2d& p_W, double t) {
  if (!active) return;
  const double r = (target - p_W).norm();
  // r at the planned time (the first tick at or after t0 + T)
  const bool by_T = !r_at_T_recorded;  // this tick is at or before the first one at/after t0 + T
  if (!r_at_T_recorded && t >= t0 + T) {
    r_at_T.add(r);
    if (!arrived_now) r_at_T_all.add(r);
    r_at_T_recorded = true;
  }
  if (!arrived_now && r <= arrival_tolerance) {
    const double e = (t - t0) - T;
    error.add(e);
    abs_error.add(std::abs(e));
    ++arrived;
    if (by_T) ++reached_by_T;
    if (by_T && !r_at_T_recorded) r_at_T_all.add(r);
    arrived_now = true;
  }
  if (arrived_now && r_at_T_recorded) active = false;  // nothing left to measure
}

}  // namespace ptnav
