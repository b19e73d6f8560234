#pragma once
// Terrain-aware kinodynamic A* (Section III-C-1 of the paper; Fast-Planner's path_searching as the
// anchor, planning-anchors §1 and §10.9–10.13).
//
// Model: the planar double integrator (10), state (p, v), input a held over a primitive; the
// successor is the exact solution (11): p' = p + vτ + ½aτ², v' = v + aτ.
// Primitives: m_u samples per axis of a in [−a_max, a_max] (radially clipped to the disc
// ‖a‖ <= a_max, see planning_limits.hpp), each held for τ, 2τ, …, m_t·τ.
// A successor is kept when its end speed is <= v_max (the speed is convex along a primitive, so
// this bounds it everywhere after a start at or below the limit), it stays in bounds, it leaves its
// parent's cell, and it is collision-free at samples no farther apart than 0.9·resolution.
// Actual cost (12), every term an integral over the primitive's duration (§10.9):
//   e_c += (w_t + w_e‖a‖² + w_o·m_o(d_s) + w_te·h²)·t_i, with m_o and h averaged over the checks.
// Heuristic: λ_heu·g_e*(x, goal) + w_tb·g_t, where g_e* = min_T (w_t·T + w_e·J(T)) is the
// Pontryagin OBVP cost to the goal at rest (obvp.hpp, closed-form quartic; T >= ‖Δp‖/v_max), and
// g_t = ‖p_n − p‖² + w_v²‖v_n − v‖² with x_n the previous optimised trajectory evaluated at the
// node's arrival time (search start offset + g-time), clipped to its end (§10.11); 0 without one.
// Early termination (§10.12): from every expanded node within max(shot_radius, 2‖v‖τ) of the goal,
// try the OBVP cubic to the goal at rest with T*, 1.3T*, 1.7T*, 2.2T*; accept the first that
// stays under v_max and a_max and is collision-free at <= 0.9·resolution spacing.
// Hash key: the position cell at the map resolution (Fast-Planner's choice; not complete in v).
// A start faster than v_max by at most start_speed_tolerance is searched as is (the first
// primitive must brake into the limit, §8 issue #184); faster starts are refused.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "core/planning/planning_limits.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

// Tunables of the search. Defaults: Fast-Planner's (w_time 10, res 0.1, 5 inputs per axis,
// τ 0.6 s, pool 1e5) adapted to a 1 m/s walking base; weights calibrated on the bridge scenarios.
struct KinodynamicAstarParams {
  int m_u{5};                        // input samples per axis (>= 2)
  int m_t{2};                        // durations per input: τ … m_t·τ (>= 1)
  double tau{0.5};                   // base primitive duration τ [s]
  double w_t{10.0};                  // weight of time [1/s]
  double w_e{1.0};                   // weight of control effort ‖a‖² [s³/m²]
  double w_o{20.0};                  // weight of the obstacle density m_o [1/s]
  double w_te{100.0};                // weight of the squared terrain cost h² [1/s]
  double d_s{1.0};                   // half-side of the m_o window [m] (> inflation so it matters)
  double lambda_heu{3.0};            // heuristic inflation λ_heu (1 = near-admissible, slow)
  double w_tb{1.0};                  // tie-breaker weight w_tb [1/m²]
  double tb_velocity_weight{0.5};    // w_v: velocity weight inside g_t [s]
  double shot_radius{3.0};           // try the analytic shot within this distance of the goal [m]
  int max_expansions{100000};        // node budget (Fast-Planner allocate_num 1e5)
  double start_speed_tolerance{0.1}; // accepted relative excess of the start speed over v_max
  // Paper-literal switches (issue 17; planner.literal sets them with lambda_heu = 1).
  // cost_per_duration false: (12) as printed, e_c += w_t·t_i + w_e‖u_i‖² + w_o·m_o + w_te·h² (only
  // time weighted by the primitive's duration; h² still averaged over the checks, the simplest
  // reading of h(x_i) for a primitive). true: every term an integral over t_i (§10.9, above).
  bool cost_per_duration{true};
  // obstacle_count true: m_o is the number of occupied cells within d_s of the node (the
  // primitive's end), as the paper words it; false: the occupied fraction of the disc, averaged
  // over the checks (so w_o does not depend on the map's resolution).
  bool obstacle_count{false};
  bool operator==(const KinodynamicAstarParams&) const = default;
};

enum class AstarStatus {
  kReachedGoal,       // a collision-free, limit-respecting trajectory to the goal at rest
  kNoPath,            // the open set ran empty
  kBudgetExhausted,   // max_expansions or the caller's stop predicate hit first
  kStartInCollision,  // the start is in collision / untraversable / out of bounds
  kGoalInCollision,   // the goal is in collision / untraversable
  kGoalOutOfBounds,   // the goal lies outside the map
  kStartTooFast,      // ‖v0‖ > (1 + start_speed_tolerance)·v_max
};
const char* to_string(AstarStatus status);

// One search request.
struct AstarQuery {
  Eigen::Vector2d start{0.0, 0.0};           // p0 in W [m]
  Eigen::Vector2d start_velocity{0.0, 0.0};  // v0 [m/s]
  Eigen::Vector2d goal{0.0, 0.0};            // goal position, reached at rest [m]
  const Trajectory* previous{nullptr};       // last optimised trajectory for the tie-breaker (may be null)
  double previous_time{0.0};                 // time on `previous` that corresponds to the search start [s]
};

struct [[nodiscard]] AstarResult {
  AstarStatus status{AstarStatus::kNoPath};
  std::string detail;       // why, in words
  Trajectory trajectory;    // constant-acceleration pieces + the final cubic shot; empty unless kReachedGoal
  double cost{0.0};         // e_c (12) of the returned path, shot included
  int expansions{0};        // nodes expanded
  int nodes{0};             // nodes created
};

// Runs the search on `map`. `should_stop` (may be empty) is polled every 64 expansions; return
// true to give up with kBudgetExhausted. Throws std::invalid_argument on bad params.
AstarResult kinodynamic_astar(const KinodynamicAstarParams& params, const PlanningLimits& limits,
                              const PlanningMap& map, const AstarQuery& query,
                              const std::function<bool()>& should_stop = {});

// e_c (12) of a given trajectory, the same integrals as the search (sampled every `dt`).
double path_cost(const KinodynamicAstarParams& params, const PlanningMap& map, const Trajectory& trajectory,
                 double dt = 0.05);

}  // namespace ptnav
