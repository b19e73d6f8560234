#pragma once
// The local-target rule of the navigator: which NavTarget the PT law drives to at sim time t,
// given the trajectory being followed, the robot pose and the target now active. On narrow terrain
// (core/navigation/narrow_terrain.hpp) a target steered towards the corridor's centre line and
// renewed every retarget_period_s (or, unsteered, on the centre line and renewed at arrival unless
// narrow.periodic_retarget); elsewhere the look-ahead target of core/planning/local_target.hpp, kept until
// its time is up (t >= t0 + T; with local.renew_at_T = false also within reach_radius) or a new
// plan is adopted; the goal itself,
// once it is the target, is held (the law's extension (9) after T). Pure.
#include <vector>

#include <Eigen/Core>

#include "core/navigation/nav_target.hpp"
#include "core/navigation/narrow_terrain.hpp"
#include "core/planning/local_target.hpp"
#include "core/planning/planning_limits.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

// Everything the rule needs, fixed for a run.
struct TargetRuleParams {
  LocalTargetParams local;       // the look-ahead rule and its reach radius
  PlanningLimits law_limits;     // the limits the rule's T bound uses (v_max: the law's own v_x limit)
  double k_r{0.01};              // k_r of the PT law (7a) [1/s]
  int m{1};                      // m of the PT law (7)
  NarrowTerrainParams narrow;    // the narrow-terrain rule
  ReactiveParams law;            // the law and its body-frame limits (local.body_limits: T fits them)
  bool operator==(const TargetRuleParams&) const = default;
};

// The target at sim time t for the robot at pose (x [m], y [m], yaw [rad]). `corridor` is the
// corridor record of `trajectory` (annotate_corridor(); null or empty: none, the narrow rule does
// not apply); `current` the target now active (maybe invalid); `new_plan` true on the first call
// after a new trajectory was adopted. Returns `current` unchanged to keep it, an invalid target
// when the look-ahead rule is infeasible.
NavTarget next_nav_target(const TargetRuleParams& params, const std::vector<CorridorSample>* corridor,
                          const Trajectory& trajectory, double t, const Eigen::Vector3d& pose,
                          const NavTarget& current, bool new_plan);

}  // namespace ptnav
