#include "physics/physics_info.hpp"

#include <LinearMath/btScalar.h>

namespace ptnav::physics {
std::string engine_description() {
  const int v = btGetVersion();
  return "Bullet " + std::to_string(v / 100) + "." + std::to_string(v % 100) + " (" +
         (sizeof(btScalar) == 8 ? "double" : "float") + ")";
}
}  // namespace ptnav::physics
