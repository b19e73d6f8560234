#pragma once
// `ptnav fake-a1`: a protocol-faithful stand-in for the A1's sport-mode UDP server, backed by the
// Bullet simulation (physics/). It listens on 127.0.0.1:PORT, learns the client from the HighCmd
// datagrams it receives (as the robot does), walks the simulated A1 on valid mode-2 commands
// (anything else: stand), and sends a HighState to the client every cycle whose odometry is the
// simulated trunk's motion since boot (position and IMU quaternion in the robot's own frame, which
// starts at (0, 0) heading 0 wherever the scenario puts the robot).
//
// Faults can be injected to exercise the client's defences. Times count from the first HighCmd.
// Everything it received can be logged as JSON lines for tests to assert on (`t` from the first
// HighCmd, `wall_ms` on the system clock, ms since 1970, comparable with other processes). Each
// HighState carries its sequence number (from 1) in `reserve`, so a client can see reordering.
#include <cstdint>
#include <functional>
#include <string>

#include "app/backends/a1/a1_protocol.hpp"
#include "app/config/app_config.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app::a1 {

// What the fake does.
struct FakeA1Options {
  int port{8082};                          // UDP port on 127.0.0.1
  std::string bind_address{"127.0.0.1"};
  int layout_bytes{265};                   // HighState length: 265, 1025, or 256 (v3.2's length: a version mismatch)
  double rate_hz{500.0};                   // HighState rate [Hz]
  double drop{0.0};                        // fraction of HighStates not sent
  double corrupt_crc{0.0};                 // fraction sent with a wrong checksum
  double short_datagrams{0.0};             // fraction sent truncated
  double reorder{0.0};                     // fraction held back and sent after the next one
  double delay_s{0.0};                     // every HighState leaves this late [s]
  double silent_at_s{-1.0};                // stop sending at this time (< 0: never) [s]
  double silent_for_s{-1.0};               // ... for this long (< 0: for good) [s]
  double restart_at_s{-1.0};               // the robot "reboots": 0.5 s silent, odometry back to zero [s]
  double duration_s{-1.0};                 // exit after this long (< 0: until stopped) [s]
  std::string log_file;                    // JSON lines of what was received ("" = none)
  std::uint64_t seed{1};                   // of the fault injection and the simulation
  bool operator==(const FakeA1Options&) const = default;
};

// What happened, for the command's summary line.
struct FakeA1Summary {
  std::int64_t received{0};          // datagrams received
  std::int64_t valid{0};             // ... that were valid HighCmds
  std::int64_t walking{0};           // ... in mode 2 with a non-zero velocity
  std::int64_t states_sent{0};       // HighState datagrams sent (injected faults included)
  std::int64_t collisions{0};        // robot–obstacle contact events in the simulation
  bool fallen{false};
  double sim_time{0.0};              // [s]
};

// Runs the fake until `stop()` returns true or the duration ends. `scenario_file` locates meshes
// ("" for a built-in scenario). Throws UdpError when the port is taken.
FakeA1Summary run_fake_a1(const Scenario& scenario, const std::string& scenario_file, const AppConfig& config,
                          const FakeA1Options& options, const std::function<bool()>& stop);

// The flat, empty world the fake uses without a SCENARIO.
Scenario fake_a1_default_world();

}  // namespace ptnav::app::a1
