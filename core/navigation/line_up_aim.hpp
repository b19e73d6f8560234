#pragma once
// Aiming a line-up target before narrow terrain (NarrowTerrainParams::line_up; an addition to the
// paper's choice of target, the law (6)/(7) itself untouched). The PT law held on one target
// brings the robot there with a heading that follows from its start pose: for small heading
// errors the staging distance 2.33 sqrt(alpha) makes it the line of sight (narrow_terrain.hpp), but
// a robot that reaches the staging point turned by 1.5 rad still arrives at the entry 0.5 rad off.
// So the target is chosen by prediction instead: of the points on the centre line's extension
// between the staging point and the entry, the one at which the law, run from the robot's pose on
// the ideal body (3), arrives with its heading closest to the corridor's axis. From there the
// entry lies straight ahead along the axis. Pure; deterministic.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/control/polar_model.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav {

// The heading with which the law `params` (its PT phase, then (9)), started at `pose` at t = 0
// with the target `target` and prescribed time T, reaches r_stop on the ideal body (3), simulated
// at `rate_hz`; it stops at T + 2 s if it has not arrived by then. `arrived` (may be null) says
// whether it did.
double predicted_arrival_heading(const ReactiveParams& params, const Pose2& pose, const Eigen::Vector2d& target,
                                 double T, double rate_hz, bool* arrived);

// The rate at which aim_line_up() simulates the law [Hz]: the predicted arrival heading differs
// from the controller's 500 Hz by far less than the body tracks it.
inline constexpr double kLineUpPredictionRateHz = 50.0;

// One line-up choice: the aimed point and its T.
struct LineUpAim {
  Eigen::Vector2d target{0, 0};  // on the segment stage -> entry [m]
  double T{0.0};                 // [s]
  double heading_error{-1.0};    // predicted |heading - axis| at the entry; < 0: no candidate arrived [rad]
};

// The law from `pose` to `target` (T = time_of(distance)) on the ideal body: the arrival pose, or
// nothing when the distance is infeasible or the law does not arrive.
template <class TimeOf>
bool predicted_arrival(const ReactiveParams& params, const Pose2& pose, const Eigen::Vector2d& target,
                       TimeOf time_of, Pose2* out, double* T_out) {
  const double r0 = (target - Eigen::Vector2d(pose.x, pose.y)).norm();
  const double T = time_of(r0);
  if (!(T > 0.0)) return false;
  bool arrived = false;
  const double heading = predicted_arrival_heading(params, pose, target, T, kLineUpPredictionRateHz, &arrived);
  if (!arrived) return false;
  *out = Pose2{target.x(), target.y(), heading};
  if (T_out) *T_out = T;
  return true;
}

// The line-up target for a robot at `pose`: of the points q on the segment [stage, entry] (every
// `step` metres, both ends included), the one for which the law to q and then from q on to the
// entry (no second leg when q is the entry) arrives at the entry with its heading closest to
// `axis_heading`, both legs predicted on the ideal body (T = time_of(distance)). Ties go to the
// point nearer the entry. heading_error < 0 when no candidate arrives (keep the rule's target).
template <class TimeOf>
LineUpAim aim_line_up(const ReactiveParams& params, const Pose2& pose, const Eigen::Vector2d& stage,
                      const Eigen::Vector2d& entry, double axis_heading, double step, TimeOf time_of) {
  LineUpAim best;
  best.target = entry;
  const double length = (entry - stage).norm();
  const int n = step > 0.0 ? static_cast<int>(std::ceil(length / step - 1e-9)) : 0;
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(length, i * step);  // from the entry back to the staging point
    const Eigen::Vector2d q = length > 1e-9 ? Eigen::Vector2d(entry + (stage - entry) * (s / length)) : entry;
    if ((q - Eigen::Vector2d(pose.x, pose.y)).norm() < 0.1) continue;
    Pose2 at_q, at_entry;
    double T = 0.0;
    if (!predicted_arrival(params, pose, q, time_of, &at_q, &T)) continue;
    if (s < 1e-9) at_entry = at_q;
    else if (!predicted_arrival(params, at_q, entry, time_of, &at_entry, nullptr)) continue;
    const double err = std::abs(wrap_angle(at_entry.yaw - axis_heading));
    if (best.heading_error < 0.0 || err < best.heading_error - 1e-6) {
      best.target = q;
      best.T = T;
      best.heading_error = err;
    }
  }
  return best;
}

// A via point for a line-up from the side (NarrowTerrainParams::line_up): a robot that comes to
// the staging point from beside or ahead of it (down to a ramp's foot from the side) reaches it
// turned by up to 1.9 rad, and from there no aimed point brings the law to the entry along the
// axis (with the allocation (6) the law turns about 0.5-0.6 rad per metre walked at r = sqrt(alpha),
// worked out for delta = 0.5, 1 and pi - 0.3 rad, and for a target behind the robot's side even the
// wrong way). A detour through a point beside and behind the staging
// point turns the robot on the way: of `vias`, the one for which the law to it, then to the
// staging point, then to the entry (every leg predicted on the ideal body, T = time_of(distance))
// arrives at the entry with its heading closest to `axis_heading`, counting each metre the detour
// adds (robot -> via -> staging point against robot -> staging point, straight lines) as
// `per_metre` rad. heading_error < 0: none arrives.
struct LineUpVia {
  Eigen::Vector2d target{0, 0};  // the via point [m]
  double T{0.0};                 // [s]
  double heading_error{-1.0};    // predicted |heading - axis| at the entry [rad]
  double score{0.0};             // heading_error + per_metre * added length [rad]
};

template <class TimeOf>
LineUpVia aim_line_up_via(const ReactiveParams& params, const Pose2& pose, const std::vector<Eigen::Vector2d>& vias,
                          const Eigen::Vector2d& stage, const Eigen::Vector2d& entry, double axis_heading,
                          double per_metre, TimeOf time_of) {
  LineUpVia best;
  const Eigen::Vector2d p(pose.x, pose.y);
  for (const Eigen::Vector2d& v : vias) {
    if ((v - p).norm() < 0.3) continue;
    Pose2 at_v, at_stage, at_entry;
    double T = 0.0;
    if (!predicted_arrival(params, pose, v, time_of, &at_v, &T)) continue;
    if (!predicted_arrival(params, at_v, stage, time_of, &at_stage, nullptr)) continue;
    if (!predicted_arrival(params, at_stage, entry, time_of, &at_entry, nullptr)) continue;
    const double err = std::abs(wrap_angle(at_entry.yaw - axis_heading));
    const double added = (v - p).norm() + (stage - v).norm() - (stage - p).norm();
    const double score = err + per_metre * added;
    if (best.heading_error < 0.0 || score < best.score - 1e-9) {
      best.target = v;
      best.T = T;
      best.heading_error = err;
      best.score = score;
    }
  }
  return best;
}

}  // namespace ptnav
