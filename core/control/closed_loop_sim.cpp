#include "core/control/closed_loop_sim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ptnav {

ClosedLoopResult simulate_closed_loop(const ReactiveParams& params, const ClosedLoopSetup& setup) {
  if (!(params.control_rate_hz > 0.0) || !std::isfinite(params.control_rate_hz)) {
    throw std::invalid_argument("simulate_closed_loop: control_rate_hz must be positive, got " +
                                std::to_string(params.control_rate_hz));
  }
  if (!(setup.duration_s >= 0.0) || !std::isfinite(setup.duration_s)) {
    throw std::invalid_argument("simulate_closed_loop: duration_s must be >= 0, got " + std::to_string(setup.duration_s));
  }
  ClosedLoopResult result;
  const double h = 1.0 / params.control_rate_hz;
  result.h = h;
  const auto ticks = static_cast<std::size_t>(std::llround(setup.duration_s * params.control_rate_hz));
  result.samples.reserve(ticks + 1);

  std::vector<PoseJump> jumps = setup.disturbances;
  std::stable_sort(jumps.begin(), jumps.end(), [](const PoseJump& a, const PoseJump& b) { return a.time_s < b.time_s; });
  std::size_t next_jump = 0;

  ReactiveState state;
  set_reactive_target(setup.target_W, 0.0, setup.T, &state);
  Pose2 pose = setup.start;
  for (std::size_t k = 0; k <= ticks; ++k) {
    // Time from the tick count (no accumulated rounding); jumps due by now (half a tick early
    // counts, so t = 2 lands on the tick at 2 s).
    const double t = static_cast<double>(k) * h;
    while (next_jump < jumps.size() && jumps[next_jump].time_s <= t + 0.5 * h) {
      const PoseJump& j = jumps[next_jump++];
      pose.x += j.dx;
      pose.y += j.dy;
      pose.yaw = wrap_angle(pose.yaw + j.dyaw);
    }
    // Control tick, then the exact motion under the held twist.
    const ReactiveOutput out = step_reactive(params, pose, t, &state);
    result.samples.push_back({t, pose, out});
    if (setup.end_on_arrival && out.phase == ReactivePhase::kStopped) break;
    if (k < ticks) pose = integrate_twist(pose, out.twist, h);
  }
  result.final_state = state;
  return result;
}

}  // namespace ptnav
