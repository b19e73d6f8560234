#pragma once
// The live A1 link's tunables (a1_link_supervisor.hpp, a1_backend.hpp), in a header of their own
// so that app/config reads and writes them without depending on the backend. Includes nothing from app.

namespace ptnav::app::a1 {

// Tunables of the link (config keys a1.*). Defaults are for a first hardware run.
struct A1LinkParams {
  double rate_hz{500.0};            // send/receive rate [Hz] (Unitree's examples: 500 Hz)
  double state_timeout_s{0.05};     // no valid HighState for longer -> zero velocity (latched) [s]
  double link_lost_s{1.0};          // ... for longer -> link lost (the run ends) [s]
  double connect_timeout_s{3.0};    // the first valid HighState must come within this [s]
  double command_ttl_s{0.25};       // a navigator command older than this is replaced by zero (latched) [s]
  double roll_limit{0.9};           // |roll| beyond this stops the robot [rad]
  double pitch_limit{1.3};          // |pitch| beyond this stops the robot [rad]
  double vx_max{0.4};               // |forward speed| sent [m/s]
  double vy_max{0.3};               // |leftward speed| sent [m/s]
  double yaw_speed_max{0.5};        // |yaw rate| sent [rad/s]
  double accel_max{1.0};            // slew limit of the sent speeds [m/s^2]
  double yaw_accel_max{2.0};        // slew limit of the sent yaw rate [rad/s^2]
  double deadband_speed{0.02};      // below this speed (and yaw rate deadband) the robot stands [m/s]
  double deadband_yaw_speed{0.05};  // [rad/s]
  int mismatch_rejects{25};         // this many rejected datagrams in a row -> protocol/version mismatch (latched)
  double settle_stand_s{0.5};       // SETTLE: stand still this long before lying down [s]
  double settle_down_s{2.0};        // SETTLE: mode 5 (stand down) this long before damping [s]
  double stop_burst_s{0.1};         // mode-0 zero-velocity commands sent before the socket closes [s]
  int gait_type{1};                 // gait sent with mode 2 (1 = trot)
  bool operator==(const A1LinkParams&) const = default;
};

}  // namespace ptnav::app::a1
