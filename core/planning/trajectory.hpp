#pragma once
// A planar trajectory made of polynomial pieces (degree <= 5), the common currency of the
// high-level planner: the kinodynamic A* path (quadratic pieces), the MINCO result (quintic
// pieces), the OMPL baselines (time-parameterised), and the local-target rule all use it.
// Positions are in the world frame W [m], time since the trajectory's start [s].
#include <algorithm>
#include <vector>

#include <Eigen/Core>

namespace ptnav {

// One piece: p(s) = sum_k coeffs.col(k) * s^k for s in [0, duration].
struct PolyPiece {
  double duration{0.0};                                    // [s], > 0
  Eigen::Matrix<double, 2, 6> coeffs{Eigen::Matrix<double, 2, 6>::Zero()};  // column k = coefficient of s^k
  bool operator==(const PolyPiece&) const = default;
  // Derivative `order` (0..5) at s in [0, duration] (not clamped).
  Eigen::Vector2d eval(double s, int order = 0) const;
};

// A sequence of pieces, continuous where its producer made it so. Empty means "no trajectory".
struct Trajectory {
  std::vector<PolyPiece> pieces;  // in time order
  double start_time{0.0};         // time of the first piece's start on the caller's clock [s]
  // The plan's clock held back by this much: a robot that spent longer on a local target than the
  // plan gave it (a target held to its prescribed time T, LocalTargetParams::hold_plan_clock) is
  // on schedule again where the target lies on the plan [s].
  double delay{0.0};
  bool operator==(const Trajectory&) const = default;

  // The plan's clock (time since start, less the delay) at time t of the caller's clock [s].
  double clock(double t) const { return t - start_time - delay; }

  bool empty() const { return pieces.empty(); }
  double duration() const;                    // sum of piece durations [s]
  // Derivative `order` (0 = position … 3 = jerk) at time t in [0, duration()] since the start;
  // t is clamped to that range.
  Eigen::Vector2d eval(double t, int order = 0) const;
  Eigen::Vector2d position(double t) const { return eval(t, 0); }
  Eigen::Vector2d velocity(double t) const { return eval(t, 1); }
  Eigen::Vector2d acceleration(double t) const { return eval(t, 2); }
  Eigen::Vector2d jerk(double t) const { return eval(t, 3); }
  // Positions at the piece junctions, first start to last end (pieces.size() + 1 points).
  std::vector<Eigen::Vector2d> junctions() const;
  // Arc length by sampling every dt [m].
  double length(double dt = 0.01) const;
};

// Calls f(t, piece, s) at t = 0, dt, 2·dt, … and once at the end (t = duration()), with the piece
// that Trajectory::eval(t) would use and s the time within it: the same samples as a loop of
// eval() calls, in O(samples + pieces) instead of O(samples · pieces). f returns false to stop.
// Nothing happens for an empty trajectory; dt must be > 0.
template <class F>
void for_each_sample(const Trajectory& trajectory, double dt, F&& f) {
  if (trajectory.empty() || !(dt > 0.0)) return;
  const double end = trajectory.duration();
  std::size_t i = 0;
  double piece_start = 0.0;
  for (long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * dt, end);
    while (i + 1 < trajectory.pieces.size() && t - piece_start > trajectory.pieces[i].duration) {
      piece_start += trajectory.pieces[i].duration;
      ++i;
    }
    const PolyPiece& piece = trajectory.pieces[i];
    if (!f(t, piece, std::clamp(t - piece_start, 0.0, piece.duration))) return;
    if (t >= end) return;
  }
}

// A piece of constant acceleration from (p0, v0) over duration tau.
PolyPiece constant_acceleration_piece(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                                      const Eigen::Vector2d& a, double tau);

}  // namespace ptnav
