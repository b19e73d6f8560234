#include "core/planning/kinodynamic_astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "core/planning/obvp.hpp"

namespace ptnav {
namespace {

struct Node {
  Eigen::Vector2d p, v;
  Eigen::Vector2d u{0.0, 0.0};  // input of the primitive that reached this node
  double tau{0.0};              // its duration [s]
  double g{0.0};                // cost so far
  double t{0.0};                // time so far [s]
  int parent{-1};
  bool closed{false};
};

void check_params(const KinodynamicAstarParams& p, const PlanningLimits& l) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("kinodynamic_astar: " + what); };
  if (p.m_u < 2) bad("m_u must be >= 2, got " + std::to_string(p.m_u));
  if (p.m_t < 1) bad("m_t must be >= 1, got " + std::to_string(p.m_t));
  if (!(p.tau > 0.0)) bad("tau must be > 0 s, got " + std::to_string(p.tau));
  if (!(p.w_t > 0.0) || !(p.w_e > 0.0)) bad("w_t and w_e must be > 0 (T* is finite only with w_t > 0)");
  if (p.w_o < 0.0 || p.w_te < 0.0 || p.w_tb < 0.0) bad("w_o, w_te, w_tb must be >= 0");
  if (!(p.lambda_heu > 0.0)) bad("lambda_heu must be > 0, got " + std::to_string(p.lambda_heu));
  if (p.max_expansions < 1) bad("max_expansions must be >= 1");
  if (!(l.v_max > 0.0) || !(l.a_max > 0.0)) bad("v_max and a_max must be > 0");
}

}  // namespace

const char* to_string(AstarStatus status) {
  switch (status) {
    case AstarStatus::kReachedGoal: return "reached_goal";
    case AstarStatus::kNoPath: return "no_path";
    case AstarStatus::kBudgetExhausted: return "budget_exhausted";
    case AstarStatus::kStartInCollision: return "start_in_collision";
    case AstarStatus::kGoalInCollision: return "goal_in_collision";
    case AstarStatus::kGoalOutOfBounds: return "goal_out_of_bounds";
    case AstarStatus::kStartTooFast: return "start_too_fast";
  }
  return "unknown";
}

GoalDistanceField::GoalDistanceField(const PlanningMap& map, const Eigen::Vector2d& goal, const Eigen::Vector2d& start)
    : lo_(map.min_corner()), res_(map.resolution()) {
  const Eigen::Vector2d hi = map.max_corner();
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo_.x()) / res_ - 1e-9)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo_.y()) / res_ - 1e-9)));
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  units_.assign(cells, kUnset);
  std::vector<std::uint8_t> state(cells, 0);  // 0 unknown, 1 free, 2 blocked
  auto index = [&](const Eigen::Vector2d& p) {
    const int i = std::clamp(static_cast<int>(std::floor((p.x() - lo_.x()) / res_)), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::floor((p.y() - lo_.y()) / res_)), 0, ny_ - 1);
    return j * nx_ + i;
  };
  const int g = index(goal), s = index(start);
  state[static_cast<std::size_t>(g)] = 1;
  state[static_cast<std::size_t>(s)] = 1;
  auto free = [&](int i, int j) {
    std::uint8_t& st = state[static_cast<std::size_t>(j * nx_ + i)];
    if (st == 0) st = map.in_collision(lo_ + res_ * Eigen::Vector2d(i + 0.5, j + 0.5)) ? 2 : 1;
    return st == 1;
  };
  // Dial's algorithm: tentative distances in a ring of 15 buckets (largest step 14).
  constexpr int kRing = 15;
  std::vector<std::vector<int>> ring(kRing);
  std::vector<std::uint32_t> tentative(cells, kUnset);
  tentative[static_cast<std::size_t>(g)] = 0;
  ring[0].push_back(g);
  std::size_t queued = 1;
  static constexpr int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr std::uint32_t w[8] = {10, 10, 10, 10, 14, 14, 14, 14};
  for (std::uint32_t d = 0; queued > 0; ++d) {
    if (d > radius_units_) break;
    std::vector<int>& bucket = ring[d % kRing];
    while (!bucket.empty()) {
      const int c = bucket.back();
      bucket.pop_back();
      --queued;
      if (units_[static_cast<std::size_t>(c)] != kUnset || tentative[static_cast<std::size_t>(c)] != d) continue;
      units_[static_cast<std::size_t>(c)] = d;
      ++settled_;
      if (c == s) {
        start_units_ = d;
        // Cells far beyond the start matter little to the search: settle up to 1.5 × its distance + 2 m.
        radius_units_ = d + d / 2 + static_cast<std::uint32_t>(std::ceil(20.0 / res_));
      }
      const int ci = c % nx_, cj = c / nx_;
      for (int k = 0; k < 8; ++k) {
        const int i = ci + di[k], j = cj + dj[k];
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        const std::size_t n = static_cast<std::size_t>(j * nx_ + i);
        if (units_[n] != kUnset || tentative[n] <= d + w[k] || !free(i, j)) continue;
        tentative[n] = d + w[k];
        ring[(d + w[k]) % kRing].push_back(static_cast<int>(n));
        ++queued;
      }
    }
  }
}

