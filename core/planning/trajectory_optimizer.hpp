#pragma once
// Spatiotemporal trajectory optimisation, Section III-C-2 of the paper: a MINCO s = 3
// trajectory (minco.hpp) whose inner waypoints q and piece durations T minimise
//   lambda_t * sum T + lambda_o * J_o + lambda_d * J_d + lambda_h * J_h + lambda_e * J_e   (13)
// with L-BFGS (lbfgs.hpp). The decisions the paper leaves open (core/DESIGN.md D14):
// - J_e = sum_i int ||jerk||^2 (MINCO closed form) is added: (13) alone leaves q unregularised.
// - Every penalty is a time integral sampled on each piece at N_t + 1 points with trapezoid
//   weights (GCOPTER attachPenaltyFunctional), not only at the waypoints q_i as in the paper:
//   a piece can otherwise cut a corner through an obstacle or peak in speed between waypoints.
// - J_o: EGO-Planner's virtual collision force. At each sample p the map gives the nearest
//   obstacle surface point s and free-space direction v; with d = (p - s)·v and c = d_c - d,
//   the penalty is c^3 for 0 < c <= d_c (the paper's cubic) and EGO's C2 continuation
//   3 d_c c^2 - 3 d_c^2 c + d_c^3 for c > d_c (inside the obstacle), so deep penetrations keep a
//   bounded (linear) gradient. d and its gradient come from PlanningMap::obstacle_distance: by
//   default d = (p - s)·v with s and v held fixed (EGO; the exact gradient of a Euclidean field,
//   grad d = v); GridPlanningMap answers from a bilinearly interpolated distance field computed
//   once per map update (Fast-Planner / GCOPTER ESDF lookup), ~10 ns per sample. The map's bounds
//   are obstacles too (in_collision is true outside them): the same penalty, scaled to reach
//   d_c^3 at the edge, keeps samples one map cell inside.
// - J_d: limits on the norm by default (||v|| <= v_max, likewise a and jerk; GCOPTER), the same
//   isotropic limits as the kinodynamic A* and the OMPL baselines (planning_limits.hpp), so the
//   optimiser refines inside the set the search used. `per_axis_limits = true` gives the box of
//   eq. (10) instead; with a box ||v|| reaches sqrt(2) v_max on diagonals and a sideways detour
//   costs no time on a mostly axis-aligned path (the longer axis sets the time). The penalty is the cubic of the
//   relative violation, max{v_k^2 / v_max^2 - 1, 0}^3 (C2, instead of the paper's C0
//   max{v^2 - v_m^2, 0}). GCOPTER's smoothed L1 (mu = 1e-2) was tried first: it is an almost exact
//   penalty, and its stiffness made L-BFGS crawl (200 iterations without straightening a path);
//   the cubic converges in about half the iterations and leaves ~1 % excess at lambda_d = 1e4.
// - J_h: the line integral int h(p) ||p_dot|| dt (the paper's h~(q_i)||p_i^v|| T_k^i read with
//   the sample point p_i(t_k), D14), using the map's terrain_cost and its gradient;
//   ||p_dot|| is smoothed as sqrt(||v||^2 + eps^2) so a start from rest has a finite gradient.
// - Durations T = T(tau) through GCOPTER's C2 rational map (minco.hpp), so they stay positive.
// - d_c = map.inflation_radius() + clearance_margin: J_o is zero beyond d_c and the optimum sits
//   slightly inside it (cubic penalty against the time term; 0.03–0.07 m in the tests), so the
//   margin keeps the result outside the inflated obstacles that in_collision checks.
// - A start or goal state beyond the limits is rejected (kInvalidInput): it cannot be repaired.
// After the solve the result is sampled every check_dt: if it collides (map.in_collision, or
// deep_collision with collision_slack) or breaks a limit by more than limit_tolerance, the
// offending weight is multiplied by weight_growth and the solve restarts (EGO: <= 3 restarts, x2),
// by default from the last result (warm_restarts): it is already close, so a restart takes tens
// of iterations instead of a full solve from the guess (measured on the D17 set: the maps that
// needed all 3 restarts took 240–300 iterations in all instead of 4 x 200).
// Speed (issue 5, measured on the D17 disc set and the 200 random maps of planner_test, thread CPU
// time on the shared 2-core EPYC): one cost + gradient evaluation costs ~0.7 µs per piece (D17.3
// target: 5 µs); a full solve ~4–5 ms for ~30 pieces. The defaults below that differ from GCOPTER / EGO were
// chosen on those sets: 1 m pieces and N_t = 8 (versus 0.75 m / 16) gave the same durations
// (within 0.2 %) and collision results at half the samples, and the stall test (past 10,
// 3e-4) ends the solve where 10 more iterations buy < 0.03 % of cost: durations within 0.1 % of
// running to the 200-iteration cap, ~160 iterations median instead of 190–200 (GCOPTER's
// 1e-5 over 3 iterations almost never fired before the cap).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/planning/lbfgs.hpp"
#include "core/planning/minco.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

