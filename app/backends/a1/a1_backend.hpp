#pragma once
// The live Unitree A1 as a RobotBackend, over the high-level UDP protocol (a1_protocol.hpp).
//
// A 500 Hz I/O thread owns the non-blocking socket: each cycle it drains every pending datagram,
// keeps the newest valid HighState (rejects are counted and fed to the supervisor), runs the
// link supervisor (a1_link_supervisor.hpp: watchdogs, stops, e-stop, clamp/slew/deadband) and
// sends exactly one 113-byte HighCmd. The navigator's thread only swaps values in and out under
// a mutex; it never touches the socket.
//
// Frames: the robot's own odometry frame O (HighState.position and the IMU quaternion, w,x,y,z) is
// aligned once, at the first valid HighState, to the scenario's robot.start in W: the pose there
// is start, and every later pose is start composed with the odometry's motion since.
//
// Every exit path (the run's end, a fault, Ctrl-C, an exception unwinding through the owner)
// ends in the destructor, which sends stop_burst_s of mode-0 zero-velocity commands before the
// socket closes.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/backends/a1/a1_link_supervisor.hpp"
#include "app/backends/a1/a1_protocol.hpp"
#include "app/backends/backend.hpp"
#include "app/backends/a1/udp_socket.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app::a1 {

// Where the robot is and how the backend is operated.
struct A1BackendOptions {
  std::string address{"192.168.123.161:8082"};  // the robot's sport-mode UDP server (HOST:PORT)
  int local_port{8090};                         // the local UDP port we bind (0 = any)
  bool auto_arm{true};  // arm as soon as valid state arrives (`ptnav run` without a supervision page)
};

// Counters and timing of the link, for the report, the log and the page.
struct A1LinkStats {
  std::int64_t states_ok{0};          // valid HighState datagrams
  std::int64_t rejected_length{0};    // datagrams of another length
  std::int64_t rejected_level{0};     // levelFlag != high level
  std::int64_t rejected_crc{0};       // bad checksum
  std::int64_t lost_cycles{0};        // I/O cycles without a valid HighState
  std::int64_t commands_sent{0};      // HighCmd datagrams sent
  std::int64_t send_failures{0};      // sendto() refusals
  std::string layout;                 // "265" / "1025" (of the newest valid HighState), "" before one
  double state_rate_hz{0.0};          // valid HighStates per second over the last second
  double state_age_ms{-1.0};          // age of the newest valid HighState (< 0: none yet)
  double send_period_p50_ms{0.0};     // send period percentiles over the run [ms]
  double send_period_p99_ms{0.0};
  double send_jitter_p50_ms{0.0};     // |period - nominal| percentiles [ms]
  double send_jitter_p99_ms{0.0};
  std::uint32_t latched{0};           // StopReason bits
  std::string stops;                  // the latched stops in words
  bool armed{false};
  int mode_sent{0};                   // mode of the newest HighCmd
  int mode_reported{0};               // mode in the newest HighState
};

// Asks for SCHED_FIFO priority for the calling thread; false when not permitted.
bool request_realtime_priority();

class A1Backend final : public RobotBackend, public Supervisable {
 public:
  // Binds the socket and starts the I/O thread, then waits (up to connect_timeout_s) for the
  // first valid HighState to align the odometry. Throws UdpError if the port is taken,
  // std::invalid_argument for a bad address. No HighState in time is a fault in state(), not a throw.
  A1Backend(const Scenario& scenario, const A1LinkParams& params, const A1BackendOptions& options);
  ~A1Backend() override;
  A1Backend(const A1Backend&) = delete;
  A1Backend& operator=(const A1Backend&) = delete;

  BackendCapabilities capabilities() const override;
  const BackendState& state() const override { return state_; }
  void send(const VelocityCommand& command) override;
  // Waits until dt_s of wall time has passed since the previous advance(), then takes the newest state.
  void advance(double dt_s) override;
  void stop() override;

  // Operator actions (thread-safe; the supervision page calls them).
  void arm();
  void disarm();
  void estop(EstopLevel level);
  bool reset();
  A1LinkStats link_stats() const;
  nlohmann::json link_stats_json() const;

  // Supervisable: the I/O thread reads the gate every cycle (a stop goes out on the next 2 ms
  // cycle); once a gate is installed the backend never arms itself.
  Supervisable* supervisable() override { return this; }
  void set_operator_gate(std::shared_ptr<OperatorGate> gate) override;
  LinkHealth link_health() const override;

 private:
  void io_loop();
  void handle_state(double t, const HighState& s, StateLayout layout);
  double now() const;

  A1LinkParams params_;
  A1BackendOptions options_;
  Eigen::Vector3d start_;  // x, y, yaw in W
  UdpEndpoint robot_;
  std::unique_ptr<UdpSocket> socket_;
  std::chrono::steady_clock::time_point t0_;

  mutable std::mutex mutex_;           // guards everything below until state_
  A1LinkSupervisor supervisor_;
  A1LinkStats stats_;
  BackendState shared_;                // the estimate, written by the I/O thread
  bool aligned_{false};
  bool ever_armed_{false};            // auto_arm arms once; a latched stop is not undone
  Eigen::Vector2d odom_p0_{0, 0};
  double odom_yaw0_{0.0};
  std::vector<double> send_periods_;   // [s]
  std::vector<double> state_times_;    // arrival times of the last second [s]

  std::shared_ptr<OperatorGate> gate_;  // the operator's (null: none; auto_arm rules)
  GateLevel gate_seen_{GateLevel::kStand};  // the level the supervisor was last told (I/O thread)
  std::uint32_t reset_seen_{0};
  bool zero_pending_{false};           // a gate stop came; the first zero command is still to be stamped
  std::int64_t first_zero_epoch_us_{0};
  LinkOutput last_out_;                // the newest command sent
  std::array<int, 4> foot_force_{};    // raw footForce of the newest state

  std::atomic<bool> running_{true};
  std::thread io_;
  BackendState state_;                 // the navigator's copy
  double last_advance_t_{0.0};
};

}  // namespace ptnav::app::a1