double GoalDistanceField::distance(const Eigen::Vector2d& p) const {
  const int i = std::clamp(static_cast<int>(std::floor((p.x() - lo_.x()) / res_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((p.y() - lo_.y()) / res_)), 0, ny_ - 1);
  std::uint32_t best = units_[static_cast<std::size_t>(j * nx_ + i)];
  if (best == kUnset) {
    static constexpr int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    static constexpr std::uint32_t w[8] = {10, 10, 10, 10, 14, 14, 14, 14};
    for (int k = 0; k < 8; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
      const std::uint32_t u = units_[static_cast<std::size_t>(b * nx_ + a)];
      if (u != kUnset) best = std::min(best, u + w[k]);
    }
  }
  if (best == kUnset) {
    // Not settled: beyond the settled radius (at least that far), or cut off from the goal.
    return radius_units_ != kUnset ? 0.1 * res_ * radius_units_ : std::numeric_limits<double>::infinity();
  }
  return 0.1 * res_ * best;
}

double path_cost(const KinodynamicAstarParams& params, const PlanningMap& map, const Trajectory& trajectory, double dt) {
  const double total = trajectory.duration();
  if (total <= 0.0) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(total / dt)));
  const double h = total / n;
  double cost = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * h;
    const Eigen::Vector2d p = trajectory.position(t);
    const double hc = map.terrain_cost(p);
    cost += (params.w_t + params.w_e * trajectory.acceleration(t).squaredNorm() +
             params.w_o * map.obstacle_density(p, params.d_s) + params.w_te * hc * hc) * h;
  }
  return cost;
}

