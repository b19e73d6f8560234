#pragma once
// The kinematic (ideal-robot) backend's tunables (kinematic_backend.hpp), in a header of their own
// so that app/config reads and writes them without depending on the backend (README: layout).
// Includes nothing from app.

namespace ptnav::app {

// Tunables of the ideal robot.
struct KinematicBackendParams {
  double lag_s{0.15};         // time constant of the velocity tracking [s] (0 = instant)
  double mass{12.0};          // trunk mass for disturbances [kg] (A1: about 12 kg, assets/a1/README.md)
  double body_radius{0.15};   // collision footprint radius [m]
  double height{0.30};        // trunk height reported in p_WB.z [m]
  bool operator==(const KinematicBackendParams&) const = default;
};

}  // namespace ptnav::app
