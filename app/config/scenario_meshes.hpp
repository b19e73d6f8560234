#pragma once
// The scenario's mesh obstacles loaded (physics/mesh_io, assimp) and placed in W, for the exact
// planning maps of `ptnav plan` and `ptnav run --map exact` (core receives them as TriangleMesh).
#include <string>
#include <vector>

#include "core/mapping/triangle_mesh.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// One TriangleMesh per MeshObstacle of `scenario`, in its order: vertices scaled, rotated by yaw
// and moved to the obstacle's position. A relative file is looked up under the repository root
// first, then next to `scenario_file`. Throws LoadError naming `scenario_file`, the line and the
// obstacle's field (obstacles[i].mesh.file) when a mesh is missing, a directory, not a mesh, or empty.
std::vector<TriangleMesh> load_scenario_meshes(const Scenario& scenario, const std::string& scenario_file);

}  // namespace ptnav::app
