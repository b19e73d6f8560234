#pragma once
// Heading hold on narrow terrain: omega = gain·(heading − yaw), saturated at wz_max; the law's
// body-frame translation (v_x, v_y) is kept, so the distance r to the target still follows the
// law (ṙ = −(cos δ·v_x + sin δ·v_y) does not involve omega); only the bearing δ is steered
// differently. While the heading error e is large the translation is scaled by max(0, cos e)² so
// the robot turns before it walks on (a diagonal stance is wider than a 0.35 m plank). Pure.
#include "core/control/polar_model.hpp"

namespace ptnav {

// Tunables of the heading hold.
struct HeadingHoldParams {
  double gain{2.0};    // proportional gain on the heading error [1/s]
  double wz_max{1.0};  // yaw-rate limit [rad/s] (the reactive planner's limits.wz_max)
  bool operator==(const HeadingHoldParams&) const = default;
};

// The law's twist `u` with its omega replaced by the hold of `heading` [rad] from `yaw` [rad].
[[nodiscard]] BodyTwist hold_heading(const HeadingHoldParams& params, double heading, double yaw, const BodyTwist& u);

}  // namespace ptnav
