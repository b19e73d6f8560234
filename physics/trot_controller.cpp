#include "physics/trot_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace ptnav::physics {
namespace {

// Trot phase offsets: FR and RL together, FL and RR half a period later.
constexpr double kPhaseOffset[kLegs] = {0.0, 0.5, 0.5, 0.0};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

// Smoothstep and its derivative.
double smooth(double s) { return s * s * (3.0 - 2.0 * s); }
double smooth_d(double s) { return 6.0 * s * (1.0 - s); }

}  // namespace

BodyInertia compute_body_inertia(const RobotModel& model, const LegGeometry& legs, const std::array<double, kJoints>& q) {
  std::vector<double> joint_q(model.joints.size(), 0.0);
  for (int i = 0; i < kJoints; ++i) joint_q[legs.joint_index[i]] = q[i];
  const std::vector<Eigen::Isometry3d> X = link_world_transforms(model, Eigen::Isometry3d::Identity(), joint_q);
  BodyInertia b;
  b.mass = model.total_mass();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.links.size(); ++i) c += model.links[i].mass * (X[i] * model.links[i].com);
  b.com_B = c / b.mass;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const RobotLink& l = model.links[i];
    const Eigen::Vector3d r = X[i] * l.com - b.com_B;
    I += X[i].linear() * l.inertia * X[i].linear().transpose() + l.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  b.inertia_B = I;
  return b;
}

TrotController::TrotController(const GaitParams& gait, const CommandLimits& limits, const LegGeometry& legs,
                               const BodyInertia& body, double gravity)
    : gait_(gait), limits_(limits), legs_(legs), body_(body), gravity_(gravity) {
  phase_.fill(LegPhase::kStance);
  for (auto& f : f_prev_) f.setZero();
}

void TrotController::fit_ground(const ControllerInput& in) {
  // Least-squares plane through the four foot anchors (sphere bottoms).
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kLegs; ++leg) {
    const Eigen::Vector3d row(1.0, anchor_W_[leg].x(), anchor_W_[leg].y());
    AtA += row * row.transpose();
    Atb += row * (anchor_W_[leg].z() - legs_.foot_radius);
  }
  AtA += 1e-6 * Eigen::Matrix3d::Identity();
  ground_ = AtA.ldlt().solve(Atb);
  (void)in;
}

void TrotController::reset(const ControllerInput& in) {
  trotting_ = false;
  stop_requested_ = false;
  phase_clock_ = 0.0;
  cmd_ref_.setZero();
  yaw_des_ = yaw_of(in.R_WB);
  phase_.fill(LegPhase::kStance);
  for (int leg = 0; leg < kLegs; ++leg) {
    const Eigen::Vector3d q(in.q[leg * 3], in.q[leg * 3 + 1], in.q[leg * 3 + 2]);
    anchor_W_[leg] = in.p_WB + in.R_WB * foot_position(legs_, leg, q);
    liftoff_W_[leg] = anchor_W_[leg];
    foot_target_W_[leg] = anchor_W_[leg];
    f_prev_[leg] = Eigen::Vector3d(0, 0, body_.mass * gravity_ / kLegs);
  }
  fit_ground(in);
  const Eigen::Vector3d com = in.p_WB + in.R_WB * body_.com_B;
  p_des_xy_ = com.head<2>();
  height_ref_ = std::min(gait_.body_height, in.p_WB.z() - (ground_[0] + ground_[1] * in.p_WB.x() + ground_[2] * in.p_WB.y()));
}

