#include "app/supervision/operator_supervisor.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace ptnav::app::supervision {

std::string_view gate_name(GateLevel level) {
  switch (level) {
    case GateLevel::kWalk: return "walk";
    case GateLevel::kStand: return "stand";
    case GateLevel::kStop: return "stop";
    case GateLevel::kSettle: return "settle";
  }
  return "stand";
}

OperatorSupervisor::OperatorSupervisor(const OperatorParams& params, double t0) : params_(params) {
  if (!(params.heartbeat_timeout_s > 0) || !(params.heartbeat_period_s > 0) ||
      params.heartbeat_period_s > params.heartbeat_timeout_s / 3.0 + 1e-9)
    throw std::invalid_argument(fmt::format("heartbeat period {} s / timeout {} s: need 0 < period <= timeout / 3",
                                            params.heartbeat_period_s, params.heartbeat_timeout_s));
  state_.armed = !params.arm_from_page;
  state_.last_heartbeat_t = t0;
}

OperatorResult OperatorSupervisor::check_holder(std::string_view lease) const {
  if (state_.lease.empty() || lease != state_.lease)
    return {OperatorStatus::kNoLease,
            state_.holder.empty() ? "lease: no page controls the robot; take the lease first"
                                  : fmt::format("lease: page '{}' controls the robot; this page watches read-only "
                                                "(take over with lease_take and \"force\": true)", state_.holder),
            ""};
  return {};
}

OperatorResult OperatorSupervisor::lease_take(double t, std::string_view page, bool force) {
  if (page.empty()) return {OperatorStatus::kNoLease, "page: must name the page", ""};
  const bool held_fresh = !state_.holder.empty() && !state_.stale && state_.holder != page;
  if (held_fresh && !force)
    return {OperatorStatus::kLeaseHeld,
            fmt::format("lease: held by page '{}' (checked in {:.0f} ms ago); confirm the take-over "
                        "(\"force\": true)", state_.holder, (t - state_.last_heartbeat_t) * 1e3),
            ""};
  // a take-over from another page leaves the robot standing: the new operator arms it
  if (!state_.holder.empty() && state_.holder != page) state_.armed = false;
  state_.holder = std::string(page);
  state_.lease = fmt::format("lease-{}-{}", ++leases_, page);
  state_.last_heartbeat_t = t;
  state_.stale = false;
  changed();
  return {OperatorStatus::kOk, "", state_.lease};
}

OperatorResult OperatorSupervisor::lease_release(double, std::string_view lease) {
  if (OperatorResult r = check_holder(lease); !r.ok()) return r;
  state_.holder.clear();
  state_.lease.clear();
  state_.stale = false;
  state_.armed = false;
  changed();
  return {};
}

OperatorResult OperatorSupervisor::heartbeat(double t, std::string_view lease) {
  if (OperatorResult r = check_holder(lease); !r.ok()) return r;
  const bool was_stale = state_.stale;
  state_.last_heartbeat_t = t;
  state_.stale = false;
  if (was_stale) changed();
  return {};
}

OperatorResult OperatorSupervisor::arm(double t, std::string_view lease) {
  if (OperatorResult r = check_holder(lease); !r.ok()) return r;
  tick(t);
  if (state_.stale) return {OperatorStatus::kStale, "lease: the heartbeat is stale; check in first", ""};
  if (state_.stop != GateLevel::kWalk)
    return {OperatorStatus::kLatched,
            fmt::format("stop: {} latched ({}); reset it first (reset_stop)", gate_name(state_.stop), state_.stop_cause),
            ""};
  if (!state_.armed) {
    state_.armed = true;
    changed();
  }
  return {};
}

OperatorResult OperatorSupervisor::disarm(double, std::string_view lease) {
  if (OperatorResult r = check_holder(lease); !r.ok()) return r;
  if (state_.armed) {
    state_.armed = false;
    changed();
  }
  return {};
}

OperatorResult OperatorSupervisor::estop(double t, GateLevel level, std::string_view cause) {
  if (level != GateLevel::kStop && level != GateLevel::kSettle)
    throw std::invalid_argument(fmt::format("estop level {}: must be stop or settle", gate_name(level)));
  // SETTLE outranks STOP; a second STOP keeps the first cause
  if (static_cast<int>(level) > static_cast<int>(state_.stop)) {
    state_.stop = level;
    state_.stop_cause = std::string(cause);
    state_.stop_t = t;
  }
  state_.armed = false;
  changed();
  return {};
}

OperatorResult OperatorSupervisor::reset_stop(double, std::string_view lease) {
  if (OperatorResult r = check_holder(lease); !r.ok()) return r;
  state_.stop = GateLevel::kWalk;
  state_.stop_cause.clear();
  state_.stop_t = -1.0;
  state_.armed = false;
  ++state_.resets;
  changed();
  return {};
}

bool OperatorSupervisor::tick(double t) {
  if (state_.holder.empty() || state_.stale) return false;
  if (!(t - state_.last_heartbeat_t > params_.heartbeat_timeout_s)) return false;
  // the controlling page went quiet: its lease goes stale, and a robot allowed to walk stops
  state_.stale = true;
  if (state_.armed || state_.stop == GateLevel::kWalk) {
    (void)estop(t, GateLevel::kStop,
                fmt::format("heartbeat: no check-in from page '{}' for {:.1f} s", state_.holder,
                            params_.heartbeat_timeout_s));
  }
  changed();
  return true;
}

GateLevel OperatorSupervisor::gate() const {
  if (state_.stop != GateLevel::kWalk) return state_.stop;
  return state_.armed ? GateLevel::kWalk : GateLevel::kStand;
}

}  // namespace ptnav::app::supervision
