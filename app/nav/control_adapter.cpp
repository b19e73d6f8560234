#include "app/nav/control_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/control/reactive_controller.hpp"

namespace ptnav::app {

namespace {

class ReactiveLocalController final : public LocalController {
 public:
  explicit ReactiveLocalController(const ReactiveParams& p) : params_(p) {}
  void set_target(const NavTarget& t) override {
    set_reactive_target(t.target_W, t.t0, t.T, &state_);
    has_heading_ = t.has_heading;
    heading_ = t.heading;
  }
  VelocityCommand step(const Eigen::Vector3d& pose, double t, ControlDiag* diag) override {
    ReactiveOutput o = step_reactive(params_, Pose2{pose.x(), pose.y(), pose.z()}, t, &state_);
    if (has_heading_) hold_heading(pose.z(), &o.twist);
    if (diag) {
      diag->r = o.polar.r;
      diag->delta = o.polar.delta;
      diag->t_rel = o.tau;
      diag->saturated = o.saturated;
      diag->extended = o.phase == ReactivePhase::kExtended;
    }
    return VelocityCommand{o.twist.v_x, o.twist.v_y, o.twist.omega};
  }
  Eigen::Vector2d field(const Eigen::Vector3d& pose, double t) const override {
    ReactiveState probe = state_;  // the law at a hypothetical pose, without touching the real state
    const ReactiveOutput o = step_reactive(params_, Pose2{pose.x(), pose.y(), pose.z()}, t, &probe);
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    return {c * o.twist.v_x - s * o.twist.v_y, s * o.twist.v_x + c * o.twist.v_y};
  }
  std::string name() const override {
    return params_.controller == ReactiveController::kPtc ? "ptc (PT law (7) + (9) after T)" : "clf (CLF law (9))";
  }

 private:
  // Heading hold on narrow terrain: omega = k·(heading − yaw), saturated at wz_max; the law's
  // body-frame translation (v_x, v_y) is kept, so the distance r to the target still follows the
  // law (ṙ = −(cos δ·v_x + sin δ·v_y) does not involve omega); only the bearing δ is steered
  // differently. While the heading error is large the translation is scaled by cos²(error) so
  // the robot turns before it walks on (a diagonal stance is wider than a 0.35 m plank).
  void hold_heading(double yaw, BodyTwist* u) const {
    const double e = std::remainder(heading_ - yaw, 2.0 * M_PI);
    const double w = std::clamp(kHeadingGain * e, -params_.limits.wz_max, params_.limits.wz_max);
    const double c = std::max(0.0, std::cos(e));
    u->v_x *= c * c;
    u->v_y *= c * c;
    u->omega = w;
  }
  static constexpr double kHeadingGain = 2.0;  // [1/s]

  ReactiveParams params_;
  ReactiveState state_;
  bool has_heading_{false};
  double heading_{0.0};
};

}  // namespace

std::unique_ptr<LocalController> make_local_controller(const std::string& kind, const ReactiveParams& params) {
  ReactiveParams p = params;
  if (kind == "ptc") p.controller = ReactiveController::kPtc;
  else if (kind == "clf") p.controller = ReactiveController::kClf;
  else throw std::invalid_argument("controller '" + kind + "': expected ptc or clf");
  return std::make_unique<ReactiveLocalController>(p);
}

}  // namespace ptnav::app
