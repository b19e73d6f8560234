#pragma once
// From the optimised trajectory to the PT law's local target and prescribed time T, and the
// replanning policy (core/DESIGN.md D6, D7). Pure functions of the state passed in.
//
// Local target rule (D6): the target is the trajectory point at t_now + t_h (t_h = look-ahead,
// clipped to the trajectory's end, which is then the goal). Its planned arrival time is
//   T = max(t_target − t_now, (1 + m)·r0 / (v_max − k_r·r0), T_min),  r0 = ‖target − robot‖,
// because the law (7) commands its peak speed (k_r + (1 + m)/T)·r0 at t = 0 (D3), so this T is the
// smallest that keeps the initial command within v_max, and the trajectory's own timing is kept when
// it is slower. Infeasible when k_r·r0 >= v_max. body_prescribed_time() then refines T for the
// body-frame limits after the allocation (6) (core/control's choose_prescribed_time() with this T as
// its t_min): the isotropic bound knows only v_x, while (6) turns part of v_r into v_y and omega
// when the target is not straight ahead, and the A1's v_y and omega limits are the tighter ones.
// The target and clock stay fixed until its prescribed time t0 + T (renew_at_T; or also until the
// robot is within reach_radius) or the planner replans; the caller then asks for the next one.
//
// Replanning policy (D7, the paper's "only when the plan turns infeasible or the robot is too
// close to an obstacle"): replan when there is no plan, when the goal changed, when the rest of the
// trajectory within `check_horizon` now collides on the current map, when the robot itself is in the
// inflated zone (closer to an obstacle than robot_radius + safety margin: the planner's own
// threshold, so terrain edges such as a plank's do not trigger it), or when it deviates from the
// trajectory by more than max_deviation. Otherwise keep the plan (stability, no needless changes).
#include <Eigen/Core>

#include "core/control/reactive_params.hpp"
#include "core/control/polar_model.hpp"
#include "core/planning/planning_limits.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

struct LocalTargetParams {
  double look_ahead{2.0};      // t_h [s] (about 2 m at 1 m/s: inside the sensed map, D6 suggests >= 1.5 s)
  double min_time{0.5};        // T_min: never prescribe less [s]
  double reach_radius{0.05};   // the target counts as reached within this distance [m] (r_stop-like)
  double check_horizon{6.0};   // replanning collision check covers this much of the future [s]
  double check_dt{0.05};       // spacing of that check [s] (D7: every 50–100 ms of trajectory)
  double max_deviation{0.3};   // tracking deviation that forces a replan [m] (D7)
  double goal_tolerance{0.05}; // a goal moved by more than this is a new goal [m]
  // T also keeps the law's command, allocated through (6), within limit_margin times every body-frame
  // limit (v_x, v_y, omega) along its nominal solution (body_prescribed_time(); issue 17 item 4).
  // false: the isotropic v_x bound only (before issue 14).
  bool body_limits{true};
  double limit_margin{0.8};    // fraction of each limit the first command may use (room for the body's lag) [-]
  // When an open-terrain target is renewed (issue 14, "renew local targets only when the law's
  // promise allows it"): true = at its prescribed time t0 + T (or on a new plan), so the law runs
  // its whole window and r(T) is observed for every target; false = also as soon as the robot is
  // within reach_radius (before T: the next target comes early and r(T) is seen only for the
  // targets missed at T). Narrow terrain keeps its own rule (core/navigation/narrow_terrain.hpp).
  // config/ptnav.yaml ships true (the A1 meets r(T) < 5 cm, at ~40 % more time to its goals than
  // with false); false here keeps the unit tests' rule (tests/core/navigation/target_rule_test.cpp).
  bool renew_at_T{false};
  // With renew_at_T: a target held to its T that took longer than the plan gave it (T above its
  // time on the trajectory: the law's speed bound, the body-frame limits) holds the plan's clock
  // back by the difference at its renewal (Trajectory::delay), so the next target follows on from
  // where this one lay on the plan and the lag does not add up target after target into a
  // `deviated` replan. false: the clock runs on (the robot falls behind it by T - t_plan per target).
  bool hold_plan_clock{true};
  // With renew_at_T: a held open-terrain target from which the robot is this much farther than the
  // law's own solution r0 exp(-c Phi(t)) (a push, a drag: the rest of the window no longer fits
  // the body's limits) is set again from where the robot is, with a new T (counted in the report as
  // arrival_time_error.retimed). 0: off [m].
  double retime_deviation{0.0};
  bool operator==(const LocalTargetParams&) const = default;
};

struct LocalTarget {
  bool feasible{false};             // false when k_r·r0 >= v_max or the trajectory is empty
  Eigen::Vector2d position{0, 0};   // p_target in W [m]
  double T{0.0};                    // prescribed time for the PT law, from now [s]
  double trajectory_time{0.0};      // time of the target on the trajectory [s]
  bool is_goal{false};              // the target is the trajectory's end
  bool operator==(const LocalTarget&) const = default;
};

// The local target for a robot at `robot` when the trajectory clock reads t_now.
// k_r and m are the PT law's gains (core/control/reactive_params.hpp).
LocalTarget choose_local_target(const LocalTargetParams& params, const PlanningLimits& limits, double k_r, int m,
                                const Trajectory& trajectory, double t_now, const Eigen::Vector2d& robot);

// T = max(t_min, (1 + m)·r0/(v_max − k_r·r0)); negative when infeasible (k_r·r0 >= v_max).
double feasible_prescribed_time(double r0, double v_max, double k_r, int m, double t_min);

// The smallest T >= t_min for which the PT law's command from `pose` toward `target_W`, allocated
// through (6), stays within `margin` times each of params.limits (v_x, v_y, omega) along the law's
// nominal solution (choose_prescribed_time()). margin in (0, 1] leaves room for the feedback on a
// body that lags its command. t_min when the limits are disabled, the robot is on the target, or no
// T fits (the controller's common scale factor then degrades gracefully). Precondition t_min > 0.
double body_prescribed_time(const ReactiveParams& params, double margin, const Pose2& pose,
                            const Eigen::Vector2d& target_W, double t_min);

enum class ReplanReason {
  kNone,           // keep the plan
  kNoPlan,         // there is no trajectory
  kGoalChanged,    // the goal is not the trajectory's end any more
  kPlanBlocked,    // the remaining trajectory collides on the current map
  kTooClose,       // the robot is inside the inflated zone around an obstacle
  kDeviated,       // the robot is too far from where the trajectory says it should be
};
const char* to_string(ReplanReason reason);

// Whether to replan now (first reason found, in the order above).
ReplanReason should_replan(const LocalTargetParams& params, const PlanningMap& map, const Trajectory& trajectory,
                           double t_now, const Eigen::Vector2d& robot, const Eigen::Vector2d& goal);

}  // namespace ptnav
