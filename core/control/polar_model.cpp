#include "core/control/polar_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace ptnav {

double wrap_angle(double a) {
  if (!std::isfinite(a)) return 0.0;
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Fast path for the common case, then fmod for large angles.
  if (a >= -kPi && a < kPi) return a;
  double w = std::fmod(a + kPi, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  w -= kPi;
  // fmod rounding can land exactly on +pi.
  if (w >= kPi) w -= kTwoPi;
  if (w < -kPi) w = -kPi;
  return w;
}

PolarState polar_state(const Pose2& pose, const Eigen::Vector2d& target_W) {
  PolarState s;
  const double dx = target_W.x() - pose.x;
  const double dy = target_W.y() - pose.y;
  if (!std::isfinite(dx) || !std::isfinite(dy)) {
    // Coordinates so far apart that the difference overflows: say "very far, straight ahead"
    // rather than NaN; the caller's limits keep the command finite.
    s.r = std::numeric_limits<double>::max();
    s.delta = 0.0;
    return s;
  }
  s.r = std::hypot(dx, dy);
  if (!std::isfinite(s.r)) s.r = std::numeric_limits<double>::max();
  // At the target the bearing is undefined; call it 0.
  s.delta = s.r > 0.0 ? wrap_angle(std::atan2(dy, dx) - wrap_angle(pose.yaw)) : 0.0;
  return s;
}

PolarRates polar_rates(const PolarState& s, const BodyTwist& u) {
  const double c = std::cos(s.delta);
  const double sn = std::sin(s.delta);
  PolarRates out;
  out.v_r = -c * u.v_x - sn * u.v_y;
  out.v_delta = (sn * u.v_x - c * u.v_y) / s.r - u.omega;  // -omega: CCW-positive omega
  return out;
}

BodyTwist allocate_twist(double alpha, const PolarState& s, const PolarRates& in) {
  const double c = std::cos(s.delta);
  const double sn = std::sin(s.delta);
  const double r = s.r;
  const double denom = r * r * c * c + alpha;  // >= alpha > 0
  // b = v_r sin(d) + r v_delta cos(d): the combination v_y + r cos(d) omega must cancel.
  const double b = in.v_r * sn + r * in.v_delta * c;
  BodyTwist u;
  u.omega = -r * c * b / denom;                                        // (6a), CCW sign
  u.v_x = (-in.v_r * c * (r * r + alpha) + alpha * r * in.v_delta * sn) / denom;  // (6b) with r
  u.v_y = -alpha * b / denom;                                          // (6c)
  return u;
}

Pose2 integrate_twist(const Pose2& pose, const BodyTwist& u, double h) {
  // Displacement in the start body frame: h * [S -C; C S] [v_x; v_y] with a = omega h,
  // S = sin(a)/a, C = (1 - cos(a))/a (series near a = 0).
  const double a = u.omega * h;
  double S = 0.0;
  double C = 0.0;
  if (std::abs(a) < 1e-4) {
    const double a2 = a * a;
    S = 1.0 - a2 / 6.0 + a2 * a2 / 120.0;
    C = a / 2.0 - a * a2 / 24.0;
  } else {
    S = std::sin(a) / a;
    C = (1.0 - std::cos(a)) / a;
  }
  const double dx_B = h * (S * u.v_x - C * u.v_y);
  const double dy_B = h * (C * u.v_x + S * u.v_y);
  const double cy = std::cos(pose.yaw);
  const double sy = std::sin(pose.yaw);
  Pose2 out;
  out.x = pose.x + cy * dx_B - sy * dy_B;
  out.y = pose.y + sy * dx_B + cy * dy_B;
  out.yaw = wrap_angle(pose.yaw + a);
  return out;
}

}  // namespace ptnav