std::array<double, kJoints> TrotController::update(const ControllerInput& in, double dt) {
  std::array<double, kJoints> tau{};
  const Eigen::Matrix3d& R = in.R_WB;
  const double yaw = yaw_of(R);

  // 1. Command reference: ramp towards the target within the acceleration limits.
  cmd_ref_.x() = approach(cmd_ref_.x(), cmd_target_.x(), limits_.accel_max * dt);
  cmd_ref_.y() = approach(cmd_ref_.y(), cmd_target_.y(), limits_.accel_max * dt);
  cmd_ref_.z() = approach(cmd_ref_.z(), cmd_target_.z(), limits_.yaw_accel_max * dt);
  // Stand up first: the height reference rises to the nominal height; commands wait for it.
  height_ref_ = std::min(gait_.body_height, height_ref_ + gait_.stand_up_speed * dt);
  if (standing_up()) cmd_ref_.setZero();
  const bool moving_cmd = !standing_up() && (cmd_target_.norm() > 1e-3 || cmd_ref_.norm() > 1e-3);

  // 2. Gait clock and mode: start trotting on a command; stop at a half-period boundary once the
  //    command is zero and the trunk has settled.
  const Eigen::Vector3d com_W = in.p_WB + R * body_.com_B;
  const Eigen::Vector3d v_com = in.v_WB + in.w_WB.cross(R * body_.com_B);
  // A push while standing (trunk sliding or tipping) also starts the trot: stepping catches it.
  const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
  const bool pushed = !standing_up() && (v_com.head<2>().norm() > 0.25 || tilt > 0.15);
  if (!trotting_ && (moving_cmd || pushed)) {
    trotting_ = true;
    phase_clock_ = 0.0;
  }
  if (trotting_) {
    const double before = phase_clock_;
    phase_clock_ += dt / gait_.period_s;
    const bool crossed = std::floor(before * 2.0) != std::floor(phase_clock_ * 2.0);
    if (phase_clock_ >= 1.0) phase_clock_ -= 1.0;
    stop_requested_ = !moving_cmd && v_com.head<2>().norm() < 0.15 && std::abs(in.w_WB.z()) < 0.3;
    if (crossed && stop_requested_) trotting_ = false;
  }

  // 3. Leg phases; record lift-off and touch-down points.
  std::array<double, kLegs> swing_s{};
  const double t_swing = (1.0 - gait_.duty) * gait_.period_s;
  const double t_stance = gait_.duty * gait_.period_s;
  std::array<Eigen::Vector3d, kLegs> foot_B, foot_W, footv_B;
  std::array<Eigen::Matrix3d, kLegs> J;
  for (int leg = 0; leg < kLegs; ++leg) {
    const Eigen::Vector3d q(in.q[leg * 3], in.q[leg * 3 + 1], in.q[leg * 3 + 2]);
    const Eigen::Vector3d qd(in.qd[leg * 3], in.qd[leg * 3 + 1], in.qd[leg * 3 + 2]);
    foot_B[leg] = foot_position(legs_, leg, q);
    J[leg] = foot_jacobian(legs_, leg, q);
    footv_B[leg] = J[leg] * qd;
    foot_W[leg] = in.p_WB + R * foot_B[leg];
    LegPhase next = LegPhase::kStance;
    if (trotting_) {
      const double local = std::fmod(phase_clock_ + kPhaseOffset[leg], 1.0);
      if (local >= gait_.duty) {
        next = LegPhase::kSwing;
        swing_s[leg] = std::clamp((local - gait_.duty) / (1.0 - gait_.duty), 0.0, 1.0);
      }
    }
    if (next == LegPhase::kSwing && phase_[leg] == LegPhase::kStance) liftoff_W_[leg] = foot_W[leg];
    phase_[leg] = next;
    if (next == LegPhase::kStance) anchor_W_[leg] = foot_W[leg];
  }
  fit_ground(in);

  // 4. Desired trunk motion: velocity along the command, height above the fitted ground, attitude
  //    level across and pitched with the ground along the heading.
  const Eigen::Vector3d v_des_W(std::cos(yaw) * cmd_ref_.x() - std::sin(yaw) * cmd_ref_.y(),
                                std::sin(yaw) * cmd_ref_.x() + std::cos(yaw) * cmd_ref_.y(), 0.0);
  const double slope_fwd = ground_[1] * std::cos(yaw) + ground_[2] * std::sin(yaw);
  const double pitch_des = std::clamp(-std::atan(slope_fwd), -0.4, 0.4);
  const double ground_z = ground_[0] + ground_[1] * com_W.x() + ground_[2] * com_W.y();
  const Eigen::Vector3d n_ground = Eigen::Vector3d(-ground_[1], -ground_[2], 1.0).normalized();
  if (trotting_) {
    p_des_xy_ += v_des_W.head<2>() * dt;
  } else {
    // Standing: keep the COM over the centre of the feet.
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int leg = 0; leg < kLegs; ++leg) c += anchor_W_[leg].head<2>() / kLegs;
    p_des_xy_ += (c - p_des_xy_) * std::min(1.0, dt * 5.0);
  }
  // Anti wind-up: the reference never runs more than 0.1 m ahead of the trunk.
  const Eigen::Vector2d lag = p_des_xy_ - com_W.head<2>();
  if (lag.norm() > 0.1) p_des_xy_ = com_W.head<2>() + lag * (0.1 / lag.norm());
  yaw_des_ = wrap(yaw_des_ + cmd_ref_.z() * dt);
  double yaw_err = wrap(yaw_des_ - yaw);
  if (std::abs(yaw_err) > 0.3) {
    yaw_des_ = wrap(yaw + std::copysign(0.3, yaw_err));
    yaw_err = std::copysign(0.3, yaw_err);
  }
  const double height = height_ref_ / std::cos(std::atan(std::hypot(ground_[1], ground_[2])));
  const double z_des = ground_z + height + body_.com_B.z();

  Eigen::Vector3d a_des;
  a_des.head<2>() = gait_.kp_xy * (p_des_xy_ - com_W.head<2>()) + gait_.kd_xy * (v_des_W.head<2>() - v_com.head<2>());
  a_des.z() = gait_.kp_z * (z_des - com_W.z()) - gait_.kd_z * v_com.z();
  // Ask only for horizontal accelerations the feet can give without slipping, so that the force
  // distribution is not clipped afterwards (which would upset the attitude).
  const double a_xy_max = 0.6 * gait_.mu * gravity_;
  if (a_des.head<2>().norm() > a_xy_max) a_des.head<2>() *= a_xy_max / a_des.head<2>().norm();
  const Eigen::Matrix3d R_des = (Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pitch_des, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::AngleAxisd err(R_des * R.transpose());
  Eigen::Vector3d e_rot = err.angle() * err.axis();
  if (!e_rot.allFinite()) e_rot.setZero();
  const Eigen::Vector3d w_des(0.0, 0.0, cmd_ref_.z());
  const Eigen::Vector3d alpha_des = gait_.kp_rot * e_rot + gait_.kd_rot * (w_des - in.w_WB);
  const Eigen::Matrix3d I_W = R * body_.inertia_B * R.transpose();
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = body_.mass * (a_des + Eigen::Vector3d(0, 0, gravity_));
  wrench.tail<3>() = I_W * alpha_des;

  // 5. Distribute the wrench over the stance feet:
  //    min (A f - w)^T S (A f - w) + alpha |f|^2 + beta |f - f_prev|^2 (unitree_guide's weights).
  int n = 0;
  std::array<int, kLegs> stance_legs{};
  for (int leg = 0; leg < kLegs; ++leg) {
    if (phase_[leg] == LegPhase::kStance) stance_legs[n++] = leg;
  }
  if (n > 0) {
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12> A(6, 3 * n);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> fp(3 * n);
    for (int k = 0; k < n; ++k) {
      const int leg = stance_legs[k];
      A.block<3, 3>(0, 3 * k).setIdentity();
      A.block<3, 3>(3, 3 * k) = skew(foot_W[leg] - com_W);
      fp.segment<3>(3 * k) = f_prev_[leg];
    }
    const Eigen::Matrix<double, 6, 1> S = (Eigen::Matrix<double, 6, 1>() << 20, 20, 50, 450, 450, 450).finished();
    constexpr double kAlpha = 0.001, kBeta = 0.1;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12> H = A.transpose() * S.asDiagonal() * A;
    H.diagonal().array() += kAlpha + kBeta;
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> g = A.transpose() * S.asDiagonal() * wrench + kBeta * fp;
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> f = H.ldlt().solve(g);
    for (int k = 0; k < n; ++k) {
      const int leg = stance_legs[k];
      Eigen::Vector3d fk = f.segment<3>(3 * k);
      if (!fk.allFinite()) fk = Eigen::Vector3d(0, 0, body_.mass * gravity_ / n);
      // Friction cone about the ground normal, and unilateral normal force.
      double fn = fk.dot(n_ground);
      Eigen::Vector3d ft = fk - fn * n_ground;
      fn = std::clamp(fn, 2.0, 250.0);
      const double ft_max = gait_.mu * fn;
      if (ft.norm() > ft_max) ft *= ft_max / ft.norm();
      fk = fn * n_ground + ft;
      f_prev_[leg] = fk;
      const Eigen::Vector3d tau_leg = -J[leg].transpose() * (R.transpose() * fk);
      for (int j = 0; j < 3; ++j) tau[leg * 3 + j] = tau_leg[j];
    }
  }

  // 6. Swing legs: Raibert placement and a smooth arc, tracked by Cartesian PD.
  for (int leg = 0; leg < kLegs; ++leg) {
    if (phase_[leg] != LegPhase::kSwing) continue;
    const double s = swing_s[leg];
    const Eigen::Vector3d r_hip_B(legs_.hip[leg].x(), legs_.hip[leg].y() + legs_.side[leg] * legs_.l_abad, 0.0);
    const Eigen::Vector3d r_hip_W = R * r_hip_B;
    const Eigen::Vector3d hip_W = in.p_WB + r_hip_W;
    const Eigen::Vector3d v_hip = in.v_WB + in.w_WB.cross(r_hip_W);
    const Eigen::Vector3d v_hip_cmd = v_des_W + w_des.cross(r_hip_W);
    const double t_rem = (1.0 - s) * t_swing;
    Eigen::Vector2d offset = v_hip.head<2>() * (0.5 * t_stance) + gait_.raibert_gain * (v_hip - v_hip_cmd).head<2>();
    // Keep the step inside the leg's reach, in body-heading axes.
    const Eigen::Rotation2Dd to_body(-yaw);
    Eigen::Vector2d ob = to_body * offset;
    ob.x() = std::clamp(ob.x(), -0.16, 0.16);
    ob.y() = std::clamp(ob.y(), -0.10, 0.10);
    offset = to_body.inverse() * ob;
    Eigen::Vector3d target;
    target.head<2>() = hip_W.head<2>() + v_hip_cmd.head<2>() * t_rem + offset;
    target.z() = ground_[0] + ground_[1] * target.x() + ground_[2] * target.y() + legs_.foot_radius - 0.01;
    foot_target_W_[leg] = target;
    // Trajectory: smooth horizontal interpolation, vertical lift with an apex above both ends.
    const Eigen::Vector3d& p0 = liftoff_W_[leg];
    const double sh = smooth(s);
    const double shd = smooth_d(s) / t_swing;
    Eigen::Vector3d p_des = p0 + (target - p0) * sh;
    Eigen::Vector3d v_des_foot = (target - p0) * shd;
    const double apex = gait_.swing_height + std::max(0.0, target.z() - p0.z()) * 0.5;
    p_des.z() += apex * 4.0 * s * (1.0 - s);
    v_des_foot.z() += apex * 4.0 * (1.0 - 2.0 * s) / t_swing;
    // Into the trunk frame, relative to the moving trunk.
    const Eigen::Vector3d p_des_B = R.transpose() * (p_des - in.p_WB);
    const Eigen::Vector3d v_des_B = R.transpose() * (v_des_foot - in.v_WB - in.w_WB.cross(p_des - in.p_WB));
    Eigen::Vector3d F = gait_.kp_swing * (p_des_B - foot_B[leg]) + gait_.kd_swing * (v_des_B - footv_B[leg]);
    F += R.transpose() * Eigen::Vector3d(0, 0, 0.5 * gravity_);  // carry about 0.5 kg of leg
    const Eigen::Vector3d tau_leg = J[leg].transpose() * F;
    for (int j = 0; j < 3; ++j) tau[leg * 3 + j] = tau_leg[j];
  }

  // 7. Motor limits: torque, and no torque further along the motion beyond the speed limit.
  for (int i = 0; i < kJoints; ++i) {
    double t = tau[i];
    if (!std::isfinite(t)) t = 0.0;
    if (std::abs(t) > gait_.torque_max) {
      t = std::copysign(gait_.torque_max, t);
      ++torque_saturations_;
    }
    if (std::abs(in.qd[i]) >= gait_.joint_speed_max && t * in.qd[i] > 0.0) {
      t = 0.0;
      ++torque_saturations_;
    }
    tau[i] = t;
  }
  return tau;
}

}  // namespace ptnav::physics
