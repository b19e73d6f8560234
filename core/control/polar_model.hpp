#pragma once
// The omnidirectional robot model of the paper, eq. (3), its feedback linearisation (4)/(5) and
// the optimal allocation (6), in ptnav's one sign convention.
//
// Frames and signs (used everywhere in ptnav): world W has x forward, y left, z up; the body B has
// x forward, y left. yaw is the angle of B's x axis in W, counter-clockwise positive, and omega is
// the CCW-positive yaw rate. delta is the angle from the heading to the line of sight from the
// robot to the target, wrapped to [-pi, pi). With these conventions the kinematics are
//   r_dot     = -cos(delta) v_x - sin(delta) v_y
//   delta_dot = (sin(delta) v_x - cos(delta) v_y) / r - omega                     (3, ptnav)
// i.e. the paper's "+omega" in (3) holds for a clockwise-positive omega (core/DESIGN.md D2).
// Accordingly (6a) changes sign: omega* = -r cos(d)(v_r sin(d) + r v_delta cos(d)) / D, while (6b),
// (6c) keep theirs; (6b) carries the factor r the printed paper lacks (core/DESIGN.md D1).
// tests/core/control/polar_model_test.cpp checks both against finite differences and (5).
#include <Eigen/Core>

namespace ptnav {

// A planar pose of the body B in the world W.
struct Pose2 {
  double x{0.0};    // position along W's x [m]
  double y{0.0};    // position along W's y [m]
  double yaw{0.0};  // heading, CCW from W's x axis [rad]
  bool operator==(const Pose2&) const = default;
};

// A body-frame velocity command (the locomotion controller's input).
struct BodyTwist {
  double v_x{0.0};    // forward velocity in B [m/s]
  double v_y{0.0};    // leftward velocity in B [m/s]
  double omega{0.0};  // yaw rate, CCW positive [rad/s]
  bool operator==(const BodyTwist&) const = default;
};

// The state of (3): distance and bearing to the target.
struct PolarState {
  double r{0.0};      // distance robot -> target [m], >= 0
  double delta{0.0};  // angle from heading to line of sight, in [-pi, pi) [rad]
  bool operator==(const PolarState&) const = default;
};

// The linearised inputs of (4): the rates of r and delta.
struct PolarRates {
  double v_r{0.0};      // r_dot [m/s]
  double v_delta{0.0};  // delta_dot [rad/s]
  bool operator==(const PolarRates&) const = default;
};

// Wraps an angle to [-pi, pi). Non-finite input gives 0.
double wrap_angle(double a);

// (r, delta) of `pose` w.r.t. `target_W` (eq. (3)). r = 0 gives delta = 0. Never NaN for finite
// input; a distance that overflows gives r = +max double.
PolarState polar_state(const Pose2& pose, const Eigen::Vector2d& target_W);

// Eq. (3)/(5) in ptnav's convention: (r_dot, delta_dot) for the body twist at state (r, delta).
// Precondition r > 0 (delta_dot has 1/r).
PolarRates polar_rates(const PolarState& s, const BodyTwist& u);

// Eq. (6) (corrected): the body twist that realises (v_r, v_delta) through (5) and minimises
// v_y^2 + alpha omega^2. alpha > 0 [m^2]. The denominator r^2 cos^2(delta) + alpha >= alpha, so it
// is finite for every finite input, including r = 0.
BodyTwist allocate_twist(double alpha, const PolarState& s, const PolarRates& in);

// Exact pose after holding the body twist `u` for `h` seconds (SE(2) exponential of a constant twist).
Pose2 integrate_twist(const Pose2& pose, const BodyTwist& u, double h);

}  // namespace ptnav
