#include "core/control/heading_hold.hpp"

#include <algorithm>
#include <cmath>

namespace ptnav {

BodyTwist hold_heading(const HeadingHoldParams& params, double heading, double yaw, const BodyTwist& u) {
  const double e = std::remainder(heading - yaw, 2.0 * M_PI);
  const double w = std::clamp(params.gain * e, -params.wz_max, params.wz_max);
  const double c = std::max(0.0, std::cos(e));
  BodyTwist out = u;
  out.v_x *= c * c;
  out.v_y *= c * c;
  out.omega = w;
  return out;
}

}  // namespace ptnav