// Tunables of optimize_trajectory(). Sources: GCOPTER global_planning.yaml and gcopter.hpp
// (WeightT 20, ChiVec 1e4, IntegralIntervs 16, SmoothingEps 1e-2, RelCostTol 1e-5, past 3),
// EGO-Planner advanced_param.xml (dist0 0.5 m, max_iter 200, mem 16, 3 restarts with x2) as
// from LBFGS-Lite and GCOPTER's published defaults, and PlanningLimits (planning_limits.hpp)
// for v/a/j; piece length, N_t and the stall test were measured here (see above). The caller
// should copy its PlanningLimits into max_vel/max_acc/max_jerk.
struct TrajectoryOptimizerParams {
  double weight_time{20.0};        // lambda_t, per second of total time (GCOPTER WeightT)
  double weight_obstacle{1e4};     // lambda_o, on int penalty dt [1/(m^3 s)] (GCOPTER ChiVec scale)
  double weight_dynamics{1e4};     // lambda_d, on int (relative violation)^3 dt (GCOPTER ChiVec scale)
  double weight_terrain{20.0};     // lambda_h, per metre travelled at h = 1 (calibrate on the bridges, D8)
  double weight_energy{1.0};       // lambda_e, on int ||jerk||^2 dt (GCOPTER's implicit 1)
  double clearance_margin{0.2};    // d_c = map.inflation_radius() + this [m] (EGO dist0 0.5 = 0.3 inflation + 0.2)
  double max_vel{1.0};             // v_max per axis (or norm) [m/s] (A1 vx_max)
  double max_acc{1.0};             // a_max [m/s^2]
  double max_jerk{2.0};            // j_max [m/s^3] (planning_limits.hpp; EGO uses 4 for a quadrotor)
  bool per_axis_limits{false};     // false = limits on the norm (as the A*); true = per-axis box
  double piece_length{1.0};        // arc length per MINCO piece of the guess [m] (make_optimizer_input;
                                   // D14: 0.5–1 m, as GCOPTER / EGO)
  int samples_per_piece{8};        // N_t: trapezoid intervals per piece (GCOPTER IntegralIntervs 16; 8 measured
                                   // equal with 1 m pieces: <= 0.125 m apart at 1 m/s)
  int memory_size{16};             // L-BFGS pairs (EGO 16; GCOPTER 256)
  int max_iterations{200};         // L-BFGS iterations per solve (EGO max_iter, D17.3)
  double rel_cost_tol{3e-4};       // L-BFGS stall test: stop when `past` iterations decrease the cost by less
                                   // than this, relatively (GCOPTER 1e-5 over 3; measured, see above)
  int past{10};                    // L-BFGS past (GCOPTER 3)
  int max_restarts{3};             // re-solves after a failed post-check (EGO)
  double weight_growth{2.0};       // weight multiplier per restart (EGO lambda_collision x2)
  bool warm_restarts{true};        // restart from the last solve's result (true) or from the guess (EGO)
  double check_dt{0.01};           // post-check sampling step [s] (<= 0.05)
  double collision_slack{0.0};     // post-check: a sample collides only when it and its 4 neighbours this many
                                   // cells away do (deep_collision); 0 = plain in_collision. The facade uses
                                   // kSampleSlackCells, as its own final check, so the two agree
  double limit_tolerance{0.05};    // allowed relative limit excess in the post-check (D17.3: 5 %)
  // Paper-literal switches (issue 17; planner.literal sets them together, app/config/app_config.hpp).
  // waypoint_penalties: J_o and J_d as (13) prints them, at the waypoints only (J_o at q_0 … q_{m-1},
  // the piece starts; J_d at q_1 … q_{m-1}), J_o = max{(d_c - d)^3, 0} (the pure cubic, also inside an
  // obstacle), J_d = sum over v, a, jerk of max{||d||^2 - d_m^2, 0} (C0, on the norm or per axis as
  // per_axis_limits says); each term is a plain sum, not a time integral. J_h stays the sampled
  // integral (the paper's own J_h is one). false: both sampled on every piece (see above).
  bool waypoint_penalties{false};
  // sv_pairs: d = (p - s)·v from the map's nearest obstacle pair {s, v} (PlanningMap::nearest_obstacle,
  // the pairs of the paper's reference [28], here the nearest occupied cell, the simplest reading),
  // instead of the grid map's bilinearly interpolated distance field.
  bool sv_pairs{false};
  // corridor_clearance: where the guess itself passes closer to an obstacle cell than half the map's
  // inflation radius (only possible beside a drop or a step that the map does not inflate: a plank,
  // a ramp), J_o on that piece measures the distance in units of the clearance g the guess keeps
  // there: d' = d * d_c / g. The guess then sits at the edge of the penalty and an obstacle surface
  // still costs d_c^3, as in open space. Without it a 2-cell plank lies deep inside d_c everywhere
  // (d ~ 0.1 m against d_c ~ 0.7 m): the time-integrated penalty pushes the time down into the
  // limits and its side gradients off the plank (bridge: 21 of 25 plans kept the A* path, issue 14).
  // Pieces whose guess keeps more than half the inflation radius are unchanged. Off by default until
  // it is measured in closed loop on the bridges (it has unit tests only).
  bool corridor_clearance{false};
  // guide_tube (an addition to (13)): where the guess's own path (OptimizerInput::guide) passes
  // an obstacle cell closer than half the inflation radius (only beside an uninflated drop or
  // step, as corridor_clearance's test) through a corridor narrower than tube_width (free on the
  // map across it, bounded on both sides within tube_width), each sample of the result is kept
  // within r of g, the nearest point of the path's polyline shifted to the middle of the free
  // interval, r half the interval less half a cell: a penalty (s (|p - g| - r))^3 for
  // |p - g| > r, s = d_c / r, so leaving the free interval costs what touching an obstacle
  // surface costs in J_o. Why: the map blocks cells that its obstacle cells O
  // (the distance field J_o reads) do not explain — the floor beside a ramp or plank, blocked
  // because the walkable surface next to it rises above its ground by more than a step, is no
  // obstacle cell — so J_o lets a result slide off a ramp onto that floor, and the post-check
  // then keeps the A* path (bridge, sensed map: every plan of the ramp approach, 500+ colliding
  // samples each at 0.3 m from the nearest obstacle cell, 2026-12-25). Inside the tube the
  // optimiser still times the pieces freely. false (and planner.literal): (13) without it.
  bool guide_tube{true};
  double tube_width{0.6};          // corridors narrower than this get the tube (as narrow_terrain.width) [m]
  bool operator==(const TrajectoryOptimizerParams&) const = default;
};

