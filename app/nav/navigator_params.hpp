#pragma once
// The navigator loop's tunables (app/nav/navigator.hpp), in a header of their own so that
// app/config reads and writes them without depending on the navigator (README: layout).
// Includes nothing from app.

namespace ptnav::app {

// Tunables of the navigator loop.
struct NavigatorParams {
  double control_rate_hz{500.0};      // control loop rate [Hz]; `ptnav run` takes reactive.control_rate_hz
  double planning_rate_hz{5.0};       // planning cycles per second (each takes the LiDAR sweeps since the last) [Hz]
  double planner_latency_s{0.1};      // L: a plan requested at t starts at t + L [s]
  double goal_tolerance{0.25};        // goal reached when the trunk is this close [m]
  int max_plan_failures{5};           // consecutive failed planning cycles before a planner fault
  // A failed planning cycle while the robot follows a narrow-terrain target (a ramp, the plank)
  // keeps the last plan instead of stopping the robot there: the narrow-terrain rule stops short of
  // any point the map now blocks (the corridor record is renewed every cycle, also a failed one),
  // and a legged body halted on a 0.35 m ramp and restarted 0.2 s later is worse off than one
  // walking on (the bridge, law unmodified, start (-7, -3, 1.0): a failed cycle at 37.7 s stopped it
  // on the ramp, it fell 1 s after restarting; tests/bench/bridge_starts.sh: 7 -> 9 of 13 starts
  // cross, the heading hold 13 of 13 either way). max_plan_failures still ends the run. false: stop.
  bool keep_narrow_plan_on_failure{true};
  double arrival_tolerance{0.05};     // local target "arrived" at this distance [m] (the rule's reach radius)
  double viewer_rate_hz{25.0};        // viewer frames per second of sim time [Hz]
  double field_grid_half_width{2.0};  // PT vector field arrows: grid half width around the robot [m]
  int field_grid_n{9};                // … arrows per side
  bool stop_on_collision{false};      // end the run at the first collision
  // Stuck watchdog: a robot that keeps colliding (at least stuck_collisions contact events) while
  // it stays within stuck_distance of where it was stuck_time_s ago is pressed against an obstacle
  // it cannot pass (a walking body pushing into rubble the map does not block): the run ends as a
  // robot fault, the robot commanded to stop, instead of pushing on until the timeout. 0: off.
  double stuck_time_s{20.0};          // [s]
  double stuck_distance{0.3};         // [m]
  int stuck_collisions{3};            // contact events within that time
  bool operator==(const NavigatorParams&) const = default;
};

}  // namespace ptnav::app
