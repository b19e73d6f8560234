#include "core/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/planning/grid_flood.hpp"

namespace ptnav {

const char* to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kPtnav: return "ptnav";
    case PlannerKind::kRrtStar: return "rrtstar";
    case PlannerKind::kBitStar: return "bitstar";
    case PlannerKind::kSst: return "sst";
  }
  return "unknown";
}

PlannerKind planner_kind_from_string(const std::string& name) {
  if (name == "ptnav") return PlannerKind::kPtnav;
  if (name == "rrtstar") return PlannerKind::kRrtStar;
  if (name == "bitstar") return PlannerKind::kBitStar;
  if (name == "sst") return PlannerKind::kSst;
  throw std::invalid_argument("unknown planner '" + name + "' (expected ptnav, rrtstar, bitstar or sst)");
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kStartOutOfBounds: return "start_out_of_bounds";
    case PlanStatus::kGoalOutOfBounds: return "goal_out_of_bounds";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kGoalInCollision: return "goal_in_collision";
    case PlanStatus::kStartTooFast: return "start_too_fast";
    case PlanStatus::kUnreachable: return "unreachable";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kBudgetExhausted: return "budget_exhausted";
    case PlanStatus::kInternalError: return "internal_error";
  }
  return "unknown";
}

bool grid_reachable(const PlanningMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const GridCells g(map);
  auto clamped = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = g.cell(p);
    return Eigen::Vector2i(std::clamp(c.x(), 0, g.nx - 1), std::clamp(c.y(), 0, g.ny - 1));
  };
  const Eigen::Vector2i ca = clamped(a), cb = clamped(b);
  bool found = false;
  flood_cells(
      g, ca.x(), ca.y(),
      [&](int i, int j) { return !map.in_collision(g.centre(i, j)) || (i == cb.x() && j == cb.y()); },
      [&](int i, int j) { return !(found = i == cb.x() && j == cb.y()); });
  return found;
}

double first_collision_time(const PlanningMap& map, const Trajectory& trajectory, double dt) {
  const double slack = kSampleSlackCells * map.resolution();
  double hit = -1.0;
  for_each_sample(trajectory, dt, [&](double t, const PolyPiece& piece, double s) {
    if (!deep_collision(map, piece.eval(s), slack)) return true;
    hit = t;
    return false;
  });
  return hit;
}

