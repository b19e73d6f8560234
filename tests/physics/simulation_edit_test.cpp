// Tests physics/simulation.hpp's obstacle edits (add_obstacle, move_obstacle, remove_obstacle):
// each changes both the physics world (the robot touches the body) and the LiDAR's ray twin (a
// ray meets it), between two steps, and bad handles are refused.
#include "physics/simulation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "app/config/asset_paths.hpp"
#include "tests/test_support.hpp"

namespace ptnav::physics {
namespace {

SimPaths paths() {
  SimPaths p;
  p.urdf_file = "assets/a1/a1.urdf";
  p.resolve_mesh = ptnav::app::scenario_file_resolver("");
  return p;
}

Scenario room_with_pillar() {
  Scenario s;
  s.name = "room";
  s.bounds.min = Eigen::Vector2d(-10, -10);
  s.bounds.max = Eigen::Vector2d(10, 10);
  s.obstacles = {CylinderObstacle{{0.0, 4.0}, 0.3, 1.5}};
  return s;
}

SimParams no_lidar() {
  SimParams p;
  p.lidar.enabled = false;
  return p;
}

constexpr double kZ = 0.6;  // ray height: above the robot's trunk, below the obstacles' tops [m]
const double kInf = std::numeric_limits<double>::infinity();

TEST(SimulationEdits, TheScenariosObstaclesHaveTheFirstHandles) {
  Simulation sim(room_with_pillar(), no_lidar(), 1, paths());
  EXPECT_EQ(sim.obstacle_handles(), std::vector<int>{0});
  EXPECT_NEAR(sim.cast_ray({0, 0, kZ}, {0, 8, kZ}), 3.7, 1e-3);
  // moving the pillar moves its ray twin
  sim.move_obstacle(0, CylinderObstacle{{0.0, 6.0}, 0.3, 1.5});
  EXPECT_NEAR(sim.cast_ray({0, 0, kZ}, {0, 8, kZ}), 5.7, 1e-3);
}

TEST(SimulationEdits, AnAddedBoxIsSeenMovedAndRemoved) {
  Simulation sim(room_with_pillar(), no_lidar(), 1, paths());
  sim.step(0.2);
  EXPECT_EQ(sim.cast_ray({0, 0, kZ}, {5, 0, kZ}), kInf);
  const int h = sim.add_obstacle(BoxObstacle{{2.0, 0.0, 0.5}, {0.4, 1.0, 1.0}, 0.0});
  EXPECT_EQ(h, 1);
  EXPECT_EQ(sim.obstacle_handles(), (std::vector<int>{0, 1}));
  EXPECT_NEAR(sim.cast_ray({0, 0, kZ}, {5, 0, kZ}), 1.8, 1e-3);
  // the LiDAR sees its face
  int on_face = 0;
  for (const auto& q : sim.scan_now().points_W)
    if (std::abs(q.x() - 1.8) < 0.05 && std::abs(q.y()) < 0.5 && q.z() > 0.05) ++on_face;
  EXPECT_GT(on_face, 10);
  sim.move_obstacle(h, BoxObstacle{{3.0, 0.0, 0.5}, {0.4, 1.0, 1.0}, 0.0});
  EXPECT_NEAR(sim.cast_ray({0, 0, kZ}, {5, 0, kZ}), 2.8, 1e-3);
  sim.step(0.1);  // the simulation runs on with the moved body
  sim.remove_obstacle(h);
  EXPECT_EQ(sim.cast_ray({0, 0, kZ}, {5, 0, kZ}), kInf);
  EXPECT_EQ(sim.obstacle_handles(), std::vector<int>{0});
  sim.step(0.1);
  // handles are not reused
  EXPECT_EQ(sim.add_obstacle(CylinderObstacle{{-2.0, 0.0}, 0.2, 1.0}), 2);
  EXPECT_NEAR(sim.cast_ray({0, 0, kZ}, {-5, 0, kZ}), 1.8, 1e-3);
}

TEST(SimulationEdits, ABodyAddedOnTheRobotTouchesItAndItsRemovalEndsTheContacts) {
  Simulation sim(room_with_pillar(), no_lidar(), 1, paths());
  sim.step(1.0);  // standing
  ASSERT_FALSE(sim.state().obstacle_contact);
  const Eigen::Vector3d p = sim.state().p_WB;
  // a thin slab through the trunk: the physics world has it at the next step
  const int h = sim.add_obstacle(BoxObstacle{{p.x(), p.y(), p.z()}, {0.05, 0.05, 0.05}, 0.0});
  sim.step(0.01);
  EXPECT_GT(sim.state().collisions, 0);  // contact onsets with an obstacle body
  sim.remove_obstacle(h);
  sim.step(0.05);
  const long after_removal = sim.state().collisions;
  sim.step(0.5);
  EXPECT_FALSE(sim.state().obstacle_contact);
  EXPECT_EQ(sim.state().collisions, after_removal);
}

// The scan cast on two threads (the default; each against its own copy of the LiDAR's world) is
// the scan cast on one, bit for bit, on terrain and around obstacles, before and after edits (the
// copy follows every add, move and remove).
TEST(SimulationEdits, AScanOnTwoThreadsIsTheScanOnOneThroughEveryEdit) {
  Scenario sc = room_with_pillar();
  sc.obstacles.push_back(BoxObstacle{{-2.0, 1.0, 0.3}, {0.6, 0.6, 0.6}, 0.4});
  sc.terrain.push_back(Ramp{{1.0, -3.0}, {3.0, -3.0}, 1.0, 0.3});
  sc.terrain.push_back(Rough{{-4.0, -6.0}, {4.0, -4.0}, 0.05, 0.5, 3});
  SimParams one, two;
  one.lidar.threads = 1;
  two.lidar.threads = 2;
  Simulation a(sc, one, 5, paths()), b(sc, two, 5, paths());
  auto same = [&](const char* when) {
    const LidarScan sa = a.scan_now(), sb = b.scan_now();
    ASSERT_EQ(sa.ranges.size(), sb.ranges.size()) << when;
    int hits = 0;
    for (std::size_t i = 0; i < sa.ranges.size(); ++i) {
      ASSERT_EQ(std::isinf(sa.ranges[i]), std::isinf(sb.ranges[i])) << when << " ray " << i;
      if (std::isfinite(sa.ranges[i])) {
        ASSERT_EQ(sa.ranges[i], sb.ranges[i]) << when << " ray " << i;
        ++hits;
      }
    }
    EXPECT_EQ(sa.points_W, sb.points_W) << when;
    EXPECT_GT(hits, 1000) << when;  // the floor, the ramp, the rough patch and the bodies
  };
  a.step(0.3);
  b.step(0.3);
  same("at the start");
  const int ha = a.add_obstacle(BoxObstacle{{1.5, 0.5, 0.5}, {0.4, 1.0, 1.0}, 0.0});
  const int hb = b.add_obstacle(BoxObstacle{{1.5, 0.5, 0.5}, {0.4, 1.0, 1.0}, 0.0});
  same("after an add");
  a.move_obstacle(ha, BoxObstacle{{0.8, -1.0, 0.5}, {0.4, 1.0, 1.0}, 0.7});
  b.move_obstacle(hb, BoxObstacle{{0.8, -1.0, 0.5}, {0.4, 1.0, 1.0}, 0.7});
  same("after a move");
  a.remove_obstacle(0);
  b.remove_obstacle(0);
  same("after a remove");
}

TEST(SimulationEdits, BadHandlesAndObstaclesAreRefused) {
  Simulation sim(room_with_pillar(), no_lidar(), 1, paths());
  EXPECT_THROW(sim.move_obstacle(7, BoxObstacle{}), std::invalid_argument);
  EXPECT_THROW(sim.remove_obstacle(7), std::invalid_argument);
  EXPECT_THROW(sim.add_obstacle(BoxObstacle{{1, 1, 0.5}, {-1, 1, 1}, 0.0}), std::invalid_argument);
  EXPECT_THROW(sim.add_obstacle(CylinderObstacle{{1, 1}, std::nan(""), 1.0}), std::invalid_argument);
  sim.remove_obstacle(0);
  EXPECT_THROW(sim.remove_obstacle(0), std::invalid_argument);
  EXPECT_TRUE(sim.obstacle_handles().empty());
}

}  // namespace
}  // namespace ptnav::physics
