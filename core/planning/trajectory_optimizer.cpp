#include "core/planning/trajectory_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace ptnav {
namespace {

// Cubic of a positive violation x (C2), 0 otherwise. Returns f, *df.
double cubic_violation(double x, double* df) {
  if (x <= 0.0) {
    *df = 0.0;
    return 0.0;
  }
  *df = 3.0 * x * x;
  return x * x * x;
}

// EGO-Planner's collision penalty of c = d_c - d: c^3 on (0, d_c], C2 quadratic beyond. Returns f, *df/dc.
double collision_penalty(double c, double dc, double* df) {
  if (c <= 0.0) {
    *df = 0.0;
    return 0.0;
  }
  if (c <= dc) {
    *df = 3.0 * c * c;
    return c * c * c;
  }
  *df = 6.0 * dc * c - 3.0 * dc * dc;
  return (3.0 * dc * c - 3.0 * dc * dc) * c + dc * dc * dc;
}

// Penalty of a limit on one derivative vector `d` (2-D): the cubic of the relative violation
// x = d_k^2 / limit^2 - 1 per axis, or x = ||d||^2 / limit^2 - 1 on the norm. Relative, so the
// v, a and jerk terms weigh a 1 % excess alike. Adds d(penalty)/d(d) to *grad; returns the penalty.
double limit_penalty(const Eigen::Vector2d& d, double limit, bool per_axis, Eigen::Vector2d* grad) {
  const double inv2 = 1.0 / (limit * limit);
  double df = 0.0;
  if (!per_axis) {
    const double f = cubic_violation(d.squaredNorm() * inv2 - 1.0, &df);
    *grad += 2.0 * inv2 * df * d;
    return f;
  }
  double f = 0.0;
  for (int a = 0; a < 2; ++a) {
    f += cubic_violation(d(a) * d(a) * inv2 - 1.0, &df);
    (*grad)(a) += 2.0 * inv2 * df * d(a);
  }
  return f;
}

// Smoothing of ||p_dot|| in the terrain integral [m/s].
constexpr double kSpeedEps = 1e-6;

bool finite_input(const OptimizerInput& in) {
  return in.head.allFinite() && in.tail.allFinite() && in.waypoints.allFinite() && in.durations.allFinite();
}

std::string input_problem(const TrajectoryOptimizerParams& p, const OptimizerInput& in) {
  const Eigen::Index n = in.durations.size();
  if (n < 1) return "no pieces (durations is empty)";
  if (in.waypoints.cols() != n - 1)
    return "expected " + std::to_string(n - 1) + " inner waypoints for " + std::to_string(n) + " pieces, got " +
           std::to_string(in.waypoints.cols());
  if (!finite_input(in)) return "non-finite number in the boundary conditions, waypoints or durations";
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(in.durations(i) > 0.0)) return "duration " + std::to_string(i) + " is " + std::to_string(in.durations(i)) + ", must be > 0";
  if (!(p.max_vel > 0.0) || !(p.max_acc > 0.0) || !(p.max_jerk > 0.0)) return "limits must be positive";
  if (p.samples_per_piece < 1) return "samples_per_piece must be >= 1";
  if (!(p.check_dt > 0.0)) return "check_dt must be positive";
  if (!(p.clearance_margin >= 0.0)) return "clearance_margin must be >= 0";
  // Fixed boundary states beyond the limits cannot be repaired by the optimiser.
  const auto size = [&](const Eigen::Vector2d& v) { return p.per_axis_limits ? v.lpNorm<Eigen::Infinity>() : v.norm(); };
  const double tol = 1.0 + p.limit_tolerance;
  const char* names[2] = {"start", "goal"};
  const Eigen::Matrix<double, 2, 3>* ends[2] = {&in.head, &in.tail};
  for (int e = 0; e < 2; ++e) {
    if (size(ends[e]->col(1)) > tol * p.max_vel)
      return std::string(names[e]) + " velocity " + std::to_string(size(ends[e]->col(1))) + " m/s exceeds max_vel " +
             std::to_string(p.max_vel) + " m/s";
    if (size(ends[e]->col(2)) > tol * p.max_acc)
      return std::string(names[e]) + " acceleration " + std::to_string(size(ends[e]->col(2))) +
             " m/s^2 exceeds max_acc " + std::to_string(p.max_acc) + " m/s^2";
  }
  return {};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Input from a trajectory

OptimizerInput make_optimizer_input(const Trajectory& guess, double piece_length) {
  if (guess.empty()) throw std::invalid_argument("make_optimizer_input: empty trajectory");
  if (!(piece_length > 0.0))
    throw std::invalid_argument("make_optimizer_input: piece_length must be > 0, got " + std::to_string(piece_length));
  const double total = guess.duration();
  if (!(total > 0.0)) throw std::invalid_argument("make_optimizer_input: trajectory duration must be > 0");
  OptimizerInput in;
  for (int k = 0; k < 3; ++k) {
    in.head.col(k) = guess.eval(0.0, k);
    in.tail.col(k) = guess.eval(total, k);
  }
  // Cumulative arc length on a fine time grid.
  const int samples = std::max(100, static_cast<int>(std::ceil(total / 0.01)));
  std::vector<double> arc(static_cast<std::size_t>(samples) + 1, 0.0);
  Eigen::Vector2d prev = guess.eval(0.0);
  std::size_t piece = 0;  // the piece holding the sample time (times increase)
  double piece_start = 0.0;
  for (int s = 1; s <= samples; ++s) {
    const double t = total * s / samples;
    while (piece + 1 < guess.pieces.size() && t - piece_start > guess.pieces[piece].duration) {
      piece_start += guess.pieces[piece].duration;
      ++piece;
    }
    const PolyPiece& pp = guess.pieces[piece];
    const Eigen::Vector2d p = pp.eval(std::clamp(t - piece_start, 0.0, pp.duration));
    arc[static_cast<std::size_t>(s)] = arc[static_cast<std::size_t>(s) - 1] + (p - prev).norm();
    prev = p;
  }
  const double length = arc.back();
  const int n = std::max(1, static_cast<int>(std::lround(length / piece_length)));
  // Junction times at equal arc length, blended 9:1 with equal time so no piece gets a
  // vanishing duration where the guess stands still.
  std::vector<double> times(static_cast<std::size_t>(n) + 1, 0.0);
  times.back() = total;
  std::size_t s = 0;
  for (int k = 1; k < n; ++k) {
    const double target = length * k / n;
    while (s + 1 < arc.size() && arc[s + 1] < target) ++s;
    const double seg = arc[s + 1] - arc[s];
    const double frac = seg > 0.0 ? (target - arc[s]) / seg : 0.0;
    const double t_arc = total * (static_cast<double>(s) + frac) / samples;
    times[static_cast<std::size_t>(k)] = 0.9 * t_arc + 0.1 * total * k / n;
  }
  in.durations.resize(n);
  in.waypoints.resize(2, n - 1);
  for (int k = 0; k < n; ++k) {
    in.durations(k) = times[static_cast<std::size_t>(k) + 1] - times[static_cast<std::size_t>(k)];
    if (k + 1 < n) in.waypoints.col(k) = guess.eval(times[static_cast<std::size_t>(k) + 1]);
  }
  in.guide = guess;
  return in;
}

// ---------------------------------------------------------------------------------------------
// TrajectoryCost

// A point the map reports free keeps at least the robot radius + safety margin from every
// obstacle it inflates (0.4 m of the grid map's 0.59 m inflation radius; the whole radius on the
// analytic maps of the tests), so a guess closer than this fraction of the inflation radius
// passes an obstacle the map does not inflate: a drop or a step (a plank's, a ramp's edge).
constexpr double kDropFraction = 0.5;

TrajectoryCost::TrajectoryCost(const TrajectoryOptimizerParams& params, const PlanningMap& map,
                               const OptimizerInput& input)
    : params_(params), map_(map), n_(static_cast<int>(input.durations.size())) {
  if (n_ < 1 || input.waypoints.cols() != n_ - 1)
    throw std::invalid_argument("TrajectoryCost: " + std::to_string(n_) + " durations need " +
                                std::to_string(std::max(0, n_ - 1)) + " waypoints, got " +
                                std::to_string(input.waypoints.cols()));
  minco_ = MincoS3(input.head, input.tail, n_);
  grad_c_ = Eigen::MatrixX2d::Zero(6 * n_, 2);
  grad_t_ = Eigen::VectorXd::Zero(n_);
  q_ = input.waypoints;
  grad_q_ = Eigen::Matrix2Xd::Zero(2, n_ - 1);
  t_ = input.durations;
  obstacle_scale_ = Eigen::VectorXd::Ones(n_);
  if (params_.corridor_clearance && !params_.waypoint_penalties && params_.weight_obstacle != 0.0 &&
      input.waypoints.allFinite() && input.durations.allFinite() && (input.durations.array() > 0.0).all())
    certify_corridor(input);
  if (params_.guide_tube && !params_.waypoint_penalties && params_.weight_obstacle != 0.0 && !input.guide.empty() &&
      input.durations.allFinite() && (input.durations.array() > 0.0).all())
    build_tube(input);
}

void TrajectoryCost::build_tube(const OptimizerInput& input) {
  // The guide as a polyline (every kTubeDt of its time) with the free half-width across it at each
  // point, negative where it is no corridor; each sample's expected point is the one at the same
  // place in the guess's time (piece i spans the durations before it + durations(i)).
  const int nt = std::max(1, params_.samples_per_piece);
  const Trajectory& g = input.guide;
  const double end = g.duration(), res = map_.resolution(), ds = 0.25 * res;
  const double reach = params_.tube_width;  // probe this far each side: a corridor narrower than it is bounded within it
  const double inflation = map_.inflation_radius();
  const int m = std::max(1, static_cast<int>(std::ceil(end / kTubeDt)));
  tube_points_.resize(2, m + 1);
  tube_radius_.assign(static_cast<std::size_t>(m) + 1, -1.0);
  bool any = false;
  for (int k = 0; k <= m; ++k) {
    const double t = std::min(k * kTubeDt, end);
    const Eigen::Vector2d c = g.position(t);
    tube_points_.col(k) = c;
    Eigen::Vector2d v = g.velocity(t);
    if (v.norm() < 1e-3) v = g.position(std::min(end, t + 0.2)) - g.position(std::max(0.0, t - 0.2));
    if (v.norm() < 1e-6 || map_.in_collision(c)) continue;
    // Only beside an obstacle the map does not inflate (a drop, a step: a plank's or ramp's edge),
    // as corridor_clearance's test: between inflated obstacles J_o alone keeps the result free.
    double dist = 0.0;
    Eigen::Vector2d grad;
    if (!(inflation > 0.0) || !obstacle_distance(c, kDropFraction * inflation, &dist, &grad) ||
        dist >= kDropFraction * inflation)
      continue;
    const Eigen::Vector2d nrm(-v.y() / v.norm(), v.x() / v.norm());
    bool bound_a = false, bound_b = false;
    const double a = free_extent(map_, c, nrm, reach, ds, &bound_a), b = free_extent(map_, c, -nrm, reach, ds, &bound_b);
    if (!bound_a || !bound_b || a + b >= params_.tube_width) continue;  // not a corridor here
    // Centred on the free interval (the path may hug one side of it), half its width less half a cell.
    tube_points_.col(k) = c + 0.5 * (a - b) * nrm;
    tube_radius_[static_cast<std::size_t>(k)] = std::max(0.5 * res, 0.5 * (a + b) - 0.5 * res);
    any = true;
  }
  if (!any) {
    tube_radius_.clear();
    return;
  }
  tube_expected_.assign(static_cast<std::size_t>(n_ * (nt + 1)), 0);
  double t0 = 0.0;
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j <= nt; ++j)
      tube_expected_[static_cast<std::size_t>(i * (nt + 1) + j)] =
          std::clamp(static_cast<int>(std::lround((t0 + input.durations(i) * j / nt) / kTubeDt)), 0, m);
    t0 += input.durations(i);
  }
}

