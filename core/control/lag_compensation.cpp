#include "core/control/lag_compensation.hpp"

#include <algorithm>
#include <cmath>

namespace ptnav {

BodyTwist compensate_lag(double tau_s, const VelocityLimits& limits, const BodyTwist& u, double t,
                         LagCompensationState* state) {
  BodyTwist c = u;
  if (tau_s > 0.0 && state->has_prev && t > state->prev_t) {
    const double k = tau_s / (t - state->prev_t);
    c.v_x += k * (u.v_x - state->prev.v_x);
    c.v_y += k * (u.v_y - state->prev.v_y);
    c.omega += k * (u.omega - state->prev.omega);
    if (limits.enabled) {
      double s = 1.0;
      if (std::abs(c.v_x) > limits.vx_max) s = std::min(s, limits.vx_max / std::abs(c.v_x));
      if (std::abs(c.v_y) > limits.vy_max) s = std::min(s, limits.vy_max / std::abs(c.v_y));
      if (std::abs(c.omega) > limits.wz_max) s = std::min(s, limits.wz_max / std::abs(c.omega));
      c.v_x *= s;
      c.v_y *= s;
      c.omega *= s;
    }
    if (!std::isfinite(c.v_x) || !std::isfinite(c.v_y) || !std::isfinite(c.omega)) c = u;
  }
  state->has_prev = true;
  state->prev = u;
  state->prev_t = t;
  return c;
}

}  // namespace ptnav
