#pragma once
// The safety layer of the live A1 link: watchdogs, stops and the e-stop, as a pure state machine.
// The A1's high-level firmware documents no watchdog of its own, so ptnav must never leave it
// walking on a stale command. Time comes in as an argument (seconds on any monotonic clock), so
// the rules are tested with an injected clock; the backend's 500 Hz I/O thread drives it.
//
// Every tick yields the one HighCmd motion to send:
//   no valid state yet, disarmed, or any stop latched  -> mode 0 (idle stand), zero velocity
//   armed and healthy, command inside the deadband     -> mode 1 (stand), zero velocity
//   armed and healthy, command outside the deadband    -> mode 2 (walk), clamped and slew-limited
//   e-stop SETTLE                                       -> stand, then mode 5 (stand down), then mode 7 (damping)
// Stops latch until reset() (an operator's act); reset() succeeds only once their causes are gone,
// and leaves the robot disarmed.
#include <cstdint>
#include <string>

#include "app/backends/a1/a1_link_params.hpp"
#include "app/backends/backend.hpp"

namespace ptnav::app::a1 {

// Why the robot is held (bits; several can be latched at once).
enum StopReason : std::uint32_t {
  kStopNone = 0,
  kStopStateTimeout = 1u << 0,   // no valid HighState for > state_timeout_s
  kStopLinkLost = 1u << 1,       // no valid HighState for > link_lost_s (or none within connect_timeout_s)
  kStopCommandStale = 1u << 2,   // the navigator's command outlived its TTL
  kStopTilt = 1u << 3,           // roll or pitch beyond its limit
  kStopMismatch = 1u << 4,       // a run of rejected datagrams: protocol/version mismatch
  kStopEstop = 1u << 5,          // an e-stop (STOP or SETTLE)
};

// The e-stop levels.
enum class EstopLevel { kNone, kStop, kSettle };

// What to send this tick (the motion part of a HighCmd).
struct LinkOutput {
  std::uint8_t mode{0};     // robot mode (a1_protocol.hpp Mode)
  std::uint8_t gait_type{0};
  double v_x{0.0};          // [m/s]
  double v_y{0.0};          // [m/s]
  double yaw_speed{0.0};    // [rad/s]
  bool operator==(const LinkOutput&) const = default;
  bool moving() const { return v_x != 0.0 || v_y != 0.0 || yaw_speed != 0.0; }
};

// The supervisor's state, for the backend's report and the page.
struct LinkStatus {
  bool have_state{false};         // a valid HighState arrived at least once
  double last_state_t{0.0};       // when the newest valid one arrived [s]
  bool armed{false};              // the operator (or `ptnav run` itself) allows walking
  std::uint32_t latched{kStopNone};  // StopReason bits held until reset()
  EstopLevel estop{EstopLevel::kNone};
  int consecutive_rejects{0};     // rejected datagrams since the last valid one
  double command_t{-1.0};         // when the navigator's newest command was set [s] (< 0: never)
};

// Words for latched bits ("no state for > 50 ms, link lost").
std::string describe_stops(std::uint32_t latched, const A1LinkParams& params);

// Not thread-safe: the backend serialises calls under its own lock.
class A1LinkSupervisor final {
 public:
  // `t0` is the start time (the connect timeout counts from it).
  A1LinkSupervisor(const A1LinkParams& params, double t0);

  // A valid HighState arrived at `t` with this attitude [rad].
  void on_state(double t, double roll, double pitch);
  // A datagram was rejected (length, levelFlag, crc).
  void on_reject(double t);
  // The navigator's command, stamped `t`.
  void set_command(double t, const VelocityCommand& command);
  // Allows walking (ignored while a stop is latched).
  void arm(double t);
  // Forbids walking: the robot stands.
  void disarm(double t);
  // Latches an e-stop at `level` (kNone does nothing; use reset()).
  void estop(double t, EstopLevel level);
  // Clears the latched stops whose causes are gone; returns true when none remains. Disarms.
  bool reset(double t);
  // Evaluates the watchdogs at `t` and returns what to send.
  LinkOutput tick(double t);

  const LinkStatus& status() const { return status_; }
  const A1LinkParams& params() const { return params_; }

 private:
  A1LinkParams params_;
  double t0_;
  LinkStatus status_;
  VelocityCommand command_;
  bool tilted_{false};
  LinkOutput last_;              // what the previous tick sent
  double last_tick_t_{0.0};
  double settle_t_{-1.0};        // when SETTLE began [s]
  bool settle_from_walk_{false}; // the robot was walking when SETTLE began
  double stand_up_until_{-1.0};  // after a reset from SETTLE: mode 6 until then [s]
};

}  // namespace ptnav::app::a1