// Boundary conditions and initial guess. N = durations.size() pieces, waypoints 2 x (N-1).
struct OptimizerInput {
  Eigen::Matrix<double, 2, 3> head{Eigen::Matrix<double, 2, 3>::Zero()};  // start p, v, a [m, m/s, m/s^2]
  Eigen::Matrix<double, 2, 3> tail{Eigen::Matrix<double, 2, 3>::Zero()};  // goal p, v, a
  Eigen::Matrix2Xd waypoints;  // initial inner waypoints q [m]
  Eigen::VectorXd durations;   // initial piece durations [s], all > 0
  // The path the guess was made from (make_optimizer_input sets it), in the same time as the
  // durations: piece i spans [sum of the durations before it, + durations(i)] of it. Empty: no
  // guide (TrajectoryOptimizerParams::guide_tube then does nothing).
  Trajectory guide;
};

// Builds the input from a trajectory (e.g. the kinodynamic A* path): head and tail p, v, a from
// its ends, and its primitives merged/split into max(1, round(length / piece_length)) pieces of
// equal arc length (D14: about one piece per 0.5–1 m), keeping the total duration (the
// search's time allocation is the initial T, D14).
// Throws std::invalid_argument for an empty trajectory or piece_length <= 0.
OptimizerInput make_optimizer_input(const Trajectory& guess, double piece_length = 1.0);

