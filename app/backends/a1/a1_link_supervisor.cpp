#include "app/backends/a1/a1_link_supervisor.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/backends/a1/a1_protocol.hpp"

namespace ptnav::app::a1 {

namespace {

double clamp_abs(double v, double limit) { return std::clamp(v, -limit, limit); }

double slew(double from, double to, double max_step) { return from + std::clamp(to - from, -max_step, max_step); }

}  // namespace

std::string describe_stops(std::uint32_t latched, const A1LinkParams& p) {
  std::string out;
  auto add = [&](std::uint32_t bit, const std::string& words) {
    if (!(latched & bit)) return;
    if (!out.empty()) out += ", ";
    out += words;
  };
  add(kStopStateTimeout, fmt::format("no valid HighState for > {:.0f} ms", p.state_timeout_s * 1e3));
  add(kStopLinkLost, fmt::format("link lost (no valid HighState for > {:.1f} s)", p.link_lost_s));
  add(kStopCommandStale, fmt::format("navigator command older than {:.0f} ms", p.command_ttl_s * 1e3));
  add(kStopTilt, fmt::format("tilt beyond |roll| {:.2f} / |pitch| {:.2f} rad", p.roll_limit, p.pitch_limit));
  add(kStopMismatch, fmt::format("protocol/version mismatch ({} rejected datagrams in a row; is the robot's "
                                 "sport firmware v1.19/v1.20 with the v3.3.x high-level protocol?)",
                                 p.mismatch_rejects));
  add(kStopEstop, "e-stop");
  return out;
}

A1LinkSupervisor::A1LinkSupervisor(const A1LinkParams& params, double t0) : params_(params), t0_(t0) {
  last_tick_t_ = t0;
}

void A1LinkSupervisor::on_state(double t, double roll, double pitch) {
  status_.have_state = true;
  status_.last_state_t = t;
  status_.consecutive_rejects = 0;
  tilted_ = !(std::abs(roll) <= params_.roll_limit && std::abs(pitch) <= params_.pitch_limit);  // NaN tilts
  if (tilted_) status_.latched |= kStopTilt;
}

void A1LinkSupervisor::on_reject(double) {
  ++status_.consecutive_rejects;
  if (status_.consecutive_rejects >= params_.mismatch_rejects) status_.latched |= kStopMismatch;
}

void A1LinkSupervisor::set_command(double t, const VelocityCommand& c) {
  command_ = c;
  status_.command_t = t;
}

void A1LinkSupervisor::arm(double) {
  if (status_.latched == kStopNone) status_.armed = true;
}

void A1LinkSupervisor::disarm(double) { status_.armed = false; }

void A1LinkSupervisor::estop(double t, EstopLevel level) {
  if (level == EstopLevel::kNone) return;
  status_.latched |= kStopEstop;
  status_.armed = false;
  if (level == EstopLevel::kSettle && status_.estop != EstopLevel::kSettle) {
    settle_t_ = t;
    settle_from_walk_ = last_.mode == static_cast<std::uint8_t>(Mode::kWalk);
  }
  if (status_.estop != EstopLevel::kSettle) status_.estop = level;
}

bool A1LinkSupervisor::reset(double t) {
  std::uint32_t keep = kStopNone;
  const bool fresh = status_.have_state && t - status_.last_state_t <= params_.state_timeout_s;
  if (!fresh) keep |= status_.latched & (kStopStateTimeout | kStopLinkLost);
  if (tilted_) keep |= status_.latched & kStopTilt;
  if (status_.consecutive_rejects > 0) keep |= status_.latched & kStopMismatch;
  if (status_.estop == EstopLevel::kSettle && settle_t_ >= 0) stand_up_until_ = t + params_.settle_down_s;
  status_.latched = keep;
  if (!(keep & kStopEstop)) {
    status_.estop = EstopLevel::kNone;
    settle_t_ = -1.0;
  }
  status_.armed = false;
  return keep == kStopNone;
}

LinkOutput A1LinkSupervisor::tick(double t) {
  const double dt = std::max(0.0, t - last_tick_t_);
  last_tick_t_ = t;

  // 1. the watchdogs (each latches)
  const double silent = status_.have_state ? t - status_.last_state_t : t - t0_;
  if (status_.have_state && silent > params_.state_timeout_s) status_.latched |= kStopStateTimeout;
  if (silent > (status_.have_state ? params_.link_lost_s : params_.connect_timeout_s))
    status_.latched |= kStopLinkLost | (status_.have_state ? kStopStateTimeout : 0u);
  if (status_.armed && status_.command_t >= 0 && t - status_.command_t > params_.command_ttl_s)
    status_.latched |= kStopCommandStale;
  if (status_.latched != kStopNone) status_.armed = false;

  LinkOutput out;
  // 2. SETTLE: stand, then stand down, then damping (never damping straight from walking)
  if (status_.estop == EstopLevel::kSettle && settle_t_ >= 0) {
    const double since = t - settle_t_;
    const double stand = settle_from_walk_ ? params_.settle_stand_s : 0.0;
    if (since < stand) {
      out.mode = static_cast<std::uint8_t>(Mode::kForceStand);
    } else if (since < stand + params_.settle_down_s) {
      out.mode = static_cast<std::uint8_t>(Mode::kStandDown);
    } else {
      out.mode = static_cast<std::uint8_t>(Mode::kDamping);
    }
    last_ = out;
    return out;
  }
  // 3. after a reset from SETTLE: stand up first
  if (t < stand_up_until_) {
    out.mode = static_cast<std::uint8_t>(Mode::kStandUp);
    last_ = out;
    return out;
  }
  // 4. held: idle stand, zero velocity, at once (not slewed)
  if (!status_.have_state || !status_.armed || status_.latched != kStopNone) {
    out.mode = static_cast<std::uint8_t>(Mode::kIdle);
    last_ = out;
    return out;
  }
  // 5. armed and healthy: clamp, slew from what was sent, stand inside the deadband
  const double vx = clamp_abs(command_.v_x, params_.vx_max);
  const double vy = clamp_abs(command_.v_y, params_.vy_max);
  const double wz = clamp_abs(command_.omega, params_.yaw_speed_max);
  const bool finite = std::isfinite(vx) && std::isfinite(vy) && std::isfinite(wz);
  const double tx = finite ? vx : 0.0, ty = finite ? vy : 0.0, tw = finite ? wz : 0.0;
  out.v_x = slew(last_.v_x, tx, params_.accel_max * dt);
  out.v_y = slew(last_.v_y, ty, params_.accel_max * dt);
  out.yaw_speed = slew(last_.yaw_speed, tw, params_.yaw_accel_max * dt);
  const bool small = std::hypot(out.v_x, out.v_y) < params_.deadband_speed &&
                     std::abs(out.yaw_speed) < params_.deadband_yaw_speed;
  const bool target_small = std::hypot(tx, ty) < params_.deadband_speed && std::abs(tw) < params_.deadband_yaw_speed;
  if (small && target_small) {
    out = LinkOutput{};
    out.mode = static_cast<std::uint8_t>(Mode::kForceStand);
  } else {
    out.mode = static_cast<std::uint8_t>(Mode::kWalk);
    out.gait_type = static_cast<std::uint8_t>(params_.gait_type);
  }
  last_ = out;
  return out;
}

}  // namespace ptnav::app::a1
