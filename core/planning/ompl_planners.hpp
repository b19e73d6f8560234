#pragma once
// OMPL 1.5.2 baselines on the same PlanningMap and limits as the kinodynamic A* (core/DESIGN.md D16):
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
// OMPL 1.5.2 as Debian ships it: solve() is called through SimpleSetup (a concrete planner's
// solve(PlannerTerminationCondition) hides solve(double)); none of these planners uses the default
// projection of a 1–2-D RealVectorStateSpace, which aborts in 1.5.2 (fixed upstream in 1.6.0); SST leaks states under LSan (suppressed in
// tests/lsan.supp). OMPL's console output goes through ompl::msg (set its level in app).
// Reproducibility: every OMPL RNG instance (planner, state / control samplers, the informed
// sampler, the path simplifier, GNAT's pivots) takes its seed from one global seed generator when
// it is constructed, and all of them are constructed afresh for each call here. OMPL 1.5.2 (Debian
// 12's libompl16) honours RNG::setSeed even after seeds were drawn (it reseeds the generator and
// only logs "Random number generation already started"), so a call with params.seed != 0 reseeds
// it first, with that error silenced, and two calls with the same seed and inputs give the same
// result. Per-instance setLocalSeed would need subclasses of every planner and sampler, and BIT*'s
// ImplicitGraph RNG is private. Not for concurrent OMPL planning in several threads (the seed
// generator is shared; OMPL guards it with a mutex, so the runs are then safe but not repeatable).
// Budget: should_stop ends the anytime solve (OMPL polls it every iteration); finish_by, when
// given, is the hard end: each path-simplification step runs only while it is false, and the time
// parameterisation is O(vertices), so a call ends within about one OMPL iteration of finish_by.
// The facade stops the solve at OmplParams::solve_fraction of the budget so that simplification
// fits in the rest. BIT*'s graph pruning (on in OMPL) is switched off: on these maps one prune ran
// 70–220 ms without polling the termination condition (measured, 0.5 s budgets; it made BIT*
// overrun its budget), while the solution costs without it were the same within 0.1 %.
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
  double goal_radius{0.3};           // SST goal disc [m] (D16 used 0.5 m)
  double propagation_step{0.05};     // SST propagation step [s] (D16)
  int max_control_steps{10};         // SST control duration 1..max steps (D16)
  int seed{1};                       // OMPL seed generator seed per call (> 0: repeatable; 0: OMPL's time-based seeds)
  double solve_fraction{0.9};        // share of the facade's budget for the anytime solve (the rest: simplification)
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
// until should_stop() (required), then simplifies while finish_by() is false (empty: always).
// Start/goal validity is the caller's business. Throws std::invalid_argument for a missing
// should_stop or a negative seed.
OmplResult plan_with_ompl(OmplPlanner planner, const OmplParams& params, const PlanningLimits& limits,
                          const PlanningMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& start_velocity,
                          const Eigen::Vector2d& goal, const std::function<bool()>& should_stop,
                          const std::function<bool()>& finish_by = {});

// Rest-to-rest time parameterisation of a polyline under v_max / a_max (constant-acceleration pieces).
Trajectory time_parameterise_polyline(const std::vector<Eigen::Vector2d>& points, const PlanningLimits& limits);

}  // namespace ptnav
