#pragma once
// The 2.5-D elevation map with terrain-cost layers (core/DESIGN.md D8, ANYbotics style).
//
// Two height layers per cell (cell (i, j) covers [x0 + i·res, x0 + (i+1)·res) × [y0 + j·res, …)):
//  - ground g: the surface the robot can stand on. Exact runs: terrain_height() of the scenario
//    (floor, ramps, planks, rough patches). Live runs: equal to `surface` (a LiDAR cannot tell a box
//    top from a platform; flat tops then count as ground and their edges as steps).
//  - surface s: max(ground, top of every obstacle over the cell whose bottom is below
//    g + body_height). Higher obstacles are overhangs and ignored (the body passes under them).
// Known cells: an exact map knows every cell; a live map only the cells a LiDAR point has fallen
// in. Unknown cells keep the optimistic prior (flat free ground at height 0: traversable, no cost)
// and are left out of every window below, as grid_map / elevation_mapping filters skip NaN cells
// (Fankhauser et al., "Probabilistic Terrain Mapping for Mobile Robots with Uncertain Localization",
// RA-L 2018): an unseen cell next to a seen plank top is not a 0.3 m "step" (16 beams leave most
// cells between the rings unseen). Live fusion keeps, per cell, the highest return (of one scan,
// as elevation_mapping does for several heights in one cell, and across scans: the world is static
// here, so a later scan that only grazes a box's side face cannot lower its top).
// Terrain layers, computed from the known ground around each known cell:
//  - slope  = atan of the least-squares plane's gradient over the 3 × 3 window [rad];
//             score 1 − slope/slope_critical;
//  - step   = the largest height difference to an 8-neighbour, or the cell's own vertical span
//             (highest − lowest return in it, live maps: a wall's or a plank's side face seen edge-on
//             even when no neighbour is known yet) if larger [m]; score 1 − step/step_critical.
//             A cell-to-neighbour difference, not max − min over the window: a ramp of slope θ
//             then shows a step of only res·√2·tanθ (0.024 m for the bridge's 9.5° ramp) instead of
//             twice that, while a box edge still shows its full height. ANYbotics' step filter
//             likewise takes max − min over a disc of one cell or so (first_window_radius 0.04 m at
//             their resolution, core/DESIGN.md D8), so slopes hardly count as steps there either;
//  - roughness = std of the plane-fit residuals over the window [m]; score 1 − rough/roughness_critical;
//  scores clamped to [0, 1]; traversability t = mean of the three (0 = untraversable);
//  traversable mask = slope < slope_critical and step < step_critical (roughness only costs,
//  as ANYbotics' verify_roughness_footprint = false). Unknown cells: t = 1, traversable.
//  - terrain cost h(x) = 1 − (mean of t over the footprint disc around x), in [0, 1]: the
//    footprint average is ANYbotics' check_footprint_path value, so a narrow plank with steep
//    edges costs even though its top is flat (core/DESIGN.md D8).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/mapping/mapping_params.hpp"
#include "core/mapping/triangle_mesh.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav {

// An inclusive range of cells [i0, i1] × [j0, j1]; empty when i0 > i1 or j0 > j1.
struct CellBox {
  int i0{0}, j0{0}, i1{-1}, j1{-1};
  bool empty() const { return i0 > i1 || j0 > j1; }
  bool operator==(const CellBox&) const = default;
};

// The union of `boxes`, each grown by `grow` cells and clipped to the nx x ny grid, covered by
// disjoint boxes aligned to `tile` x `tile` tiles (runs of touched tiles along each tile row).
// Updates that are a pure function of each cell's inputs use it to visit every cell once.
std::vector<CellBox> cover_union(const std::vector<CellBox>& boxes, int grow, int nx, int ny, int tile);

class ElevationMap final {
 public:
  // A flat map (ground = surface = 0) covering [min_corner, max_corner] at params.resolution.
  ElevationMap(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner, const MappingParams& params);