namespace {

// Search → optimisation (Section III-C-2). The optimiser works on the norm limits of
// params.limits (per_axis_limits = false, like the A*), from the search result with the request's
// start acceleration as head boundary and rest at the goal. Its result replaces the search's only
// when it passes the facade's checks, read from the optimiser's own post-check (sampled every check_dt with
// first_collision_time's deep-collision test): collision-free and within
// (1 + limit_tolerance) of v/a/j (the start may keep a start speed above v_max); otherwise the
// search trajectory stays and the detail says why.
// Points at n + 1 equal steps of arc length along `tr` from time `from` to its end (sampled every
// 0.05 s, linear between samples).
std::vector<Eigen::Vector2d> arc_samples(const Trajectory& tr, double from, int n) {
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> arc;
  const double end = tr.duration();
  for (double t = std::clamp(from, 0.0, end);; t = std::min(t + 0.05, end)) {
    const Eigen::Vector2d p = tr.position(t);
    arc.push_back(pts.empty() ? 0.0 : arc.back() + (p - pts.back()).norm());
    pts.push_back(p);
    if (t >= end) break;
  }
  std::vector<Eigen::Vector2d> out;
  std::size_t j = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = arc.back() * k / n;
    while (j + 2 < arc.size() && arc[j + 1] < s) ++j;
    if (j + 1 >= arc.size()) {
      out.push_back(pts.back());
      continue;
    }
    const double seg = arc[j + 1] - arc[j];
    const double w = seg > 1e-12 ? std::clamp((s - arc[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back((1.0 - w) * pts[j] + w * pts[j + 1]);
  }
  return out;
}

}  // namespace

std::optional<OptimizerInput> warm_start_input(const PlanningMap& map, const PlanRequest& request,
                                               const Trajectory& search, const PlannerParams& params) {
  const Trajectory* prev = request.previous;
  if (prev == nullptr || prev->empty()) return std::nullopt;
  const double tp = request.previous_time, end = prev->duration();
  if (!(tp >= 0.0) || tp > end - 1e-3) return std::nullopt;
  // Same goal, reached at rest.
  if ((prev->position(end) - request.goal).norm() > 1e-3 || prev->velocity(end).norm() > 1e-3) return std::nullopt;
  // The rest of the previous trajectory follows the new search path (same way round every obstacle).
  // Both ways: every one of 33 points at equal arc length along one lies within warm_start_distance
  // of a point of the other, sampled at 129 points (a Hausdorff distance; the two may differ in
  // length and timing, the A* path wanders more).
  const std::vector<Eigen::Vector2d> a = arc_samples(*prev, tp, 32), b = arc_samples(search, 0.0, 32);
  const std::vector<Eigen::Vector2d> a_fine = arc_samples(*prev, tp, 128), b_fine = arc_samples(search, 0.0, 128);
  const double d2 = params.warm_start_distance * params.warm_start_distance;
  const auto covered = [&](const std::vector<Eigen::Vector2d>& pts, const std::vector<Eigen::Vector2d>& other) {
    for (const Eigen::Vector2d& p : pts) {
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& o : other) best = std::min(best, (p - o).squaredNorm());
      if (best > d2) return false;
    }
    return true;
  };
  if (!covered(a, b_fine) || !covered(b, a_fine)) return std::nullopt;
  // … and is free on this map (the map may have changed since it was planned).
  bool free = true;
  const double slack = kSampleSlackCells * map.resolution();
  for_each_sample(*prev, params.check_dt, [&](double t, const PolyPiece& piece, double s) {
    if (t < tp) return true;
    free = !deep_collision(map, piece.eval(s), slack);
    return free;
  });
  if (!free) return std::nullopt;
  // Its remaining junctions and durations, the first piece now from the request's start; a
  // junction less than half its piece after tp is dropped (no stub piece).
  OptimizerInput in;
  in.head.col(0) = request.start;
  in.head.col(1) = request.start_velocity;
  in.head.col(2) = request.start_acceleration;
  in.tail.col(0) = request.goal;
  std::vector<Eigen::Vector2d> q;
  std::vector<double> durations;
  double t = 0.0, last = tp;
  for (std::size_t i = 0; i + 1 < prev->pieces.size(); ++i) {
    const double d = prev->pieces[i].duration;
    t += d;
    if (t - tp < 0.5 * d) continue;
    q.push_back(prev->position(t));
    durations.push_back(t - last);
    last = t;
  }
  durations.push_back(end - last);
  in.waypoints.resize(2, static_cast<Eigen::Index>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) in.waypoints.col(static_cast<Eigen::Index>(i)) = q[i];
  in.durations = Eigen::Map<const Eigen::VectorXd>(durations.data(), static_cast<Eigen::Index>(durations.size()));
  return in;
}

namespace {

// Search → optimisation (Section III-C-2). The optimiser works on the norm limits of
// params.limits (per_axis_limits = false, like the A*), from the search result with the request's
// start acceleration as head boundary and rest at the goal — or, with warm_start, from the rest of
// the previous trajectory when warm_start_input() allows it (a warm result that fails the checks
// is solved again from the search result). Its result replaces the search's only
// when it passes the facade's checks, read from the optimiser's own post-check (sampled every check_dt with
// first_collision_time's deep-collision test): collision-free and within
// (1 + limit_tolerance) of v/a/j (the start may keep a start speed above v_max); otherwise the
// search trajectory stays and the detail says why.
void optimise_search_result(const PlanningMap& map, const PlanRequest& request, const PlannerParams& params,
                            const Trajectory& guess, const std::function<double()>& elapsed,
                            const std::function<double()>& cpu, const std::function<bool()>& expired,
                            PlanResult* out) {
  const double t0 = elapsed(), c0 = cpu();
  TrajectoryOptimizerParams op = params.optimizer;
  op.max_vel = params.limits.v_max;
  op.max_acc = params.limits.a_max;
  op.max_jerk = params.limits.j_max;
  op.per_axis_limits = false;
  // The optimiser's post-check samples every check_dt with the final check's collision test
  // (first_collision_time), so its TrajectoryCheck decides here without sampling again.
  op.collision_slack = kSampleSlackCells;
  op.check_dt = params.check_dt;
  // Why the optimiser's result cannot replace the search's ("" = it can).
  const auto rejection = [&](const OptimizeResult& opt) -> std::string {
    if (opt.trajectory.empty()) return "; no trajectory";
    if (opt.check.collisions > 0) return "; collides on the final check: search trajectory kept";
    const double tol = 1.0 + op.limit_tolerance;
    const TrajectoryCheck& peak = opt.check;
    const double v_lim = std::max(params.limits.v_max * tol, request.start_velocity.norm() + 1e-9);
    if (peak.max_vel > v_lim || peak.max_acc > params.limits.a_max * tol || peak.max_jerk > params.limits.j_max * tol)
      return "; exceeds the limits (v " + std::to_string(peak.max_vel) + ", a " + std::to_string(peak.max_acc) +
             ", j " + std::to_string(peak.max_jerk) + "): search trajectory kept";
    return "";
  };
  std::optional<OptimizerInput> warm = params.warm_start ? warm_start_input(map, request, guess, params) : std::nullopt;
  OptimizeResult opt;
  std::string note;
  if (warm) {
    opt = optimize_trajectory(op, map, *warm, expired);
    out->stats.optimiser_iterations += opt.iterations;
    if (rejection(opt).empty()) {
      out->stats.warm_started = true;
    } else if (!expired()) {
      note = "; warm start (" + std::string(to_string(opt.status)) + ") solved again from the search path";
      warm.reset();
    }
  }
  if (!warm) {
    OptimizerInput input = make_optimizer_input(guess, op.piece_length);
    input.head.col(2) = request.start_acceleration;
    opt = optimize_trajectory(op, map, input, expired);
    out->stats.optimiser_iterations += opt.iterations;
  }
  out->stats.optimisation_time_s = elapsed() - t0;
  out->stats.optimisation_cpu_s = cpu() - c0;
  out->stats.optimiser_detail = std::string(to_string(opt.status)) + ": " + opt.detail + note;
  if (out->stats.warm_started) out->stats.optimiser_detail += " (warm start from the previous trajectory)";
  const std::string why = rejection(opt);
  if (opt.trajectory.empty()) return;
  if (!why.empty()) {
    out->stats.warm_started = false;
    out->stats.optimiser_detail += why;
    return;
  }
  out->trajectory = opt.trajectory;
  out->stats.optimised = true;
}

}  // namespace

PlanResult plan(const PlanningMap& map, const PlanRequest& request, PlannerKind planner, const PlannerParams& params,
                const PlanBudget& budget) {
  if (!(params.check_dt > 0.0)) throw std::invalid_argument("plan: check_dt must be > 0");
  PlanResult out;
  out.planner = planner;
  auto fail = [&](PlanStatus s, std::string why) {
    out.status = s;
    out.detail = std::move(why);
    out.trajectory = Trajectory{};
    out.search_trajectory = Trajectory{};
    return out;
  };
  const Eigen::Vector2d lo = map.min_corner(), hi = map.max_corner();
  auto in_bounds = [&](const Eigen::Vector2d& p) {
    return p.allFinite() && (p.array() >= lo.array()).all() && (p.array() < hi.array()).all();
  };
  auto fmt = [](const Eigen::Vector2d& p) {
    return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
  };
  if (!in_bounds(request.start)) return fail(PlanStatus::kStartOutOfBounds, "start " + fmt(request.start) + " is outside the map bounds");
  if (!in_bounds(request.goal)) return fail(PlanStatus::kGoalOutOfBounds, "goal " + fmt(request.goal) + " is outside the map bounds");
  if (map.in_collision(request.start)) {
    return fail(PlanStatus::kStartInCollision, "start " + fmt(request.start) + " is in collision (within the robot radius + margin of an obstacle, or on untraversable terrain)");
  }
  if (map.in_collision(request.goal)) {
    return fail(PlanStatus::kGoalInCollision, "goal " + fmt(request.goal) + " is in collision (within the robot radius + margin of an obstacle, or on untraversable terrain)");
  }
  const double speed = request.start_velocity.norm();
  if (!std::isfinite(speed) || speed > (1.0 + params.astar.start_speed_tolerance) * params.limits.v_max) {
    return fail(PlanStatus::kStartTooFast, "start speed " + std::to_string(speed) + " m/s exceeds v_max " +
                                               std::to_string(params.limits.v_max) + " m/s by more than " +
                                               std::to_string(100.0 * params.astar.start_speed_tolerance) + " %");
  }
  // ptnav with geodesic_heuristic: the search's goal distance field answers reachability too (the same
  // 8-connected cell chains as grid_reachable), so the grid is walked once.
  std::optional<GoalDistanceField> field;
  if (planner == PlannerKind::kPtnav && params.astar.geodesic_heuristic) field.emplace(map, request.goal, request.start);
  if (field ? !field->reachable() : !grid_reachable(map, request.start, request.goal)) {
    return fail(PlanStatus::kUnreachable, "goal " + fmt(request.goal) + " is unreachable: no collision-free corridor joins it to the start");
  }

  const double t0 = budget.now ? budget.now() : 0.0;
  auto elapsed = [&] { return budget.now ? budget.now() - t0 : 0.0; };
  const std::function<bool()> expired = [&] { return budget.now && budget.enforce_time && elapsed() > budget.seconds; };
  const double cpu0 = budget.cpu_now ? budget.cpu_now() : 0.0;
  const std::function<double()> cpu = [&] { return budget.cpu_now ? budget.cpu_now() - cpu0 : 0.0; };

  if (planner == PlannerKind::kPtnav) {
    const AstarResult search = kinodynamic_astar(params.astar, params.limits, map,
                                                 AstarQuery{request.start, request.start_velocity, request.goal,
                                                            request.previous, request.previous_time,
                                                            field ? &*field : nullptr},
                                                 expired);
    out.stats.search_time_s = elapsed();
    out.stats.search_cpu_s = cpu();
    out.stats.expansions = search.expansions;
    out.stats.nodes = search.nodes;
    out.stats.search_cost = search.cost;
    switch (search.status) {
      case AstarStatus::kReachedGoal: break;
      case AstarStatus::kBudgetExhausted: return fail(PlanStatus::kBudgetExhausted, "kinodynamic A*: " + search.detail);
      case AstarStatus::kNoPath: return fail(PlanStatus::kNoPath, "kinodynamic A*: " + search.detail);
      case AstarStatus::kStartInCollision: return fail(PlanStatus::kStartInCollision, "kinodynamic A*: " + search.detail);
      case AstarStatus::kGoalInCollision: return fail(PlanStatus::kGoalInCollision, "kinodynamic A*: " + search.detail);
      case AstarStatus::kGoalOutOfBounds: return fail(PlanStatus::kGoalOutOfBounds, "kinodynamic A*: " + search.detail);
      case AstarStatus::kStartTooFast: return fail(PlanStatus::kStartTooFast, "kinodynamic A*: " + search.detail);
    }
    out.trajectory = search.trajectory;
    out.search_trajectory = search.trajectory;
    out.detail = "kinodynamic A*: " + search.detail;
    if (params.optimise) optimise_search_result(map, request, params, search.trajectory, elapsed, cpu, expired, &out);
    else out.stats.optimiser_detail = "optimisation disabled";
  } else {
    const OmplPlanner which = planner == PlannerKind::kRrtStar ? OmplPlanner::kRrtStar
                              : planner == PlannerKind::kBitStar ? OmplPlanner::kBitStar
                                                                 : OmplPlanner::kSst;
    // The anytime solve gets solve_fraction of the budget, the simplification the rest (up to the
    // budget). Without a clock, OMPL still needs a bound: a fixed count of termination checks.
    int polls = 0;
    const double solve_s = std::clamp(params.ompl.solve_fraction, 0.0, 1.0) * budget.seconds;
    const std::function<bool()> stop = budget.now && budget.enforce_time ? std::function<bool()>([&] { return elapsed() > solve_s; })
                                                  : std::function<bool()>([&polls] { return ++polls > 200000; });
    const OmplResult r = plan_with_ompl(which, params.ompl, params.limits, map, request.start, request.start_velocity,
                                        request.goal, stop, budget.now && budget.enforce_time ? expired : std::function<bool()>{});
    out.stats.search_time_s = elapsed();
    out.stats.search_cpu_s = cpu();
    out.stats.expansions = r.vertices;
    if (!r.solved) return fail(PlanStatus::kBudgetExhausted, "OMPL " + r.detail + " (no solution within the budget)");
    out.trajectory = r.trajectory;
    out.detail = "OMPL " + r.detail;
    out.stats.optimiser_detail = "not applicable";
  }

  // Never return a trajectory through an obstacle.
  const double hit = first_collision_time(map, out.trajectory, params.check_dt);
  if (hit >= 0.0) {
    return fail(PlanStatus::kInternalError, std::string(to_string(planner)) + " returned a trajectory that collides at t = " +
                                                std::to_string(hit) + " s; discarded");
  }
  out.status = PlanStatus::kSuccess;
  return out;
}

}  // namespace ptnav
