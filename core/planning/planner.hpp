#pragma once
// The high-level planner facade: one call plans from a start state to a goal on a PlanningMap with
// the chosen planner, within a time budget, and says clearly why when it cannot.
//
// ptnav = kinodynamic A* (kinodynamic_astar.hpp) → spatiotemporal optimisation (MINCO + L-BFGS,
// trajectory_optimizer.hpp), whose result is kept only when it passes the facade's collision and
// limit checks (else the A* trajectory is returned and PlanStats::optimised says so). rrtstar / bitstar / sst = the OMPL baselines (ompl_planners.hpp).
// Checks, in order: start/goal finite and in bounds, start and goal free, start speed within
// (1 + tolerance)·v_max, goal reachable on the collision grid (8-connected flood fill over cell
// centres: an A* path implies such a chain, so "unreachable" is never a false alarm), then the
// search under the budget. Every returned trajectory is re-checked against the map every
// check_dt (first_collision_time); one that collides is never returned (status kInternalError).
// Time: core reads no clock; PlanBudget::now (from app) measures the budget and the stats. The
// search, the optimiser (its current iterate, post-checked, once the budget is gone) and the OMPL
// planners (ompl_planners.hpp) all stop on it. With no clock only the search's node budget and
// the optimiser's iteration cap limit the run.
#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/planning/kinodynamic_astar.hpp"
#include "core/planning/ompl_planners.hpp"
#include "core/planning/planning_limits.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"
#include "core/planning/trajectory_optimizer.hpp"

