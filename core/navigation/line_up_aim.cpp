#include "core/navigation/line_up_aim.hpp"

#include <cmath>

#include "core/control/reactive_controller.hpp"

namespace ptnav {

double predicted_arrival_heading(const ReactiveParams& params, const Pose2& pose, const Eigen::Vector2d& target,
                                 double T, double rate_hz, bool* arrived) {
  ReactiveParams p = params;
  p.control_rate_hz = rate_hz;
  const double h = 1.0 / rate_hz;
  ReactiveState state;
  set_reactive_target(target, 0.0, T, &state);
  Pose2 q = pose;
  const auto ticks = static_cast<long>(std::ceil((T + 2.0) * rate_hz));
  for (long k = 0; k <= ticks; ++k) {
    const ReactiveOutput out = step_reactive(p, q, static_cast<double>(k) * h, &state);
    if (out.phase == ReactivePhase::kStopped) {
      if (arrived) *arrived = true;
      return q.yaw;
    }
    q = integrate_twist(q, out.twist, h);
  }
  if (arrived) *arrived = false;
  return q.yaw;
}

}  // namespace ptnav
