#pragma once
// The local target the PT law drives to, with its planned time T, and (on narrow terrain) the
// heading the controller holds. Chosen from the trajectory by next_nav_target()
// (core/navigation/target_rule.hpp); consumed by the local controller.
#include <Eigen/Core>

namespace ptnav {

// The local target and its planned time, chosen from the trajectory by the local-target rule.
struct NavTarget {
  bool valid{false};               // false: no target (the robot stands)
  Eigen::Vector2d target_W{0, 0};  // the target position in W [m]
  double T{0.0};                   // planned time to reach it, counted from t0 [s]
  double t0{0.0};                  // sim time the target was set [s]
  bool final{false};               // the target is the goal itself
  double plan_time{-1.0};          // open-terrain targets: the trajectory's clock at the target (< 0: none) [s]
  // Set by the rule when it renews a held target whose T outran its time on the plan
  // (LocalTargetParams::hold_plan_clock): the caller adds it to the trajectory's delay [s].
  double clock_slip{0.0};
  double r0{-1.0};                 // open-terrain targets: the distance to it when it was set (< 0: not kept) [m]
  bool retimed{false};             // set again with a new T after a disturbance (LocalTargetParams::retime_deviation)
  bool narrow{false};              // chosen by the narrow-terrain rule (core/navigation/narrow_terrain.hpp)
  bool line_up{false};             // a line-up target before narrow terrain (NarrowTerrainParams::line_up): renewed at arrival
  Eigen::Vector2d entry_W{0, 0};   // line-up targets: the entry of the narrow stretch they line up with [m]
  Eigen::Vector2d stage_W{0, 0};   // … and its staging point line_up before it [m]
  bool via{false};                 // a line-up target that is a via point on the way to the staging point (aim_line_up_via)
  bool via_used{false};            // a via point was used before, for the entry via_entry_W (no second one there);
  Eigen::Vector2d via_entry_W{0, 0};  // carried from target to target by the rule [m]
  // Narrow terrain with narrow_terrain.heading_hold (an addition to the paper, the default; off: the law unmodified):
  // hold this heading (the corridor's direction) while the law's translation drives r; the law's
  // own omega is replaced (core/control/heading_hold.hpp). Without the hold, `heading` is still the
  // corridor's direction (informational) and has_heading is false: the law runs unmodified.
  bool has_heading{false};
  double heading{0.0};             // [rad], CCW from W's x axis
  bool operator==(const NavTarget&) const = default;
};

}  // namespace ptnav
