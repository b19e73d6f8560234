#pragma once
// The replanning policy of a planning cycle: plan when there is no trajectory (a new goal, or the
// last plan failed), else when core/planning/local_target.hpp's should_replan() finds a reason
// (the rest of the plan blocked, the robot too close to an obstacle or off the plan). Pure.
#include <string>

#include <Eigen/Core>

#include "core/planning/local_target.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

// What the policy decided.
struct ReplanDecision {
  bool replan{false};   // make a new plan this cycle
  std::string reason;   // why ("new goal", "no plan", or to_string(ReplanReason)); "" when keeping
  bool operator==(const ReplanDecision&) const = default;
};

// The decision at sim time t for the robot at robot_W heading for goal_W. `current` is the
// trajectory being followed (empty: none; start_time on the same clock as t); `goal_changed` is
// true for the first cycle of a goal.
[[nodiscard]] ReplanDecision decide_replan(const LocalTargetParams& params, const PlanningMap& map,
                                           const Trajectory& current, double t, const Eigen::Vector2d& robot_W,
                                           const Eigen::Vector2d& goal_W, bool goal_changed);

}  // namespace ptnav
