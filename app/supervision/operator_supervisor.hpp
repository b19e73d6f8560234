#pragma once
// The operator's rules for supervising a robot from a page, as a pure state machine (time comes
// in as an argument, so the rules are tested with an injected clock). Modelled on what operators
// of Boston Dynamics' Spot expect (its e-stop and lease services):
//   - a lease: one controlling page at a time; others watch read-only. A page takes a free or
//     stale lease freely; taking a lease another page keeps fresh needs `force` (an explicit
//     confirm), and disarms the robot (the new operator arms it).
//   - an operator heartbeat: the controlling page checks in at least every heartbeat_period_s
//     (timeout / 3); a check-in missed for heartbeat_timeout_s latches STOP (the lease goes stale).
//   - arm / disarm: walking is allowed only while armed; only the lease holder arms, with a fresh
//     heartbeat and no stop latched.
//   - e-stop STOP (zero velocity, stand) and SETTLE (then lie down): any page may stop the robot
//     (a stop never needs permission); a stop stays latched until the lease holder resets it,
//     which leaves the robot disarmed.
// The outcome is one GateLevel, which the supervision session writes into the backend's gate.
#include <cstdint>
#include <string>
#include <string_view>

#include "app/backends/operator_gate.hpp"

namespace ptnav::app::supervision {

// Tunables of the operator rules.
struct OperatorParams {
  double heartbeat_timeout_s{1.0};  // a controlling page silent for longer -> STOP [s]
  double heartbeat_period_s{0.25};  // how often pages check in (<= timeout / 3, Spot's rule) [s]
  bool arm_from_page{true};         // start disarmed (the robot stands until a page arms it)
  bool operator==(const OperatorParams&) const = default;
};

// Outcome of one operator request.
enum class OperatorStatus {
  kOk,
  kNoLease,    // the request needs the lease and this page does not hold it (or its lease is old)
  kLeaseHeld,  // another page holds a fresh lease: take it with force
  kLatched,    // a stop is latched: reset it first
  kStale,      // the lease holder's heartbeat is stale: check in first
};

struct [[nodiscard]] OperatorResult {
  OperatorStatus status{OperatorStatus::kOk};
  std::string error;  // "field: reason" when not ok
  std::string lease;  // lease_take: the new lease token
  bool ok() const { return status == OperatorStatus::kOk; }
};

// What the rules say now (also what the page shows).
struct OperatorState {
  std::string holder;             // the page holding the lease ("" = none)
  std::string lease;              // its token ("" = none); never shown to other pages
  double last_heartbeat_t{0.0};   // the holder's newest check-in [s]
  bool stale{false};              // the holder missed its check-in for longer than the timeout
  bool armed{false};              // walking allowed
  GateLevel stop{GateLevel::kWalk};  // kWalk: no stop latched; kStop / kSettle: latched
  std::string stop_cause;         // why the stop was latched, in words
  double stop_t{-1.0};            // when [s]
  std::uint32_t resets{0};        // operator resets so far
  std::int64_t generation{0};     // +1 on every change (pushes to pages)
};

// Not thread-safe: the supervision session serialises calls.
class OperatorSupervisor final {
 public:
  OperatorSupervisor(const OperatorParams& params, double t0);

  // Takes the lease for `page` (a name the page chose). Free, stale or already this page's: taken.
  // Held fresh by another page: kLeaseHeld unless `force`.
  OperatorResult lease_take(double t, std::string_view page, bool force);
  // Gives the lease up; the robot is disarmed (stands).
  OperatorResult lease_release(double t, std::string_view lease);
  // The holder checks in.
  OperatorResult heartbeat(double t, std::string_view lease);
  // The holder allows walking.
  OperatorResult arm(double t, std::string_view lease);
  // The holder forbids walking.
  OperatorResult disarm(double t, std::string_view lease);
  // Latches STOP or SETTLE (level kStop or kSettle; anything else is misuse). Anyone may.
  OperatorResult estop(double t, GateLevel level, std::string_view cause);
  // The holder clears the latched stop; the robot stays disarmed.
  OperatorResult reset_stop(double t, std::string_view lease);
  // The heartbeat watchdog at `t`; returns true when the state changed.
  bool tick(double t);

  // The gate the backend must obey.
  GateLevel gate() const;
  const OperatorState& state() const { return state_; }
  const OperatorParams& params() const { return params_; }

 private:
  OperatorResult check_holder(std::string_view lease) const;
  void changed() { ++state_.generation; }

  OperatorParams params_;
  OperatorState state_;
  std::int64_t leases_{0};  // leases handed out so far (the token's number)
};

// The wire name of a gate level ("walk", "stand", "stop", "settle").
std::string_view gate_name(GateLevel level);

}  // namespace ptnav::app::supervision
