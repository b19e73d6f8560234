#pragma once
// Kinematic limits shared by every planner (kinodynamic A*, the OMPL baselines, the optimiser's
// J_d and the local-target rule). Isotropic: they bound the Euclidean norm of the planar velocity,
// acceleration and jerk (not each axis as eq. (10) writes it: a per-axis box would allow √2·v_max
// diagonally, which the A1 cannot walk and which the PT law's speed bound does not assume).
// Defaults: the A1's tracked forward speed 1.0 m/s (core/control/reactive_params.hpp) and the
// 1 m/s² of the OMPL reference problem (core/DESIGN.md D16); jerk 2 m/s³ (EGO-Planner uses
// 4 m/s³ for a quadrotor at 3 m/s²; we keep jerk/acc at that ratio halved for a walking base).
namespace ptnav {

struct PlanningLimits {
  double v_max{1.0};  // speed limit [m/s]
  double a_max{1.0};  // acceleration limit [m/s^2]
  double j_max{2.0};  // jerk limit [m/s^3] (for smooth trajectories; A* pieces have jerk only at joints)
  bool operator==(const PlanningLimits&) const = default;
};

}  // namespace ptnav
