#pragma once
// Where ptnav finds its files: the one resolver for asset and mesh paths (issue 10).
//
// The source tree is compiled in (PTNAV_SOURCE_DIR is a definition of asset_paths.cpp alone, so
// no other file changes with the checkout's location). Everything that ships with ptnav (the A1
// URDF and meshes, the built-in scenarios, config/ptnav.yaml, the viewer page) is found through
// source_path().
//
// A file named inside a scenario (obstacles[i].mesh.file) resolves in this order, the first that
// is a regular file winning:
//   1. an absolute path, as given;
//   2. relative to the folder of the scenario file (when the scenario came from a file);
//   3. relative to the source tree (the built-in scenarios name meshes as assets/...);
//   4. relative to the working directory.
// If none exists, physics::InputError names the scenario file, the field and every place looked in.
// The physics world, the planning map, the sim backend's footprints and the viewer all use it, so
// they always load the same file.
#include <functional>
#include <string>

namespace ptnav::app {

// The source tree ptnav was built from (absolute, no trailing slash).
std::string source_dir();

// `relative` under the source tree, e.g. source_path("assets/a1/a1.urdf").
std::string source_path(const std::string& relative);

// Resolves `file` named by `field` (e.g. "obstacles[2].mesh.file") of the scenario loaded from
// `scenario_file` ("" for a built-in scenario without a file) in the order above. Throws
// physics::InputError (a std::invalid_argument) when no candidate exists.
std::string resolve_scenario_file(const std::string& file, const std::string& scenario_file,
                                  const std::string& field);

// resolve_scenario_file bound to one scenario file: what physics::SimPaths::resolve_mesh takes.
std::function<std::string(const std::string& file, const std::string& field)> scenario_file_resolver(
    const std::string& scenario_file);

}  // namespace ptnav::app
