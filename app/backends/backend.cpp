#include "app/backends/backend.hpp"

#include <cmath>

namespace ptnav::app {

// Defined with the backends that use it (fake_a1, the A1 backend), not in app/nav: a library below
// nav must not need nav's objects to link.
double BackendState::yaw() const {
  const Eigen::Vector3d x_B = R_WB * Eigen::Vector3d::UnitX();
  return std::atan2(x_B.y(), x_B.x());
}

}  // namespace ptnav::app