bool TrajectoryCost::tube_nearest(int expected, const Eigen::Vector2d& p, Eigen::Vector2d* nearest, double* radius,
                                  double* weight) const {
  // From the expected point, downhill along the polyline to the nearest vertex (a corridor is
  // locally straight: the first local minimum within kTubeWalk points), then the nearest point of
  // the two segments at it. Radius and weight are interpolated along the segment (a vertex with
  // no tube has weight 0 and its neighbour's radius), so the penalty is continuous in p as the
  // nearest point moves from segment to segment.
  const int m = static_cast<int>(tube_points_.cols()) - 1;
  const auto d2 = [&](int k) { return (tube_points_.col(k) - p).squaredNorm(); };
  int k = expected;
  for (int step = 0; step < kTubeWalk; ++step) {
    if (k > 0 && d2(k - 1) < d2(k)) --k;
    else if (k < m && d2(k + 1) < d2(k)) ++k;
    else break;
  }
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int side = -1; side <= 1; side += 2) {
    const int k2 = std::clamp(k + side, 0, m);
    const double ra = tube_radius_[static_cast<std::size_t>(k)], rb = tube_radius_[static_cast<std::size_t>(k2)];
    if (!(ra > 0.0) && !(rb > 0.0)) continue;
    const Eigen::Vector2d a = tube_points_.col(k), ab = tube_points_.col(k2) - a;
    const double l2 = ab.squaredNorm();
    const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + u * ab;
    const double dq = (q - p).squaredNorm();
    if (dq >= best) continue;
    best = dq;
    found = true;
    *nearest = q;
    const double r0 = ra > 0.0 ? ra : rb, r1 = rb > 0.0 ? rb : ra;
    *radius = (1.0 - u) * r0 + u * r1;
    *weight = (1.0 - u) * (ra > 0.0 ? 1.0 : 0.0) + u * (rb > 0.0 ? 1.0 : 0.0);
  }
  return found;
}


