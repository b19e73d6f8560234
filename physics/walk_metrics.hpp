#pragma once
// Summary numbers of a walk, accumulated step by step from RobotState (for `ptnav walk` and tests).
#include <Eigen/Core>

#include "physics/simulation.hpp"

namespace ptnav::physics {

// What a walk achieved.
struct WalkMetrics {
  Eigen::Vector3d mean_velocity{0.0, 0.0, 0.0};  // [v_x, v_y, omega_z] in B, averaged over the window [m/s, rad/s]
  double max_roll{0.0};                          // max |roll| over the whole run [rad]
  double max_pitch{0.0};                         // max |pitch| [rad]
  double min_height{0.0};                        // min trunk height above the terrain under it [m]
  double max_height{0.0};                        // max trunk height above the terrain [m]
  bool fallen{false};                            // fell at some point
  double distance{0.0};                          // horizontal path length of the trunk [m]
  double duration{0.0};                          // simulated time covered [s]
  int samples{0};                                // samples averaged in mean_velocity
};

// Accumulates WalkMetrics; samples with time >= window_start enter the mean velocity.
class WalkRecorder final {
 public:
  explicit WalkRecorder(double window_start) : window_start_(window_start) {}
  // Adds one state; `terrain_z` is the ground height under the trunk.
  void add(const RobotState& s, double terrain_z);
  const WalkMetrics& metrics() const { return m_; }

 private:
  double window_start_;
  WalkMetrics m_;
  Eigen::Vector3d sum_{0.0, 0.0, 0.0};
  bool first_{true};
  Eigen::Vector2d last_xy_{0.0, 0.0};
  double t0_{0.0};
};

}  // namespace ptnav::physics
