#include "core/navigation/replan_policy.hpp"

namespace ptnav {

ReplanDecision decide_replan(const LocalTargetParams& params, const PlanningMap& map, const Trajectory& current,
                             double t, const Eigen::Vector2d& robot_W, const Eigen::Vector2d& goal_W,
                             bool goal_changed) {
  if (current.empty()) return ReplanDecision{true, goal_changed ? "new goal" : "no plan"};
  const ReplanReason rr = should_replan(params, map, current, current.clock(t), robot_W, goal_W);
  if (rr == ReplanReason::kNone) return ReplanDecision{};
  return ReplanDecision{true, to_string(rr)};
}

}  // namespace ptnav