void TrajectoryCost::certify_corridor(const OptimizerInput& input) {
  const double inflation = map_.inflation_radius();
  if (!(inflation > 0.0)) return;
  const double dc = inflation + params_.clearance_margin;
  // The floor of g: a guess that touches an obstacle cell still gets a finite scale.
  const double floor = 0.25 * map_.resolution();
  minco_.set_parameters(input.waypoints, input.durations);
  const Trajectory guess = minco_.trajectory();
  const int samples = 4 * std::max(1, params_.samples_per_piece);
  for (int i = 0; i < n_; ++i) {
    const PolyPiece& piece = guess.pieces[static_cast<std::size_t>(i)];
    double g = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= samples; ++j) {
      double d = 0.0;
      Eigen::Vector2d grad;
      if (obstacle_distance(piece.eval(piece.duration * j / samples), dc, &d, &grad)) g = std::min(g, d);
    }
    if (g < kDropFraction * inflation) obstacle_scale_(i) = dc / std::max(g, floor);
  }
}

void TrajectoryCost::set_weights(double weight_obstacle, double weight_dynamics) {
  params_.weight_obstacle = weight_obstacle;
  params_.weight_dynamics = weight_dynamics;
}

Eigen::VectorXd TrajectoryCost::pack(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations) const {
  Eigen::VectorXd x(2 * (n_ - 1) + n_);
  for (int i = 0; i + 1 < n_; ++i) x.segment<2>(2 * i) = q.col(i);
  for (int i = 0; i < n_; ++i) x(2 * (n_ - 1) + i) = tau_from_duration(durations(i));
  return x;
}

