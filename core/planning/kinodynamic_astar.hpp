#pragma once
// Terrain-aware kinodynamic A* (Section III-C-1 of the paper; Fast-Planner's path_searching as the
// anchor, core/DESIGN.md D9–D13).
//
// Model: the planar double integrator (10), state (p, v), input a held over a primitive; the
// successor is the exact solution (11): p' = p + vτ + ½aτ², v' = v + aτ.
// Primitives: m_u samples per axis of a in [−a_max, a_max] (radially clipped to the disc
// ‖a‖ <= a_max, see planning_limits.hpp), each held for τ, 2τ, …, m_t·τ.
// A successor is kept when its end speed is <= v_max (the speed is convex along a primitive, so
// this bounds it everywhere after a start at or below the limit), it stays in bounds, it leaves its
// parent's cell, and it is collision-free at samples no farther apart than 0.9·resolution.
// Actual cost (12), every term an integral over the primitive's duration (D9):
//   e_c += (w_t + w_e‖a‖² + w_o·m_o(d_s) + w_te·h²)·t_i, with m_o and h averaged over the checks.
// Heuristic: λ_heu·g_e*(x, goal) + w_tb·g_t, where g_e* = min_T (w_t·T + w_e·J(T)) is the
// Pontryagin OBVP cost to the goal at rest (obvp.hpp, closed-form quartic; T >= ‖Δp‖/v_max), and
// g_t = ‖p_n − p‖² + w_v²‖v_n − v‖² with x_n the previous optimised trajectory evaluated at the
// node's arrival time (search start offset + g-time), clipped to its end (D11); 0 without one.
// Early termination (D12): from every expanded node within max(shot_radius, 2‖v‖τ) of the goal,
// try the OBVP cubic to the goal at rest with T*, 1.3T*, 1.7T*, 2.2T*; accept the first that
// stays under v_max and a_max and is collision-free at <= 0.9·resolution spacing.
// Hash key: the position cell at the map resolution (Fast-Planner's choice; not complete in v).
// A start faster than v_max by at most start_speed_tolerance is searched as is (the first
// primitive must brake into the limit, D13, Fast-Planner issue #184); faster starts are refused.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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
  // reading of h(x_i) for a primitive). true: every term an integral over t_i (D9, above).
  bool cost_per_duration{true};
  // obstacle_count true: m_o is the number of occupied cells within d_s of the node (the
  // primitive's end), as the paper words it; false: the occupied fraction of the disc, averaged
  // over the checks (so w_o does not depend on the map's resolution).
  bool obstacle_count{false};
  // geodesic_heuristic (issue 14, the tail in narrow gaps): the OBVP bound's T >= d/v_max uses the
  // larger of the straight-line and the geodesic distance to the goal around the obstacles
  // (GoalDistanceField), as hybrid A* takes the larger of a kinematic heuristic without obstacles
  // and a holonomic one with them; false: the straight line only (the paper's (12) heuristic).
  // Off by default: it cuts the disc-map tail but, weighted by lambda_heu, it makes bridge-detour
  // climb the bridge instead of taking the cheaper way round (NavSession.BridgeDetourGoesAround).
  bool geodesic_heuristic{false};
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

class GoalDistanceField;

// One search request.
struct AstarQuery {
  Eigen::Vector2d start{0.0, 0.0};           // p0 in W [m]
  Eigen::Vector2d start_velocity{0.0, 0.0};  // v0 [m/s]
  Eigen::Vector2d goal{0.0, 0.0};            // goal position, reached at rest [m]
  const Trajectory* previous{nullptr};       // last optimised trajectory for the tie-breaker (may be null)
  double previous_time{0.0};                 // time on `previous` that corresponds to the search start [s]
  const GoalDistanceField* goal_distance{nullptr};        // for geodesic_heuristic: a field of this map and
                                                           // goal (null: the search builds its own)
};

struct [[nodiscard]] AstarResult {
  AstarStatus status{AstarStatus::kNoPath};
  std::string detail;       // why, in words
  Trajectory trajectory;    // constant-acceleration pieces + the final cubic shot; empty unless kReachedGoal
  double cost{0.0};         // e_c (12) of the returned path, shot included
  int expansions{0};        // nodes expanded
  int nodes{0};             // nodes created
};

// Geodesic distance to a goal over the map's collision grid: Dijkstra from the goal's cell over
// 8-connected free cell centres (the connectivity of grid_reachable in planner.hpp; steps of 1 and
// 1.4 cells, integer weights 10 / 14 in a bucket queue, so O(cells)). It settles cells up to
// 1.5 × the start's distance + 2 m (unsettled cells answer that radius, a lower bound), or all
// reachable cells when the start is unreachable.
class GoalDistanceField {
 public:
  GoalDistanceField(const PlanningMap& map, const Eigen::Vector2d& goal, const Eigen::Vector2d& start);
  // A chain of free cell centres joins the start's cell and the goal's.
  bool reachable() const { return start_units_ != kUnset; }
  // Distance from p's cell to the goal [m]: a cell whose centre is blocked takes its nearest settled
  // neighbour's value plus the step; +inf for a cell the goal cannot reach.
  double distance(const Eigen::Vector2d& p) const;
  int settled() const { return settled_; }  // cells settled (work done)

 private:
  static constexpr std::uint32_t kUnset = 0xffffffffu;
  Eigen::Vector2d lo_;
  double res_{0.1};
  int nx_{0}, ny_{0};
  std::vector<std::uint32_t> units_;  // distance in tenths of a cell, kUnset = not settled
  std::uint32_t start_units_{kUnset};
  std::uint32_t radius_units_{kUnset};  // settled up to this (kUnset: every reachable cell)
  int settled_{0};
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