  // Exact fill from the scenario geometry and already-loaded meshes; recomputes every layer.
  void fill_from_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes);
  // Live update from one scan (points in W [m]): each cell hit by points takes the highest point not
  // more than body_height above the lowest point of that cell in this scan (ground = surface), or
  // keeps its earlier height when that was higher; hit cells become known.
  // Incremental: only the cells whose heights, span or known flag actually changed are dirty; the
  // terrain layers are recomputed within 2 cells of them, h around cells whose traversability
  // changed: the same layers as update_layers(all()) (tests/core/mapping). Returns the bounding
  // box of the recomputed regions (empty when the scan changed nothing) and, when `regions` is
  // given, appends boxes covering the cells whose heights, known or traversable flag changed.
  CellBox insert_point_cloud(const std::vector<Eigen::Vector3d>& points, std::vector<CellBox>* regions = nullptr);
  // Side of the dirty tiles of insert_point_cloud [cells].
  static constexpr int kTile = 16;
  // Tile of the cover boxes each layer stage runs over (cover_union) [cells].
  static constexpr int kCoverTile = 4;
  // Recomputes slope/step/roughness/traversability in `region` (dilated by two cells) and h in
  // `region` dilated by the footprint; returns the dilated region.
  CellBox update_layers(const CellBox& region);

  int nx() const { return nx_; }                     // cells along x
  int ny() const { return ny_; }                     // cells along y
  double resolution() const { return res_; }         // [m]
  const Eigen::Vector2d& origin() const { return origin_; }   // lower corner of cell (0, 0) [m]
  Eigen::Vector2d max_corner() const { return origin_ + res_ * Eigen::Vector2d(nx_, ny_); }
  const MappingParams& params() const { return params_; }
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  int index(int i, int j) const { return j * nx_ + i; }
  // Cell containing p (may lie outside the map).
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const;
  Eigen::Vector2d center(int i, int j) const { return origin_ + res_ * Eigen::Vector2d(i + 0.5, j + 0.5); }
  CellBox all() const { return {0, 0, nx_ - 1, ny_ - 1}; }

  // Layers, row-major (index(i, j)).
  double ground(int i, int j) const { return ground_[static_cast<std::size_t>(index(i, j))]; }
  double surface(int i, int j) const { return surface_[static_cast<std::size_t>(index(i, j))]; }
  double slope(int i, int j) const { return slope_[static_cast<std::size_t>(index(i, j))]; }
  double step(int i, int j) const { return step_[static_cast<std::size_t>(index(i, j))]; }
  double roughness(int i, int j) const { return rough_[static_cast<std::size_t>(index(i, j))]; }
  double traversability(int i, int j) const { return trav_[static_cast<std::size_t>(index(i, j))]; }
  double terrain_cost(int i, int j) const { return cost_[static_cast<std::size_t>(index(i, j))]; }
  bool traversable(int i, int j) const { return mask_[static_cast<std::size_t>(index(i, j))] != 0; }
  // Some measurement (or the exact geometry) set this cell's heights.
  bool known(int i, int j) const { return known_[static_cast<std::size_t>(index(i, j))] != 0; }
  // Largest vertical extent of the returns inside the cell in one scan (0 for exact maps) [m].
  double span(int i, int j) const { return span_[static_cast<std::size_t>(index(i, j))]; }

 private:
  void update_terrain(const CellBox& box);  // slope, step, roughness, traversability in box
  void update_cost(const CellBox& box);     // h in box (reads traversability around it)
  MappingParams params_;
  Eigen::Vector2d origin_;
  double res_;
  int nx_, ny_;
  std::vector<double> ground_, surface_, slope_, step_, rough_, trav_, cost_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::uint8_t> known_;
  std::vector<double> span_;
  // insert_point_cloud's scratch (per cell, reset after each call; sized on first use).
  std::vector<double> hit_low_, hit_top_;
  std::vector<std::uint8_t> hit_seen_;
  std::vector<int> hit_cells_, point_cell_;
};

}  // namespace ptnav