void TrajectoryCost::unpack(const Eigen::VectorXd& x, Eigen::Matrix2Xd* q, Eigen::VectorXd* durations) const {
  q->resize(2, n_ - 1);
  durations->resize(n_);
  for (int i = 0; i + 1 < n_; ++i) q->col(i) = x.segment<2>(2 * i);
  for (int i = 0; i < n_; ++i) (*durations)(i) = duration_from_tau(x(2 * (n_ - 1) + i));
}

double TrajectoryCost::evaluate_x(const Eigen::VectorXd& x, Eigen::VectorXd* grad) {
  unpack(x, &q_, &t_);
  const double f = evaluate(q_, t_, &grad_q_, &grad_t_);
  for (int i = 0; i + 1 < n_; ++i) grad->segment<2>(2 * i) = grad_q_.col(i);
  for (int i = 0; i < n_; ++i)
    (*grad)(2 * (n_ - 1) + i) = grad_t_(i) * duration_from_tau_derivative(x(2 * (n_ - 1) + i));
  return f;
}

double TrajectoryCost::evaluate(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations, Eigen::Matrix2Xd* grad_q,
                                Eigen::VectorXd* grad_t, CostBreakdown* breakdown) {
  const TrajectoryOptimizerParams& p = params_;
  minco_.set_parameters(q, durations);
  grad_c_.setZero();
  grad_t_.setZero();

  // Time and energy.
  CostBreakdown b;
  b.time = durations.sum();
  b.energy = minco_.energy();
  if (p.weight_energy != 0.0) {
    minco_.add_energy_gradient(&grad_c_, &grad_t_);
    grad_c_ *= p.weight_energy;
    grad_t_ *= p.weight_energy;
  }
  grad_t_.array() += p.weight_time;

  // Sampled penalties (trapezoid rule on N_t intervals per piece).
  const Eigen::MatrixX2d& coeffs = minco_.coeffs();
  const int nt = p.samples_per_piece;
  const double dc = map_.inflation_radius() + p.clearance_margin;
  // The map's bounds count as obstacles (in_collision is true outside them); they are kept at
  // one map cell with the same penalty shape, its violation scaled by d_c / margin so that it
  // reaches d_c^3 at the edge, as an obstacle's does at its surface (unscaled, a one-cell margin
  // gave a force ~500x weaker than J_o's, and J_o pushed paths squeezed along the edge outside).
  const Eigen::Vector2d lo = map_.min_corner(), hi = map_.max_corner();
  const double bound_margin = std::max(map_.resolution(), 1e-3);
  const double bound_scale = std::max(dc, bound_margin) / bound_margin;
  double j_o = 0.0, j_d = 0.0, j_h = 0.0, weighted = 0.0;
  for (int i = 0; i < n_; ++i) {
    const Eigen::Matrix<double, 6, 2> c = coeffs.block<6, 2>(6 * i, 0);
    const Eigen::Vector2d c0 = c.row(0).transpose(), c1 = c.row(1).transpose(), c2 = c.row(2).transpose(),
                          c3 = c.row(3).transpose(), c4 = c.row(4).transpose(), c5 = c.row(5).transpose();
    const double step = durations(i) / nt;
    Eigen::Matrix<double, 6, 2> gc = Eigen::Matrix<double, 6, 2>::Zero();
    double gt = 0.0;
    for (int j = 0; j <= nt; ++j) {
      const double alpha = static_cast<double>(j) / nt;
      const double s1 = alpha * durations(i), s2 = s1 * s1, s3 = s2 * s1, s4 = s3 * s1, s5 = s4 * s1;
      const Eigen::Vector2d pos = c0 + s1 * (c1 + s1 * (c2 + s1 * (c3 + s1 * (c4 + s1 * c5))));
      const Eigen::Vector2d vel = c1 + s1 * (2.0 * c2 + s1 * (3.0 * c3 + s1 * (4.0 * c4 + s1 * 5.0 * c5)));
      const Eigen::Vector2d acc = 2.0 * c2 + s1 * (6.0 * c3 + s1 * (12.0 * c4 + s1 * 20.0 * c5));
      const Eigen::Vector2d jer = 6.0 * c3 + s1 * (24.0 * c4 + s1 * 60.0 * c5);
      const Eigen::Vector2d snp = 24.0 * c4 + s1 * 120.0 * c5;
      Eigen::Vector2d gp = Eigen::Vector2d::Zero(), gv = Eigen::Vector2d::Zero(), ga = Eigen::Vector2d::Zero(),
                      gj = Eigen::Vector2d::Zero();
      double f = 0.0;  // weighted integrand

      // J_o: virtual collision force.
      double dist = 0.0;
      Eigen::Vector2d dist_grad;
      // corridor_clearance: d' = scale * d on a piece whose guess passes a drop closer than the
      // inflation radius (scale = d_c / g), so only d < d_c / scale is looked up.
      const double scale = obstacle_scale_(i);
      if (!p.waypoint_penalties && p.weight_obstacle != 0.0 && obstacle_distance(pos, dc / scale, &dist, &dist_grad)) {
        double dpen = 0.0;
        const double pen = collision_penalty(dc - scale * dist, dc, &dpen);
        if (pen > 0.0) {
          j_o += (j == 0 || j == nt ? 0.5 : 1.0) * step * pen;
          f += p.weight_obstacle * pen;
          gp -= p.weight_obstacle * dpen * scale * dist_grad;
        }
      }
      if (p.weight_obstacle != 0.0) {
        for (int a = 0; a < 2; ++a) {
          for (int side = 0; side < 2; ++side) {
            // Distance inside the bound along axis a; its gradient is +-e_a.
            const double d = side == 0 ? pos(a) - lo(a) : hi(a) - pos(a);
            if (d >= bound_margin) continue;
            double dpen = 0.0;
            const double pen = collision_penalty(bound_scale * (bound_margin - d), dc, &dpen);
            if (pen > 0.0) {
              j_o += (j == 0 || j == nt ? 0.5 : 1.0) * step * pen;
              f += p.weight_obstacle * pen;
              gp(a) -= p.weight_obstacle * dpen * bound_scale * (side == 0 ? 1.0 : -1.0);
            }
          }
        }
      }
      // guide_tube: within the free half-width of the guess's path on its narrow stretches.
      Eigen::Vector2d near;
      double r = 0.0, tw = 0.0;
      if (!tube_radius_.empty() && p.weight_obstacle != 0.0 &&
          tube_nearest(tube_expected_[static_cast<std::size_t>(i * (nt + 1) + j)], pos, &near, &r, &tw)) {
        const Eigen::Vector2d e = pos - near;
        const double len = e.norm();
        if (len > r && tw > 0.0) {
          // (nearest point, radius and weight held fixed: the distance's gradient is e / |e|)
          const double sc = dc / r, x = sc * (len - r);
          const double pen = tw * x * x * x;
          j_o += (j == 0 || j == nt ? 0.5 : 1.0) * step * pen;
          f += p.weight_obstacle * pen;
          gp += p.weight_obstacle * tw * 3.0 * x * x * sc * e / len;
        }
      }
      // J_d: velocity, acceleration and jerk limits.
      if (!p.waypoint_penalties && p.weight_dynamics != 0.0) {
        Eigen::Vector2d gv_d = Eigen::Vector2d::Zero(), ga_d = Eigen::Vector2d::Zero(), gj_d = Eigen::Vector2d::Zero();
        const double pen = limit_penalty(vel, p.max_vel, p.per_axis_limits, &gv_d) +
                           limit_penalty(acc, p.max_acc, p.per_axis_limits, &ga_d) +
                           limit_penalty(jer, p.max_jerk, p.per_axis_limits, &gj_d);
        if (pen > 0.0) {
          j_d += (j == 0 || j == nt ? 0.5 : 1.0) * step * pen;
          f += p.weight_dynamics * pen;
          gv += p.weight_dynamics * gv_d;
          ga += p.weight_dynamics * ga_d;
          gj += p.weight_dynamics * gj_d;
        }
      }
      // J_h: terrain line integral.
      if (p.weight_terrain != 0.0) {
        Eigen::Vector2d gh = Eigen::Vector2d::Zero();
        const double h = map_.terrain_cost(pos, &gh);
        if (h != 0.0 || gh.squaredNorm() > 0.0) {
          const double speed = std::sqrt(vel.squaredNorm() + kSpeedEps * kSpeedEps);
          j_h += (j == 0 || j == nt ? 0.5 : 1.0) * step * h * speed;
          f += p.weight_terrain * h * speed;
          gp += p.weight_terrain * speed * gh;
          gv += p.weight_terrain * h / speed * vel;
        }
      }
      if (f == 0.0 && gp.isZero(0.0) && gv.isZero(0.0) && ga.isZero(0.0) && gj.isZero(0.0)) continue;

      // Accumulate: d/dc of w*step*f, and d/dT_i via the step (step = T_i/N_t) and the moving
      // sample time s = alpha*T_i.
      const double w = (j == 0 || j == nt) ? 0.5 : 1.0;
      weighted += w * step * f;
      // d/dc_k of p, v, a, jerk at s are the k-th entries of (1, s, .., s^5) and its derivatives.
      const double ws = w * step;
      gc.row(0) += ws * gp.transpose();
      gc.row(1) += ws * (s1 * gp + gv).transpose();
      gc.row(2) += ws * (s2 * gp + 2.0 * s1 * gv + 2.0 * ga).transpose();
      gc.row(3) += ws * (s3 * gp + 3.0 * s2 * gv + 6.0 * s1 * ga + 6.0 * gj).transpose();
      gc.row(4) += ws * (s4 * gp + 4.0 * s3 * gv + 12.0 * s2 * ga + 24.0 * s1 * gj).transpose();
      gc.row(5) += ws * (s5 * gp + 5.0 * s4 * gv + 20.0 * s3 * ga + 60.0 * s2 * gj).transpose();
      gt += w * (f / nt + step * alpha * (gp.dot(vel) + gv.dot(acc) + ga.dot(jer) + gj.dot(snp)));
    }
    // The paper-literal J_o / J_d at the waypoint that starts piece i (s = 0: p = c0, v = c1,
    // a = 2 c2, jerk = 6 c3), plain sums (no time weight, so no duration gradient at s = 0).
    if (p.waypoint_penalties) {
      if (p.weight_obstacle != 0.0) {
        double dist = 0.0;
        Eigen::Vector2d dist_grad;
        if (obstacle_distance(c0, dc, &dist, &dist_grad) && dc - dist > 0.0) {
          const double x = dc - dist;
          j_o += x * x * x;
          weighted += p.weight_obstacle * x * x * x;
          gc.row(0) -= (p.weight_obstacle * 3.0 * x * x * dist_grad).transpose();
        }
      }
      if (p.weight_dynamics != 0.0 && i > 0) {
        const Eigen::Vector2d d[3] = {c1, 2.0 * c2, 6.0 * c3};
        const double lim[3] = {p.max_vel, p.max_acc, p.max_jerk};
        const double chain[3] = {1.0, 2.0, 6.0};
        for (int k = 0; k < 3; ++k) {
          for (int a = 0; a < (p.per_axis_limits ? 2 : 1); ++a) {
            const double sq = p.per_axis_limits ? d[k](a) * d[k](a) : d[k].squaredNorm();
            const double x = sq - lim[k] * lim[k];
            if (x <= 0.0) continue;
            j_d += x;
            weighted += p.weight_dynamics * x;
            Eigen::Vector2d g = p.per_axis_limits ? Eigen::Vector2d(Eigen::Vector2d::Unit(a) * 2.0 * d[k](a)) : Eigen::Vector2d(2.0 * d[k]);
            gc.row(k + 1) += (p.weight_dynamics * chain[k] * g).transpose();
          }
        }
      }
    }
    grad_c_.block<6, 2>(6 * i, 0) += gc;
    grad_t_(i) += gt;
  }

  b.obstacle = j_o;
  b.dynamics = j_d;
  b.terrain = j_h;
  b.total = p.weight_time * b.time + p.weight_energy * b.energy + weighted;
  if (breakdown != nullptr) *breakdown = b;
  if (grad_q != nullptr && grad_t != nullptr) {
    minco_.propagate_gradient(&grad_c_, &grad_t_, grad_q);
    *grad_t = grad_t_;
  }
  return b.total;
}

