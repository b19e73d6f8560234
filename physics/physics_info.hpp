#pragma once
// Build facts about the physics engine, for `ptnav --version`.
#include <string>

namespace ptnav::physics {
// Bullet's version number as "3.24" and its scalar precision ("float" or "double").
std::string engine_description();
}  // namespace ptnav::physics