namespace ptnav {

enum class PlannerKind { kPtnav, kRrtStar, kBitStar, kSst };
const char* to_string(PlannerKind kind);
// Parses "ptnav" | "rrtstar" | "bitstar" | "sst"; throws std::invalid_argument quoting the value.
PlannerKind planner_kind_from_string(const std::string& name);

// Everything the facade needs (AppConfig's `planner` section).
struct PlannerParams {
  PlanningLimits limits;            // v/a/j limits shared by all planners
  KinodynamicAstarParams astar;     // search
  OmplParams ompl;                  // baselines
  TrajectoryOptimizerParams optimizer;  // spatiotemporal optimisation, Section III-C-2 (its limits are taken from `limits`)
  bool optimise{true};              // run the spatiotemporal optimisation after the search
  double budget_s{1.0};             // default time budget per plan [s]
  double check_dt{0.01};            // final collision re-check spacing [s]
  bool literal{false};              // the paper-literal mode (app: apply_paper_literal sets the switches; unused here)
  // Warm start (issue 14): on a replan, start the optimiser from the rest of the previous
  // trajectory (PlanRequest::previous from previous_time on, its first piece from the new start)
  // instead of the search path, when that rest ends at the same goal, is free on the map and
  // stays within warm_start_distance of the new search path at every 1/32 of both arc lengths
  // (so it goes the same way round every obstacle). It sits near an optimum already, so L-BFGS
  // stops after a fraction of the iterations; a warm result that fails the checks is solved
  // again from the search path. Off by default: on seeded replans it took ~3x fewer L-BFGS
  // iterations but ended 0.5-1.8 % above the cold solve's cost (13) in 5 of 9 cases
  // (planner_warm_start_test), and it did not lower the replan maximum (astar_tail_test's figures).
  bool warm_start{false};
  double warm_start_distance{0.5};  // [m]
  // Navigation on a sensed map (app/nav/planner_adapter.cpp; plan() itself ignores it): a goal
  // cut off on the map (kUnreachable) is replaced for that cycle by the reachable point nearest to
  // it (core/planning/nearest_reachable.hpp) when that is at least 1 m nearer than the robot,
  // re-tried every cycle; false: the failure counts towards max_plan_failures as it is.
  bool partial_plans{true};
  bool operator==(const PlannerParams&) const = default;
};

enum class PlanStatus {
  kSuccess,            // trajectory to the goal, collision-free on the map
  kStartOutOfBounds,   // start outside the map
  kGoalOutOfBounds,    // goal outside the map
  kStartInCollision,   // start inside an (inflated) obstacle or on untraversable terrain
  kGoalInCollision,    // goal inside an (inflated) obstacle or on untraversable terrain
  kStartTooFast,       // start speed above (1 + tolerance)·v_max
  kUnreachable,        // no collision-free chain of cells joins start and goal
  kNoPath,             // reachable on the grid, but the search found no feasible trajectory
  kBudgetExhausted,    // the time or node budget ran out first
  kInternalError,      // a planner returned a trajectory that fails the final check
};
const char* to_string(PlanStatus status);

struct PlanRequest {
  Eigen::Vector2d start{0, 0};               // p0 [m]
  Eigen::Vector2d start_velocity{0, 0};      // v0 [m/s]
  Eigen::Vector2d start_acceleration{0, 0};  // a0 [m/s²] (boundary of the optimisation)
  Eigen::Vector2d goal{0, 0};                // goal position, reached at rest [m]
  const Trajectory* previous{nullptr};       // last optimised trajectory (tie-breaker), may be null
  double previous_time{0.0};                 // time on `previous` matching the start [s]
};

struct PlanBudget {
  double seconds{1.0};               // wall-time budget for the whole plan [s]
  std::function<double()> now;       // monotonic clock [s] supplied by the caller; empty = no timing
  // false: `now` times the plan for PlanStats only and `seconds` is not enforced, so only the work
  // budgets (A* max_expansions, the optimiser's max_iterations) bound the plan and its result does
  // not depend on the machine's speed or load (--fast runs: deterministic for a seed)
  bool enforce_time{true};
  std::function<double()> cpu_now;   // optional second clock for PlanStats' *_cpu_s only (e.g. the calling
                                     // thread's CPU time, unaffected by other processes); empty = not measured
};

struct PlanStats {
  double search_time_s{0.0};        // A* / OMPL solve [s]
  double optimisation_time_s{0.0};  // spatiotemporal optimisation [s]
  double search_cpu_s{0.0};         // the same two on PlanBudget::cpu_now (0 without it) [s]
  double optimisation_cpu_s{0.0};
  int expansions{0};                // A* expansions (OMPL: path vertices or controls)
  int nodes{0};                     // A* nodes created
  double search_cost{0.0};          // e_c (12) of the search result
  bool optimised{false};            // the trajectory is the optimiser's (false: the search's)
  int optimiser_iterations{0};      // L-BFGS iterations (all solves)
  bool warm_started{false};         // the trajectory is the optimiser's from the previous trajectory (warm_start)
  std::string optimiser_detail;     // the optimiser's status, or why it did not run
};

struct [[nodiscard]] PlanResult {
  PlanStatus status{PlanStatus::kNoPath};
  std::string detail;       // why, in words
  Trajectory trajectory;    // empty unless kSuccess
  Trajectory search_trajectory;  // ptnav: the kinodynamic search's own trajectory (before optimisation), kept
                                 // for display so callers need not search again; empty for OMPL / failures
  PlanStats stats;
  PlannerKind planner{PlannerKind::kPtnav};
};

// Plans on `map`. Never throws for bad requests (returns a status); throws std::invalid_argument
// for invalid params.
PlanResult plan(const PlanningMap& map, const PlanRequest& request, PlannerKind planner, const PlannerParams& params,
                const PlanBudget& budget);

// The optimiser's input for PlannerParams::warm_start, or nullopt when the previous trajectory
// does not qualify (see there); `search` is the new search path.
std::optional<OptimizerInput> warm_start_input(const PlanningMap& map, const PlanRequest& request,
                                               const Trajectory& search, const PlannerParams& params);

// True when a chain of 8-connected free cell centres joins the cells of a and b.
bool grid_reachable(const PlanningMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// The final check: the first time (sampled every dt) at which `trajectory` is in collision on
// `map`, or -1. A sample counts only when it and its four neighbours 0.45 cells away along x and y
// are all in collision (deep_collision in planning_map.hpp, which says why that is safe).
double first_collision_time(const PlanningMap& map, const Trajectory& trajectory, double dt);

}  // namespace ptnav
