#pragma once
// The operator's gate between a supervision page and a robot backend, and what a supervised
// backend reports about its link.
//
// The supervision session (app/supervision) writes the gate; the backend's own command path reads
// it directly (an atomic load per command), so an e-stop reaches the robot command on the
// backend's next command (the A1's next 2 ms I/O cycle; the simulation's next step), without
// waiting for the navigator's control tick.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace ptnav::app {

// What the operator allows. Ordered: a higher level holds the robot more.
enum class GateLevel : int {
  kWalk = 0,    // armed, no stop latched: the navigator's commands go through
  kStand = 1,   // disarmed: zero velocity, stand
  kStop = 2,    // e-stop STOP latched: zero velocity, stand
  kSettle = 3,  // e-stop SETTLE latched: zero velocity, stand, stand down, then damping (sim: as STOP)
};

// Shared by the supervision session (writer) and the backend (reader). Lock-free.
struct OperatorGate {
  std::atomic<int> level{static_cast<int>(GateLevel::kStand)};  // a GateLevel
  std::atomic<std::uint32_t> reset_seq{0};  // +1 on each operator reset: the backend clears its own latched stops
  std::atomic<std::int64_t> stop_epoch_us{0};  // wall clock (system_clock, µs since 1970) of the latest stop/settle

  GateLevel get() const { return static_cast<GateLevel>(level.load(std::memory_order_acquire)); }
  // Sets the level (stamping stops); thread-safe.
  void set(GateLevel l);
};

// Microseconds since 1970 on the system clock (comparable across processes on one machine).
std::int64_t epoch_us_now();

// What a supervised backend reports about its link (the supervision page's link health).
struct LinkHealth {
  std::string backend;                 // "a1-udp", "sim-a1"
  double state_rate_hz{0.0};           // robot states per second over the last second
  double state_age_ms{-1.0};           // age of the newest state (< 0: none yet) [ms]
  std::int64_t rejected_crc{0};        // state datagrams with a bad checksum
  std::int64_t rejected_length{0};     // ... of another length
  std::int64_t rejected_level{0};      // ... with levelFlag != high level
  std::int64_t lost_cycles{0};         // command cycles without a new state
  double send_jitter_p50_ms{0.0};      // |command period - nominal| percentiles [ms]
  double send_jitter_p99_ms{0.0};
  int mode_sent{0};                    // robot mode of the newest command (A1 modes; sim: 1 stand, 2 walk)
  int mode_reported{0};                // robot mode in the newest state
  int gait{0};                         // gait of the newest command (0 idle, 1 trot)
  std::optional<std::array<int, 4>> foot_force;  // raw foot force FR, FL, RR, RL (A1 counts; sim: none)
  std::string stops;                   // the backend's own latched stops in words ("" = none)
  bool walking_allowed{false};         // the backend would pass a moving command now
  std::int64_t first_zero_after_stop_epoch_us{0};  // when the first zero command after the latest gate stop went out
  double commanded_vx{0.0}, commanded_vy{0.0}, commanded_yaw_speed{0.0};  // what went to the robot [m/s, rad/s]
};

// Capability: a backend that obeys an operator gate and reports its link (the A1, the simulation).
// Thread-safe: the supervision session calls these from its own thread.
class Supervisable {
 public:
  virtual ~Supervisable() = default;
  // Installs the gate (shared with the supervision session); the backend reads it on every command.
  virtual void set_operator_gate(std::shared_ptr<OperatorGate> gate) = 0;
  // The link now.
  virtual LinkHealth link_health() const = 0;
};

}  // namespace ptnav::app