// ---------------------------------------------------------------------------------------------
// Post-check and the optimiser

const char* to_string(OptimizeStatus status) {
  switch (status) {
    case OptimizeStatus::kSuccess: return "success";
    case OptimizeStatus::kCollision: return "collision";
    case OptimizeStatus::kLimitsViolated: return "limits_violated";
    case OptimizeStatus::kInvalidInput: return "invalid_input";
    case OptimizeStatus::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

namespace {

// " (t 3.10 .. 8.20 s, first at (x, y))": where a result collides.
std::string fmt_collision(const TrajectoryCheck& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, " (t %.2f .. %.2f s, first at (%.2f, %.2f))", c.first_collision_t, c.last_collision_t,
                c.first_collision.x(), c.first_collision.y());
  return buf;
}

}  // namespace

TrajectoryCheck check_trajectory(const TrajectoryOptimizerParams& params, const PlanningMap& map,
                                 const Trajectory& traj, double dt) {
  TrajectoryCheck check;
  check.min_clearance = std::numeric_limits<double>::infinity();
  const auto size = [&](const Eigen::Vector2d& v) { return params.per_axis_limits ? v.lpNorm<Eigen::Infinity>() : v.norm(); };
  const double slack = params.collision_slack * map.resolution();
  for_each_sample(traj, dt, [&](double t, const PolyPiece& piece, double s) {
    const Eigen::Vector2d pos = piece.eval(s);
    if (params.collision_slack > 0.0 ? deep_collision(map, pos, slack) : map.in_collision(pos)) {
      if (check.collisions++ == 0) {
        check.first_collision_t = t;
        check.first_collision = pos;
      }
      check.last_collision_t = t;
    }
    double dist = 0.0;
    Eigen::Vector2d grad;
    if (map.obstacle_distance(pos, std::numeric_limits<double>::infinity(), &dist, &grad))
      check.min_clearance = std::min(check.min_clearance, std::max(0.0, dist));
    check.max_vel = std::max(check.max_vel, size(piece.eval(s, 1)));
    check.max_acc = std::max(check.max_acc, size(piece.eval(s, 2)));
    check.max_jerk = std::max(check.max_jerk, size(piece.eval(s, 3)));
    return true;
  });
  return check;
}

OptimizeResult optimize_trajectory(const TrajectoryOptimizerParams& params, const PlanningMap& map,
                                   const OptimizerInput& input, const std::function<bool()>& should_stop) {
  OptimizeResult result;
  if (const std::string problem = input_problem(params, input); !problem.empty()) {
    result.status = OptimizeStatus::kInvalidInput;
    result.detail = problem;
    return result;
  }
  TrajectoryCost cost(params, map, input);
  const Eigen::VectorXd x0 = cost.pack(input.waypoints, input.durations);
  {
    Eigen::Matrix2Xd gq;
    Eigen::VectorXd gt;
    (void)cost.evaluate(input.waypoints, input.durations, &gq, &gt, &result.initial_cost);
    if (!std::isfinite(result.initial_cost.total) || !gq.allFinite() || !gt.allFinite()) {
      result.status = OptimizeStatus::kNumericalFailure;
      result.detail = "the cost or its gradient is not finite at the initial guess";
      return result;
    }
  }

  LbfgsParams lp;
  lp.mem_size = params.memory_size;
  lp.g_epsilon = 0.0;  // nonsmooth-safe, as GCOPTER
  lp.past = params.past;
  lp.delta = params.rel_cost_tol;
  lp.max_iterations = params.max_iterations;
  const LbfgsCost f = [&cost](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return cost.evaluate_x(x, g); };
  LbfgsProgress progress;
  if (should_stop) progress = [&should_stop](const Eigen::VectorXd&, double, int) { return should_stop(); };

  double w_o = params.weight_obstacle, w_d = params.weight_dynamics;
  Eigen::VectorXd x = x0;
  for (int attempt = 0; attempt <= params.max_restarts; ++attempt) {
    result.restarts = attempt;
    cost.set_weights(w_o, w_d);
    if (attempt == 0 || !params.warm_restarts) x = x0;
    const LbfgsResult r = lbfgs_minimize(lp, f, &x, progress);
    result.iterations += r.iterations;
    result.evaluations += r.evaluations;
    result.solver_status = r.status;
    Eigen::Matrix2Xd q;
    Eigen::VectorXd t;
    cost.unpack(x, &q, &t);
    (void)cost.evaluate(q, t, nullptr, nullptr, &result.cost);
    result.trajectory = cost.trajectory();
    result.check = check_trajectory(params, map, result.trajectory, params.check_dt);
    const TrajectoryCheck& c = result.check;
    const double tol = 1.0 + params.limit_tolerance;
    const bool collides = c.collisions > 0;
    const bool over = c.max_vel > tol * params.max_vel || c.max_acc > tol * params.max_acc ||
                      c.max_jerk > tol * params.max_jerk;
    if (!collides && !over) {
      result.status = OptimizeStatus::kSuccess;
      break;
    }
    result.status = collides ? OptimizeStatus::kCollision : OptimizeStatus::kLimitsViolated;
    if (r.status == LbfgsStatus::kCanceled) break;  // out of budget: no restart
    if (collides) w_o *= params.weight_growth;
    if (over) w_d *= params.weight_growth;
  }
  const TrajectoryCheck& c = result.check;
  result.detail = std::string(to_string(result.status)) + " after " + std::to_string(result.restarts + 1) +
                  " solve(s), " + std::to_string(result.iterations) + " iterations (last: " +
                  lbfgs_strerror(result.solver_status) + "); duration " + std::to_string(result.trajectory.duration()) +
                  " s, " + std::to_string(c.collisions) + " colliding samples" +
                  (c.collisions > 0 ? fmt_collision(c) : std::string()) + ", max v/a/j " + std::to_string(c.max_vel) +
                  "/" + std::to_string(c.max_acc) + "/" + std::to_string(c.max_jerk) + ", min clearance " +
                  std::to_string(c.min_clearance) + " m";
  return result;
}

}  // namespace ptnav
