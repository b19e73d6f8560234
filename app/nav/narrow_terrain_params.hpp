#pragma once
// The narrow-terrain target rule's tunables (app/nav/nav_ports.hpp), in a header of their own so
// that app/config reads and writes them without depending on the navigator (README: layout).
// Includes nothing from app.

namespace ptnav::app {

// Tracking on narrow terrain (a plank, a ramp, a doorway), app/nav/planner_adapter.cpp. Where the free
// interval across the trajectory (the planning map's free cells along its normal) is narrower than
// `width`, the local target is the centre of that interval `look_ahead` metres on from the point of
// the trajectory nearest the robot, renewed every `retarget_period_s`, its T chosen so that the
// PT law starts at `speed`, and the controller holds the corridor's heading. On the A1 the feet
// stand at y = ±0.13 m (thigh planes, assets/a1/README.md), so on a 0.35 m plank the trunk centre must stay
// within ±0.045 m of the centre line: a 2 s look-ahead target (about 1 m) and the PT law's own
// heading (which drifts by 0.4 rad while the law's v_y does the work) put a foot over the edge.
struct NarrowTerrainParams {
  bool enabled{true};              // use the narrow-terrain rule at all
  double width{0.6};               // free interval narrower than this is narrow: the 2 × 0.3 m footprint radius [m]
  double search_half_width{0.5};   // how far along the normal the interval is searched [m]
  double look_ahead{0.35};         // target distance along the centre line (about the trunk's half length + 0.1) [m]
  double speed{0.25};              // the law's initial speed towards each target (half the planner's 0.5 m/s) [m/s]
  double retarget_period_s{0.2};   // a new target this often [s]
  double shadow_radius{1.2};       // sensed maps: unknown cells beside raised known cells within this distance of
                                   // the robot count as drops (inside the lowest LiDAR ring, 0.4 m / tan 15° ≈ 1.5 m) [m]
  bool operator==(const NarrowTerrainParams&) const = default;
};

}  // namespace ptnav::app
