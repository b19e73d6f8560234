#pragma once
// A copy of the elevation map's terrain layers, a value the planner hands to whoever draws it
// (app/viz/terrain_layer.hpp draws it in the viewer).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ptnav {

class ElevationMap;

// The terrain layers of an ElevationMap (cell (i, j) at index j·nx + i, as ElevationMap).
struct TerrainSnapshot {
  Eigen::Vector2d origin_W{0, 0};        // lower corner of cell (0, 0) in W [m]
  double resolution{0.1};                // cell edge [m]
  int nx{0};                             // cells along x
  int ny{0};                             // cells along y
  std::vector<float> ground;             // ground height g [m], nx·ny
  std::vector<float> cost;               // terrain cost h in [0, 1], nx·ny
  std::vector<std::uint8_t> traversable; // 1: slope and step pass, nx·ny
  bool operator==(const TerrainSnapshot&) const = default;
};

// Copies the layers of `map`.
TerrainSnapshot snapshot_terrain(const ElevationMap& map);

}  // namespace ptnav
