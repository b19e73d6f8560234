#include "physics/walk_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ptnav::physics {

void WalkRecorder::add(const RobotState& s, double terrain_z) {
  const double h = s.p_WB.z() - terrain_z;
  if (first_) {
    first_ = false;
    last_xy_ = s.p_WB.head<2>();
    t0_ = s.time;
    m_.min_height = h;
    m_.max_height = h;
  }
  m_.max_roll = std::max(m_.max_roll, std::abs(s.roll));
  m_.max_pitch = std::max(m_.max_pitch, std::abs(s.pitch));
  m_.min_height = std::min(m_.min_height, h);
  m_.max_height = std::max(m_.max_height, h);
  m_.fallen = m_.fallen || s.fallen;
  m_.distance += (s.p_WB.head<2>() - last_xy_).norm();
  last_xy_ = s.p_WB.head<2>();
  m_.duration = s.time - t0_;
  if (s.time >= window_start_) {
    sum_ += Eigen::Vector3d(s.v_B.x(), s.v_B.y(), s.w_B.z());
    ++m_.samples;
    m_.mean_velocity = sum_ / m_.samples;
  }
}

}  // namespace ptnav::physics
