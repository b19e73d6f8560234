#pragma once
// Triangle meshes from files (OBJ, STL, glTF/GLB and whatever else assimp reads).
#include <string>

#include "core/mapping/triangle_mesh.hpp"

namespace ptnav::physics {

// Loads every mesh of a file, node transforms applied, into one mesh in the file's own frame [m].
// Throws InputError naming the file and `field` (the place that referenced it) when it is missing,
// unreadable or empty.
TriangleMesh load_mesh(const std::string& path, const std::string& field);

}  // namespace ptnav::physics