AstarResult kinodynamic_astar(const KinodynamicAstarParams& params, const PlanningLimits& limits,
                              const PlanningMap& map, const AstarQuery& query,
                              const std::function<bool()>& should_stop) {
  check_params(params, limits);
  AstarResult result;
  const Eigen::Vector2d lo = map.min_corner(), hi = map.max_corner();
  const double res = map.resolution();
  auto in_bounds = [&](const Eigen::Vector2d& p) {
    return p.allFinite() && (p.array() >= lo.array()).all() && (p.array() < hi.array()).all();
  };
  auto fail = [&](AstarStatus s, std::string why) {
    result.status = s;
    result.detail = std::move(why);
    return result;
  };

  // Bad inputs first.
  if (!in_bounds(query.start)) return fail(AstarStatus::kStartInCollision, "start outside the map bounds");
  if (!in_bounds(query.goal)) return fail(AstarStatus::kGoalOutOfBounds, "goal outside the map bounds");
  if (map.in_collision(query.start)) return fail(AstarStatus::kStartInCollision, "start in collision (inflated obstacle or untraversable terrain)");
  if (map.in_collision(query.goal)) return fail(AstarStatus::kGoalInCollision, "goal in collision (inflated obstacle or untraversable terrain)");
  const double v0n = query.start_velocity.norm();
  if (!std::isfinite(v0n) || v0n > (1.0 + params.start_speed_tolerance) * limits.v_max) {
    return fail(AstarStatus::kStartTooFast, "start speed " + std::to_string(v0n) + " m/s exceeds v_max " +
                                                std::to_string(limits.v_max) + " m/s by more than the tolerance");
  }

  // Primitive inputs: m_u per axis, radially clipped into the disc of radius a_max.
  std::vector<Eigen::Vector2d> inputs;
  for (int ix = 0; ix < params.m_u; ++ix) {
    for (int iy = 0; iy < params.m_u; ++iy) {
      Eigen::Vector2d u(-limits.a_max + 2.0 * limits.a_max * ix / (params.m_u - 1),
                        -limits.a_max + 2.0 * limits.a_max * iy / (params.m_u - 1));
      if (u.norm() > limits.a_max) u *= limits.a_max / u.norm();
      inputs.push_back(u);
    }
  }

  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / res - 1e-9));
  auto key_of = [&](const Eigen::Vector2d& p) -> std::int64_t {
    const auto i = static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / res));
    const auto j = static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / res));
    return j * nx + i;
  };
  const double check_step = 0.9 * res;
  const double v_tol = limits.v_max * (1.0 + 1e-9), a_tol = limits.a_max * (1.0 + 1e-9);

  // The geodesic distance to the goal (geodesic_heuristic): the caller's field or our own.
  std::unique_ptr<GoalDistanceField> own_field;
  const GoalDistanceField* field = nullptr;
  if (params.geodesic_heuristic) {
    if (query.goal_distance == nullptr) own_field = std::make_unique<GoalDistanceField>(map, query.goal, query.start);
    field = query.goal_distance != nullptr ? query.goal_distance : own_field.get();
  }
  auto heuristic = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& v, double t) {
    double dist = (query.goal - p).norm();
    // The cell values are on the 8-connected grid (up to 8 % over the Euclidean length) between
    // cell centres: a cell diagonal less keeps the bound below any path from p.
    if (field != nullptr) dist = std::max(dist, std::min(field->distance(p) / 1.0824 - 1.5 * res, 1e6));
    const double t_min = dist / limits.v_max;
    double hval = params.lambda_heu *
                  obvp_optimal(p, v, query.goal, Eigen::Vector2d::Zero(), params.w_t, params.w_e, t_min).cost;
    if (query.previous && !query.previous->empty() && params.w_tb > 0.0) {
      const double tp = std::clamp(query.previous_time + t, 0.0, query.previous->duration());
      const Eigen::Vector2d dp = query.previous->position(tp) - p;
      const Eigen::Vector2d dv = query.previous->velocity(tp) - v;
      hval += params.w_tb * (dp.squaredNorm() + params.tb_velocity_weight * params.tb_velocity_weight * dv.squaredNorm());
    }
    return hval;
  };
  // Mean of the m_o and h² integrands at the given sample points.
  // With obstacle_count, m_o is instead the number of occupied cells within d_s of the node (the
  // primitive's end, sample n): the disc's fraction times its cell count π d_s² / res².
  const double disc_cells = M_PI * params.d_s * params.d_s / (map.resolution() * map.resolution());
  auto path_terms = [&](const auto& sample, int n) {
    double mo = 0.0, h2 = 0.0;
    for (int k = 1; k <= n; ++k) {
      const Eigen::Vector2d p = sample(k);
      if (!params.obstacle_count) mo += map.obstacle_density(p, params.d_s);
      const double hc = map.terrain_cost(p);
      h2 += hc * hc;
    }
    if (params.obstacle_count) mo = n * std::round(map.obstacle_density(sample(n), params.d_s) * disc_cells);
    return params.w_o * mo / n + params.w_te * h2 / n;
  };

  // The analytic shot from (p, v) to the goal at rest.
  auto try_shot = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& v, double* cost) -> std::optional<PolyPiece> {
    if (v.norm() > v_tol) return std::nullopt;
    const double t_min = (query.goal - p).norm() / limits.v_max;
    const ObvpSolution best = obvp_optimal(p, v, query.goal, Eigen::Vector2d::Zero(), params.w_t, params.w_e, t_min);
    for (const double scale : {1.0, 1.3, 1.7, 2.2}) {
      const double T = std::max(best.T * scale, 1e-3);
      const PolyPiece piece = obvp_piece(p, v, query.goal, Eigen::Vector2d::Zero(), T);
      Trajectory traj;
      traj.pieces.push_back(piece);
      // Acceleration is linear in t: its norm peaks at an end.
      if (traj.acceleration(0.0).norm() > a_tol || traj.acceleration(T).norm() > a_tol) continue;
      double vpeak = v.norm();
      const int n = std::max(2, static_cast<int>(std::ceil(T * std::max(limits.v_max, 1e-3) / check_step)));
      bool ok = true;
      for (int k = 1; k <= n && ok; ++k) {
        const double t = T * k / n;
        const double s = traj.velocity(t).norm();
        vpeak = std::max(vpeak, s);
        if (s > v_tol || map.in_collision(traj.position(t))) ok = false;
      }
      if (!ok) continue;
      *cost = obvp_cost(p, v, query.goal, Eigen::Vector2d::Zero(), T, params.w_t, params.w_e) +
              path_terms([&](int k) { return traj.position(T * k / n); }, n) * T;
      return piece;
    }
    return std::nullopt;
  };

  std::vector<Node> nodes;
  nodes.reserve(4096);
  std::unordered_map<std::int64_t, int> index;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  nodes.push_back(Node{query.start, query.start_velocity});
  index[key_of(query.start)] = 0;
  open.emplace(heuristic(query.start, query.start_velocity, 0.0), 0);

  // Already there: a stationary piece.
  if ((query.goal - query.start).norm() < 1e-6 && v0n < 1e-6) {
    result.status = AstarStatus::kReachedGoal;
    result.detail = "start is at the goal";
    result.trajectory.pieces.push_back(constant_acceleration_piece(query.start, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 1e-3));
    return result;
  }

  while (!open.empty()) {
    const auto [f, cur] = open.top();
    open.pop();
    if (nodes[static_cast<std::size_t>(cur)].closed) continue;
    nodes[static_cast<std::size_t>(cur)].closed = true;
    ++result.expansions;
    if (result.expansions > params.max_expansions) {
      return fail(AstarStatus::kBudgetExhausted, "node budget of " + std::to_string(params.max_expansions) + " expansions exhausted");
    }
    if ((result.expansions & 63) == 0 && should_stop && should_stop()) {
      return fail(AstarStatus::kBudgetExhausted, "time budget exhausted after " + std::to_string(result.expansions) + " expansions");
    }
    const Node n = nodes[static_cast<std::size_t>(cur)];

    // Early termination by a collision-free, limit-respecting analytic shot.
    const double shot_range = std::max(params.shot_radius, 2.0 * n.v.norm() * params.tau);
    if ((query.goal - n.p).norm() <= shot_range) {
      double shot_cost = 0.0;
      if (const auto shot = try_shot(n.p, n.v, &shot_cost)) {
        std::vector<PolyPiece> rev;
        rev.push_back(*shot);
        for (int k = cur; nodes[static_cast<std::size_t>(k)].parent >= 0; k = nodes[static_cast<std::size_t>(k)].parent) {
          const Node& c = nodes[static_cast<std::size_t>(k)];
          const Node& par = nodes[static_cast<std::size_t>(c.parent)];
          rev.push_back(constant_acceleration_piece(par.p, par.v, c.u, c.tau));
        }
        result.trajectory.pieces.assign(rev.rbegin(), rev.rend());
        result.cost = n.g + shot_cost;
        result.nodes = static_cast<int>(nodes.size());
        result.status = AstarStatus::kReachedGoal;
        result.detail = "reached the goal by an analytic shot after " + std::to_string(result.expansions) + " expansions";
        return result;
      }
    }

    // Expand the motion primitives.
    const std::int64_t parent_key = key_of(n.p);
    for (const Eigen::Vector2d& u : inputs) {
      for (int m = 1; m <= params.m_t; ++m) {
        const double tau = m * params.tau;
        const Eigen::Vector2d v1 = n.v + u * tau;
        if (v1.norm() > v_tol) continue;
        const Eigen::Vector2d p1 = n.p + n.v * tau + 0.5 * u * tau * tau;
        if (!in_bounds(p1)) continue;
        const std::int64_t key = key_of(p1);
        if (key == parent_key) continue;
        auto found = index.find(key);
        if (found != index.end() && nodes[static_cast<std::size_t>(found->second)].closed) continue;
        // Collision checks at <= check_step spacing (speed is convex along the primitive).
        const double len = std::max(n.v.norm(), v1.norm()) * tau;
        const int checks = std::max(1, static_cast<int>(std::ceil(len / check_step)));
        auto sample = [&](int k) {
          const double t = tau * k / checks;
          return Eigen::Vector2d(n.p + n.v * t + 0.5 * u * t * t);
        };
        bool free = true;
        for (int k = 1; k <= checks && free; ++k) free = !map.in_collision(sample(k));
        if (!free) continue;
        // (12) as printed (cost_per_duration false): only the time term is weighted by t_i.
        const double g = params.cost_per_duration
                             ? n.g + (params.w_t + params.w_e * u.squaredNorm()) * tau + path_terms(sample, checks) * tau
                             : n.g + params.w_t * tau + params.w_e * u.squaredNorm() + path_terms(sample, checks);
        if (found != index.end()) {
          // A better way into this cell: a new node (children of the old one keep their parent
          // intact, so every reconstructed path stays continuous); the old one is retired.
          Node& old = nodes[static_cast<std::size_t>(found->second)];
          if (g >= old.g) continue;
          old.closed = true;
          const int id = static_cast<int>(nodes.size());
          nodes.push_back(Node{p1, v1, u, tau, g, n.t + tau, cur, false});
          found->second = id;
          open.emplace(g + heuristic(p1, v1, n.t + tau), id);
        } else {
          const int id = static_cast<int>(nodes.size());
          nodes.push_back(Node{p1, v1, u, tau, g, n.t + tau, cur, false});
          index.emplace(key, id);
          open.emplace(g + heuristic(p1, v1, n.t + tau), id);
        }
      }
    }
  }
  result.nodes = static_cast<int>(nodes.size());
  return fail(AstarStatus::kNoPath, "open set empty after " + std::to_string(result.expansions) + " expansions: no path");
}

}  // namespace ptnav
