#include "app/backends/kinematic/kinematic_backend.hpp"

#include <cmath>

namespace ptnav::app {

KinematicBackend::KinematicBackend(const Scenario& scenario, const KinematicBackendParams& params,
                                   ClearanceModel clearance)
    : scenario_(scenario), params_(params), clearance_(std::move(clearance)) {
  const Eigen::Vector3d s = scenario.robot.start;
  yaw_ = s.z();
  state_.p_WB = Eigen::Vector3d(s.x(), s.y(), terrain_height(scenario, s.x(), s.y()) + params_.height);
  state_.R_WB = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ());
  state_.foot_contacts.assign(4, true);
}

BackendCapabilities KinematicBackend::capabilities() const {
  return BackendCapabilities{false, true, true, true, "kinematic"};
}

void KinematicBackend::advance(double dt_s) {
  if (!(dt_s > 0)) return;
  const double t0 = state_.time;
  const double t1 = t0 + dt_s;
  // disturbances in (t0, t1]
  Eigen::Vector2d accel_W(0, 0);
  for (const Disturbance& d : scenario_.disturbances) {
    if (const auto* k = std::get_if<Kick>(&d)) {
      if (k->time > t0 && k->time <= t1) push_v_W_ += k->impulse.head<2>() / params_.mass;
    } else if (const auto* g = std::get_if<Drag>(&d)) {
      if (t1 > g->start && t0 < g->end) accel_W += g->force.head<2>() / params_.mass;
    }
  }
  // first-order tracking of the command; the push velocity decays with the same lag (the gait
  // controller fights it)
  const double a = params_.lag_s > 0 ? 1.0 - std::exp(-dt_s / params_.lag_s) : 1.0;
  const Eigen::Vector3d cmd(command_.v_x, command_.v_y, command_.omega);
  twist_B_ += a * (cmd - twist_B_);
  push_v_W_ += accel_W * dt_s;
  push_v_W_ *= (1.0 - a);
  // midpoint integration of the pose
  const double yaw_mid = yaw_ + 0.5 * twist_B_.z() * dt_s;
  const double c = std::cos(yaw_mid), s = std::sin(yaw_mid);
  const Eigen::Vector2d v_W(c * twist_B_.x() - s * twist_B_.y(), s * twist_B_.x() + c * twist_B_.y());
  const Eigen::Vector2d vel = v_W + push_v_W_;
  Eigen::Vector2d p = state_.p_WB.head<2>() + vel * dt_s;
  yaw_ += twist_B_.z() * dt_s;
  state_.time = t1;
  state_.p_WB = Eigen::Vector3d(p.x(), p.y(), terrain_height(scenario_, p.x(), p.y()) + params_.height);
  state_.R_WB = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ());
  state_.v_WB_W = Eigen::Vector3d(vel.x(), vel.y(), 0.0);
  state_.w_WB_W = Eigen::Vector3d(0, 0, twist_B_.z());
  // contacts: a new event when the footprint starts overlapping an obstacle
  const bool contact = clearance(clearance_, p) < params_.body_radius;
  state_.obstacle_contacts = contact ? 1 : 0;
  if (contact && !in_contact_) ++state_.collision_events;
  in_contact_ = contact;
}

}  // namespace ptnav::app
