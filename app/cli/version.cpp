#include "app/cli/version.hpp"

#include <Eigen/Core>
#include <fmt/format.h>

#include "physics/physics_info.hpp"

namespace ptnav::app {
std::string version_string() {
  return fmt::format("ptnav {} ({}, Eigen {}.{}.{})", PTNAV_VERSION, physics::engine_description(),
                     EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
}
}  // namespace ptnav::app
