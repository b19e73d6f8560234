#pragma once
// OMPL 1.5.2 baselines on the same PlanningMap and limits as the kinodynamic A* (planning-anchors §7):
//  - RRT* and BIT*: geometric, R² with the path-length objective, motions checked at <= 0.9 map
//    cells; the solution is simplified (reduceVertices + shortcutPath, both validity-preserving),
//    then time-parameterised rest-to-rest per segment with a trapezoidal (or triangular) speed
//    profile under v_max and a_max. That is always feasible and exactly on the checked polyline,
//    but stops at every vertex, which is how a geometric plan is made executable without a
//    smoothing step that could leave the checked segments.
//  - SST (ompl::control): the planar double integrator, state (x, y, vx, vy) with ‖v‖ <= v_max
//    checked by the validity checker, controls in the a_max box clipped onto the a_max disc by
//    the propagator (exact solution of (11)), step 0.05 s, 1–10 steps per control, goal = position
//    within goal_radius. Objective: positional path length (OMPL has no minimum-time objective
//    for control planners). The trajectory ends inside the goal disc, not necessarily at rest.
// All three are anytime: they run until `should_stop` returns true and return their best solution.
// Gotchas (../shared/DEPENDENCIES.md 1–4): solve() is called through SimpleSetup; none of these
// planners uses the buggy default 2-D projection; SST leaks states under LSan (suppressed in
// tests/lsan.supp). OMPL draws from its own global RNG (ompl::RNG::setSeed before first use for
// repeatable runs); OMPL's console output goes through ompl::msg (set its level in app).
#include <functional>
#include <string>

#include <Eigen/Core>

#include "core/planning/planning_limits.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

enum class OmplPlanner { kRrtStar, kBitStar, kSst };
const char* to_string(OmplPlanner planner);

// Tunables of the baselines (OMPL defaults unless stated).
struct OmplParams {
  double sst_selection_radius{0.5};  // SST δ_BN in (x, y, vx, vy) units (OMPL 0.2, rescaled for 20 m maps)
  double sst_pruning_radius{0.25};   // SST δ_s (OMPL 0.1, rescaled)
  double sst_goal_bias{0.05};        // OMPL default
  double goal_radius{0.3};           // SST goal disc [m] (§7 used 0.5 m)
  double propagation_step{0.05};     // SST propagation step [s] (§7)
  int max_control_steps{10};         // SST control duration 1..max steps (§7)
  bool operator==(const OmplParams&) const = default;
};

struct [[nodiscard]] OmplResult {
  bool solved{false};      // an exact solution (geometric) / a trajectory into the goal disc (SST)
  std::string detail;      // OMPL's status and what was done
  Trajectory trajectory;   // time-parameterised result; empty unless solved
  double path_length{0.0}; // geometric length of the raw solution [m]
  int vertices{0};         // path vertices (geometric) or controls (SST)
};

// Plans from `start` (at rest for the geometric planners; with start_velocity for SST) to `goal`
// until should_stop() (required). Start/goal validity is the caller's business.
OmplResult plan_with_ompl(OmplPlanner planner, const OmplParams& params, const PlanningLimits& limits,
                          const PlanningMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& start_velocity,
                          const Eigen::Vector2d& goal, const std::function<bool()>& should_stop);

// Rest-to-rest time parameterisation of a polyline under v_max / a_max (constant-acceleration pieces).
Trajectory time_parameterise_polyline(const std::vector<Eigen::Vector2d>& points, const PlanningLimits& limits);

}  // namespace ptnav
