// Tests core/mapping/occupancy_map.hpp: exact fill from scenario geometry and ray insertion.
#include "core/mapping/occupancy_map.hpp"

#include <gtest/gtest.h>

namespace ptnav {
namespace {

TEST(OccupancyMap, ExactFillFromScenarioGeometry) {
  Scenario s;
  s.name = "t";
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(2, 0, 0.5), Eigen::Vector3d(1, 1, 1), 0.0});
  s.obstacles.emplace_back(CylinderObstacle{Eigen::Vector2d(-2, 0), 0.3, 1.5});
  s.terrain.emplace_back(Plank{Eigen::Vector2d(0, 3), Eigen::Vector2d(3, 3), 0.6, 0.3});
  OccupancyMap map(0.1);
  map.insert_scenario(s, {});
  EXPECT_TRUE(map.occupied({2.0, 0.0, 0.5}));
  EXPECT_TRUE(map.occupied({2.45, 0.45, 0.95}));
  EXPECT_FALSE(map.occupied({2.0, 0.0, 1.15}));
  EXPECT_FALSE(map.occupied({3.5, 0.0, 0.5}));
  EXPECT_TRUE(map.occupied({-2.0, 0.1, 1.4}));
  EXPECT_FALSE(map.occupied({-2.0, 0.45, 0.5}));
  EXPECT_TRUE(map.occupied({1.5, 3.0, 0.15}));   // under the plank surface
  EXPECT_FALSE(map.occupied({1.5, 3.0, 0.45}));  // above it
  // A mesh triangle marks its surface voxels.
  TriangleMesh mesh;
  mesh.vertices = {{5, 5, 0.5}, {6, 5, 0.5}, {5, 6, 0.5}};
  mesh.indices = {{0, 1, 2}};
  map.insert_scenario(Scenario{}, {mesh});
  EXPECT_TRUE(map.occupied({5.2, 5.2, 0.52}));
  EXPECT_FALSE(map.occupied({5.9, 5.9, 0.52}));
  EXPECT_GT(map.occupied_count(), 1000u);
}

TEST(OccupancyMap, RayInsertionMarksEndpointsOccupiedAndRaysFree) {
  OccupancyMap map(0.1);
  std::vector<Eigen::Vector3d> wall;
  for (double y = -1.0; y <= 1.0; y += 0.05) {
    for (double z = 0.2; z <= 0.8; z += 0.05) wall.emplace_back(5.0, y, z);
  }
  map.insert_point_cloud(wall, {0.0, 0.0, 0.5}, 10.0);
  EXPECT_TRUE(map.occupied({5.02, 0.0, 0.5}));
  EXPECT_TRUE(map.known({2.5, 0.0, 0.5}));
  EXPECT_FALSE(map.occupied({2.5, 0.0, 0.5}));
  EXPECT_FALSE(map.known({-3.0, 0.0, 0.5}));
  // max_range: a far wall is only cleared up to the range, not marked.
  OccupancyMap short_range(0.1);
  short_range.insert_point_cloud(wall, {0.0, 0.0, 0.5}, 3.0);
  EXPECT_FALSE(short_range.occupied({5.02, 0.0, 0.5}));
  EXPECT_TRUE(short_range.known({2.0, 0.0, 0.5}));
  EXPECT_THROW(OccupancyMap(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ptnav
