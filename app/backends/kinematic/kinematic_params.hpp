#pragma once
// The kinematic (ideal-robot) backend's tunables (kinematic_backend.hpp), in a header of their own
// so that app/config reads and writes them without depending on the backend (README: layout).
// Includes nothing from app.

namespace ptnav::app {

// Tunables of the ideal robot.
struct KinematicBackendParams {
  double lag_s{0.15};         // time constant of the velocity tracking [s] (0 = instant)
  // The controller's lead u + tau u' on this backend (core/control/lag_compensation.hpp), in place
  // of reactive.lag_compensation_s (which is for the A1, sim and live): this body's lag is a known
  // first-order one. 0.1 s measured best with targets held to T (r(T) mean 0.0012 / 0.0065 /
  // 0.0021 m on indoor / disturbances / grassland against 0.0149 / 0.0232 / 0.0152 m without;
  // 0.15 s, the lag itself, 0.0055 m on indoor before the plan clock was held) [s].
  double lag_compensation_s{0.1};
  double mass{12.0};          // trunk mass for disturbances [kg] (A1: about 12 kg, assets/a1/README.md)
  double body_radius{0.15};   // collision footprint radius [m]
  double height{0.30};        // trunk height reported in p_WB.z [m]
  bool operator==(const KinematicBackendParams&) const = default;
};

}  // namespace ptnav::app