// The terms of (13) at one (q, T). Unweighted values; `total` is the weighted sum.
struct CostBreakdown {
  double time{0.0};      // sum T [s]
  double obstacle{0.0};  // J_o [m^3 s]
  double dynamics{0.0};  // J_d
  double terrain{0.0};   // J_h [m]
  double energy{0.0};    // J_e [m^2/s^5]
  double total{0.0};     // the weighted cost (13) + lambda_e J_e
  bool operator==(const CostBreakdown&) const = default;
};

// The cost (13) and its analytic gradient, for the optimiser, tests and benchmarks.
// Holds a reference to the map (which must outlive it) and work buffers; not thread-safe.
class TrajectoryCost final {
 public:
  // Throws std::invalid_argument for inconsistent sizes in `input`.
  TrajectoryCost(const TrajectoryOptimizerParams& params, const PlanningMap& map, const OptimizerInput& input);
  int pieces() const { return n_; }
  // Cost at (q, T) (T > 0); writes dK/dq (2 x (N-1)) and dK/dT (N) when both are non-null.
  double evaluate(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations, Eigen::Matrix2Xd* grad_q,
                  Eigen::VectorXd* grad_t, CostBreakdown* breakdown = nullptr);
  // The same in the solver's variables x = [q column-major; tau], T_i = duration_from_tau(tau_i).
  double evaluate_x(const Eigen::VectorXd& x, Eigen::VectorXd* grad);
  Eigen::VectorXd pack(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations) const;
  void unpack(const Eigen::VectorXd& x, Eigen::Matrix2Xd* q, Eigen::VectorXd* durations) const;
  // corridor_clearance: the factor piece i's obstacle distance is multiplied by (1: unchanged).
  double obstacle_scale(int piece) const { return obstacle_scale_(piece); }
  // guide_tube: whether the input's guide has a narrow stretch (the tube applies somewhere).
  bool has_tube() const { return !tube_radius_.empty(); }
  // Changes lambda_o / lambda_d (restarts).
  void set_weights(double weight_obstacle, double weight_dynamics);
  // The trajectory at the last evaluated parameters.
  Trajectory trajectory() const { return minco_.trajectory(); }

