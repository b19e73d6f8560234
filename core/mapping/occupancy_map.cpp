#include "core/mapping/occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <octomap/OcTree.h>

namespace ptnav {
namespace {

// Calls f(key, centre) for every voxel whose centre lies in the axis-aligned box [lo, hi].
template <class F>
void for_voxels_in_box(octomap::OcTree* tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) {
  octomap::OcTreeKey klo, khi;
  if (!tree->coordToKeyChecked(lo.x(), lo.y(), lo.z(), klo) || !tree->coordToKeyChecked(hi.x(), hi.y(), hi.z(), khi)) {
    return;
  }
  for (unsigned kx = klo[0]; kx <= khi[0]; ++kx) {
    for (unsigned ky = klo[1]; ky <= khi[1]; ++ky) {
      for (unsigned kz = klo[2]; kz <= khi[2]; ++kz) {
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                     static_cast<octomap::key_type>(kz));
        const octomap::point3d c = tree->keyToCoord(key);
        f(key, Eigen::Vector3d(c.x(), c.y(), c.z()));
      }
    }
  }
}

void set_occupied(octomap::OcTree* tree, const octomap::OcTreeKey& key) {
  tree->setNodeValue(key, tree->getClampingThresMaxLog(), /*lazy_eval=*/true);
}

// Fills a strip feature (ramp or plank) solid from z = 0 up to its surface height.
void fill_strip(octomap::OcTree* tree, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
                double h_start, double h_end) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len <= 0.0) return;
  const Eigen::Vector2d u = d / len;
  const Eigen::Vector2d n(-u.y(), u.x());
  const double hw = 0.5 * width;
  Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  lo -= Eigen::Vector2d::Constant(hw);
  hi += Eigen::Vector2d::Constant(hw);
  const double top = std::max(h_start, h_end);
  for_voxels_in_box(tree, Eigen::Vector3d(lo.x(), lo.y(), 0.0), Eigen::Vector3d(hi.x(), hi.y(), top),
                    [&](const octomap::OcTreeKey& key, const Eigen::Vector3d& c) {
                      const Eigen::Vector2d rel = c.head<2>() - a;
                      const double along = rel.dot(u);
                      const double across = rel.dot(n);
                      if (along < 0.0 || along > len || std::abs(across) > hw) return;
                      const double surface = h_start + (h_end - h_start) * along / len;
                      if (c.z() >= 0.0 && c.z() < surface) set_occupied(tree, key);
                    });
}

}  // namespace

OccupancyMap::OccupancyMap(double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("OccupancyMap: resolution must be > 0 m, got " + std::to_string(resolution));
  }
  tree_ = std::make_unique<octomap::OcTree>(resolution);
}
OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::insert_point_cloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                                      double max_range) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    if (p.allFinite()) cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()), static_cast<float>(origin.z()));
  // discretize = true: one ray per end voxel, the usual speed-up for dense scans.
  tree_->insertPointCloud(cloud, o, max_range > 0.0 ? max_range : -1.0, /*lazy_eval=*/false, /*discretize=*/true);
}

void OccupancyMap::insert_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes) {
  octomap::OcTree* tree = tree_.get();
  for (const Obstacle& obstacle : scenario.obstacles) {
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
      const double c = std::cos(box->yaw), s = std::sin(box->yaw);
      const Eigen::Vector2d half = 0.5 * box->size.head<2>();
      const Eigen::Vector2d ext(std::abs(c) * half.x() + std::abs(s) * half.y(), std::abs(s) * half.x() + std::abs(c) * half.y());
      const Eigen::Vector3d lo(box->center.x() - ext.x(), box->center.y() - ext.y(), box->center.z() - 0.5 * box->size.z());
      const Eigen::Vector3d hi(box->center.x() + ext.x(), box->center.y() + ext.y(), box->center.z() + 0.5 * box->size.z());
      for_voxels_in_box(tree, lo, hi, [&](const octomap::OcTreeKey& key, const Eigen::Vector3d& p) {
        const Eigen::Vector3d rel = p - box->center;
        const double bx = c * rel.x() + s * rel.y();
        const double by = -s * rel.x() + c * rel.y();
        if (std::abs(bx) <= half.x() && std::abs(by) <= half.y() && std::abs(rel.z()) <= 0.5 * box->size.z()) {
          set_occupied(tree, key);
        }
      });
    } else if (const auto* cyl = std::get_if<CylinderObstacle>(&obstacle)) {
      const Eigen::Vector3d lo(cyl->center.x() - cyl->radius, cyl->center.y() - cyl->radius, 0.0);
      const Eigen::Vector3d hi(cyl->center.x() + cyl->radius, cyl->center.y() + cyl->radius, cyl->height);
      for_voxels_in_box(tree, lo, hi, [&](const octomap::OcTreeKey& key, const Eigen::Vector3d& p) {
        if ((p.head<2>() - cyl->center).norm() <= cyl->radius && p.z() >= 0.0 && p.z() <= cyl->height) {
          set_occupied(tree, key);
        }
      });
    }
    // MeshObstacle: its triangles arrive in `meshes` (already loaded and placed by app/physics).
  }
  for (const TerrainFeature& feature : scenario.terrain) {
    if (const auto* ramp = std::get_if<Ramp>(&feature)) {
      fill_strip(tree, ramp->start, ramp->end, ramp->width, 0.0, ramp->height);
    } else if (const auto* plank = std::get_if<Plank>(&feature)) {
      fill_strip(tree, plank->start, plank->end, plank->width, plank->height, plank->height);
    }
  }
  // Mesh surfaces: sample each triangle at half-voxel spacing and mark the voxels hit.
  const double step = 0.5 * tree->getResolution();
  for (const TriangleMesh& mesh : meshes) {
    for_each_surface_sample(mesh, step, [&](const Eigen::Vector3d& p) {
      octomap::OcTreeKey key;
      if (tree->coordToKeyChecked(p.x(), p.y(), p.z(), key)) set_occupied(tree, key);
    });
  }
  tree->updateInnerOccupancy();
}

bool OccupancyMap::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  return node != nullptr && tree_->isNodeOccupied(node);
}

bool OccupancyMap::known(const Eigen::Vector3d& p) const { return tree_->search(p.x(), p.y(), p.z()) != nullptr; }

double OccupancyMap::resolution() const { return tree_->getResolution(); }

std::size_t OccupancyMap::occupied_count() const {
  std::size_t n = 0;
  for (auto it = tree_->begin_leafs(); it != tree_->end_leafs(); ++it) {
    if (tree_->isNodeOccupied(*it)) ++n;
  }
  return n;
}

}  // namespace ptnav
