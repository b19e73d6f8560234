#include "core/planning/local_target.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/reactive_controller.hpp"

namespace ptnav {

double feasible_prescribed_time(double r0, double v_max, double k_r, int m, double t_min) {
  const double room = v_max - k_r * r0;
  if (!(room > 0.0)) return -1.0;
  return std::max(t_min, (1.0 + m) * r0 / room);
}

LocalTarget choose_local_target(const LocalTargetParams& params, const PlanningLimits& limits, double k_r, int m,
                                const Trajectory& trajectory, double t_now, const Eigen::Vector2d& robot) {
  LocalTarget out;
  if (trajectory.empty()) return out;
  const double end = trajectory.duration();
  const double now = std::clamp(t_now, 0.0, end);
  out.trajectory_time = std::min(now + params.look_ahead, end);
  out.is_goal = out.trajectory_time >= end;
  out.position = trajectory.position(out.trajectory_time);
  const double r0 = (out.position - robot).norm();
  const double t_plan = std::max(out.trajectory_time - now, params.min_time);
  out.T = feasible_prescribed_time(r0, limits.v_max, k_r, m, t_plan);
  out.feasible = out.T > 0.0;
  if (!out.feasible) out.T = 0.0;
  return out;
}

double body_prescribed_time(const ReactiveParams& params, double margin, const Pose2& pose,
                            const Eigen::Vector2d& target_W, double t_min) {
  const PolarState s0 = polar_state(pose, target_W);
  if (!params.limits.enabled || !(s0.r > 1e-9)) return t_min;
  ReactiveParams p = params;
  const double k = std::clamp(margin, 1e-3, 1.0);
  p.limits.vx_max *= k;
  p.limits.vy_max *= k;
  p.limits.wz_max *= k;
  const PrescribedTimeChoice c = choose_prescribed_time(p, s0, t_min);
  return c.status == PrescribedTimeStatus::kOk ? std::max(t_min, c.T) : t_min;
}

const char* to_string(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::kNone: return "none";
    case ReplanReason::kNoPlan: return "no_plan";
    case ReplanReason::kGoalChanged: return "goal_changed";
    case ReplanReason::kPlanBlocked: return "plan_blocked";
    case ReplanReason::kTooClose: return "too_close";
    case ReplanReason::kDeviated: return "deviated";
  }
  return "unknown";
}

ReplanReason should_replan(const LocalTargetParams& params, const PlanningMap& map, const Trajectory& trajectory,
                           double t_now, const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) {
  if (trajectory.empty()) return ReplanReason::kNoPlan;
  const double end = trajectory.duration();
  if ((trajectory.position(end) - goal).norm() > params.goal_tolerance) return ReplanReason::kGoalChanged;
  const double now = std::clamp(t_now, 0.0, end);
  const double stop = std::min(end, now + params.check_horizon);
  for (double t = now; ; t += params.check_dt) {
    const double tc = std::min(t, stop);
    if (map.in_collision(trajectory.position(tc))) return ReplanReason::kPlanBlocked;
    if (tc >= stop) break;
  }
  if (map.in_collision(robot)) return ReplanReason::kTooClose;
  if ((trajectory.position(now) - robot).norm() > params.max_deviation) return ReplanReason::kDeviated;
  return ReplanReason::kNone;
}

}  // namespace ptnav
