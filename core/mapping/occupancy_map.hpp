#pragma once
// The 3-D occupancy record: an OctoMap OcTree (default 0.1 m voxels) filled either from LiDAR
// point clouds with their sensor origin (ray insertion: the voxels along each ray are updated free,
// the end voxel occupied, with OctoMap's log-odds model) or, for exact runs, from the scenario's
// geometry (every voxel whose centre lies inside a box, cylinder, ramp, plank or near a mesh
// triangle is set to the occupancy clamping maximum).
//
// Not thread-safe for writers; const methods may run concurrently when nobody inserts.
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mapping/triangle_mesh.hpp"
#include "core/scenario/scenario.hpp"

namespace octomap {
class OcTree;
}

namespace ptnav {

class OccupancyMap final {
 public:
  // An empty tree with cubic voxels of `resolution` [m] (> 0, else std::invalid_argument).
  explicit OccupancyMap(double resolution = 0.1);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // Ray insertion of one scan: points and sensor origin in W [m]; rays longer than max_range
  // [m] (<= 0: unlimited) mark free space up to max_range only.
  void insert_point_cloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                          double max_range);
  // Exact fill from the scenario's obstacles and raised terrain (ramps, planks: solid below their
  // surface), plus already-loaded meshes (surface voxels only). Rough patches are ground, not voxels.
  void insert_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes);

  // True when the voxel containing p is known and occupied.
  bool occupied(const Eigen::Vector3d& p) const;
  // True when the voxel containing p has been observed (free or occupied).
  bool known(const Eigen::Vector3d& p) const;
  // Voxel edge length [m].
  double resolution() const;
  // Number of occupied leaf voxels.
  std::size_t occupied_count() const;
  // The underlying tree (read-only), e.g. for the viewer or .bt export in app.
  const octomap::OcTree& tree() const { return *tree_; }

 private:
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace ptnav