 private:
  // The map's obstacle distance: its own (the grid's interpolated field), or with sv_pairs the
  // {s, v} pair of PlanningMap's base implementation.
  bool obstacle_distance(const Eigen::Vector2d& p, double max_range, double* d, Eigen::Vector2d* g) const {
    return params_.sv_pairs ? map_.PlanningMap::obstacle_distance(p, max_range, d, g) : map_.obstacle_distance(p, max_range, d, g);
  }
  // corridor_clearance: the scale d_c / g of piece i's obstacle distance (1 where unchanged), and
  // how it is computed from the input guess.
  void certify_corridor(const OptimizerInput& input);
  // guide_tube: the polyline and radii from input.guide (nothing when it is empty or has no
  // narrow stretch), and the point of it nearest p, found from the polyline point `expected`, with
  // its radius and weight (1 on the tube, falling to 0 across a segment to a point with none;
  // false where neither end of the nearest segment has a tube).
  void build_tube(const OptimizerInput& input);
  bool tube_nearest(int expected, const Eigen::Vector2d& p, Eigen::Vector2d* nearest, double* radius, double* weight) const;
  static constexpr double kTubeDt = 0.05;  // guide polyline: a point this often in its time [s]
  static constexpr int kTubeWalk = 60;     // … and at most this many points from the expected one to the nearest
  TrajectoryOptimizerParams params_;
  Eigen::Matrix2Xd tube_points_;      // the guide polyline
  std::vector<double> tube_radius_;   // free half-width (less half a cell) at each of its points, <= 0: no tube; empty: none at all
  std::vector<int> tube_expected_;    // per sample (piece-major, samples_per_piece + 1 each): its expected polyline point
  const PlanningMap& map_;
  int n_{0};
  Eigen::VectorXd obstacle_scale_;
  MincoS3 minco_;
  Eigen::MatrixX2d grad_c_;
  Eigen::VectorXd grad_t_;
  Eigen::Matrix2Xd q_, grad_q_;
  Eigen::VectorXd t_;
};

enum class OptimizeStatus {
  kSuccess,          // collision-free and within limits (up to limit_tolerance) when sampled
  kCollision,        // still collides after max_restarts (trajectory = the last attempt)
  kLimitsViolated,   // collision-free but a limit is exceeded beyond tolerance after max_restarts
  kInvalidInput,     // sizes, non-positive durations or non-finite numbers in the input
  kNumericalFailure, // the cost was not finite at the initial guess
};

// Name of a status, e.g. "collision".
const char* to_string(OptimizeStatus status);

// What the post-check measured on the sampled result.
struct TrajectoryCheck {
  int collisions{0};          // samples in collision (deep_collision with params.collision_slack)
  double first_collision_t{-1.0};            // time of the first of them (-1: none) [s]
  Eigen::Vector2d first_collision{0, 0};     // … its position [m]
  double last_collision_t{-1.0};             // time of the last of them [s]
  double max_vel{0.0};        // largest |v| per axis (or norm, as the limits) [m/s]
  double max_acc{0.0};        // [m/s^2]
  double max_jerk{0.0};       // [m/s^3]
  double min_clearance{0.0};  // smallest distance to an obstacle (map.obstacle_distance, >= 0; inf if none) [m]
  bool operator==(const TrajectoryCheck&) const = default;
};

// Samples `traj` every dt (and at its end) against the map and the limits of `params`.
TrajectoryCheck check_trajectory(const TrajectoryOptimizerParams& params, const PlanningMap& map,
                                 const Trajectory& traj, double dt);

struct [[nodiscard]] OptimizeResult {
  OptimizeStatus status{OptimizeStatus::kInvalidInput};
  Trajectory trajectory;          // the optimised trajectory (empty for kInvalidInput/kNumericalFailure)
  std::string detail;             // why, in words
  int iterations{0};              // L-BFGS iterations, all solves
  int evaluations{0};             // cost evaluations, all solves
  int restarts{0};                // solves after the first
  LbfgsStatus solver_status{LbfgsStatus::kInvalidParameters};  // of the last solve
  CostBreakdown initial_cost;     // (13) at the input guess (first weights)
  CostBreakdown cost;             // at the result (final weights)
  TrajectoryCheck check;          // post-check of the result
};

// Optimises the input guess on `map`. Never throws for bad input: returns kInvalidInput.
// `should_stop` (optional, e.g. a time budget from the caller's clock) is polled after every
// L-BFGS iteration; when it returns true the current iterate is post-checked and returned
// (solver_status kCanceled) and no restart follows.
OptimizeResult optimize_trajectory(const TrajectoryOptimizerParams& params, const PlanningMap& map,
                                   const OptimizerInput& input, const std::function<bool()>& should_stop = {});

}  // namespace ptnav
