#include "app/nav/control_adapter.hpp"

#include <cmath>

#include "core/control/heading_hold.hpp"
#include "core/control/lag_compensation.hpp"
#include "core/control/reactive_controller.hpp"

namespace ptnav::app {

namespace {

class ReactiveLocalController final : public LocalController {
 public:
  explicit ReactiveLocalController(const ReactiveParams& p) : params_(p) {}
  void set_target(const NavTarget& t) override {
    set_reactive_target(t.target_W, t.t0, t.T, &state_);
    has_heading_ = t.has_heading;
    compensate_lag_reset(&lag_);
    heading_ = t.heading;
  }
  VelocityCommand step(const Eigen::Vector3d& pose, double t, ControlDiag* diag) override {
    ReactiveOutput o = step_reactive(params_, Pose2{pose.x(), pose.y(), pose.z()}, t, &state_);
    // The body's lag compensated (ReactiveParams::lag_compensation_s), before the narrow-terrain
    // heading hold replaces omega.
    o.twist = compensate_lag(params_.lag_compensation_s, params_.limits, o.twist, t, &lag_);
    if (has_heading_) o.twist = hold_heading(HeadingHoldParams{kHeadingGain, params_.limits.wz_max}, heading_, pose.z(), o.twist);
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
  static constexpr double kHeadingGain = 2.0;  // heading hold on narrow terrain (core/control/heading_hold.hpp) [1/s]

  ReactiveParams params_;
  ReactiveState state_;
  bool has_heading_{false};
  LagCompensationState lag_;
  double heading_{0.0};
};

}  // namespace

std::unique_ptr<LocalController> make_local_controller(ReactiveController kind, const ReactiveParams& params) {
  ReactiveParams p = params;
  p.controller = kind;
  return std::make_unique<ReactiveLocalController>(p);
}

}  // namespace ptnav::app
