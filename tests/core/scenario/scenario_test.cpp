// Tests core/scenario/scenario.hpp: terrain heights and semantic validation.
#include "core/scenario/scenario.hpp"
#include "core/scenario/footprint.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

Scenario minimal() {
  Scenario s;
  s.name = "t";
  return s;
}

TEST(TerrainHeight, RampRisesLinearlyAndPlankIsFlat) {
  Scenario s = minimal();
  s.terrain.push_back(Ramp{{0, 0}, {2, 0}, 1.0, 0.3});
  s.terrain.push_back(Plank{{2, 0}, {5, 0}, 0.35, 0.3});
  EXPECT_DOUBLE_EQ(terrain_height(s, 0.0, 0.0), 0.0);
  EXPECT_NEAR(terrain_height(s, 1.0, 0.2), 0.15, 1e-12);
  EXPECT_NEAR(terrain_height(s, 2.0, 0.0), 0.3, 1e-12);
  EXPECT_NEAR(terrain_height(s, 3.5, 0.17), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(terrain_height(s, 3.5, 0.18), 0.0);  // beside the plank
  EXPECT_DOUBLE_EQ(terrain_height(s, 1.0, 0.6), 0.0);   // beside the ramp
  EXPECT_DOUBLE_EQ(terrain_height(s, -0.1, 0.0), 0.0);  // before the ramp
}

TEST(TerrainHeight, RoughIsBoundedSeededAndZeroAtItsBorder) {
  Scenario s = minimal();
  const Rough r{{-2, -2}, {2, 2}, 0.04, 0.5, 7};
  s.terrain.push_back(r);
  double max_abs = 0.0, sum_sq = 0.0;
  int n = 0;
  for (double x = -2; x <= 2; x += 0.05) {
    for (double y = -2; y <= 2; y += 0.05) {
      const double h = terrain_height(s, x, y);
      max_abs = std::max(max_abs, std::abs(h));
      sum_sq += h * h;
      ++n;
    }
  }
  EXPECT_LE(max_abs, 0.04 + 1e-12);
  EXPECT_GT(std::sqrt(sum_sq / n), 0.005);  // really rough, not flat
  EXPECT_DOUBLE_EQ(rough_height(r, -2.0, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(rough_height(r, 2.5, 0.3), 0.0);
  Rough other = r;
  other.seed = 8;
  EXPECT_EQ(rough_height(r, 0.3, 0.7), rough_height(r, 0.3, 0.7));
  EXPECT_NE(rough_height(r, 0.3, 0.7), rough_height(other, 0.3, 0.7));
}

TEST(Validate, ItemsInsideTheBoundsAndNoGoalInsideAnObstacle) {
  Scenario s = minimal();
  s.obstacles.push_back(BoxObstacle{{12, 0, 0.5}, {1, 1, 1}, 0});
  EXPECT_EQ(validate(s), "obstacles[0].box.center: outside the bounds");
  s = minimal();
  s.obstacles.push_back(CylinderObstacle{{0, -11}, 0.3, 1.0});
  EXPECT_EQ(validate(s), "obstacles[0].cylinder.center: outside the bounds");
  s = minimal();
  s.terrain.push_back(Plank{{8, 0}, {11, 0}, 0.35, 0.3});
  EXPECT_EQ(validate(s), "terrain[0].plank: outside the bounds");
  s = minimal();
  s.goals.push_back(Goal{{3.4, 0.0}, std::nullopt});
  s.obstacles.push_back(BoxObstacle{{3, 0, 0.5}, {1, 1, 1}, 0.0});
  EXPECT_EQ(validate(s), "goals[0]: the goal is in collision with obstacles[0]");
  // rotated by 45°, the corner at x = 3.4 is outside the footprint
  std::get<BoxObstacle>(s.obstacles[0]).yaw = 0.7853981633974483;
  s.goals[0].position = {3.72, 0.0};
  EXPECT_EQ(validate(s), "");
  // an overhead box (bottom at 1 m) does not block a goal
  s.goals[0].position = {3.0, 0.0};
  std::get<BoxObstacle>(s.obstacles[0]).center.z() = 1.5;
  EXPECT_EQ(validate(s), "");
  s.obstacles[0] = CylinderObstacle{{3.2, 0.0}, 0.3, 1.0};
  EXPECT_EQ(validate(s), "goals[0]: the goal is in collision with obstacles[0]");
}

TEST(Footprint, GrowsByTheMargin) {
  const Obstacle c = CylinderObstacle{{0, 0}, 0.5, 1.0};
  EXPECT_FALSE(footprint_contains(c, {0.8, 0.0}, 0.0));
  EXPECT_TRUE(footprint_contains(c, {0.8, 0.0}, 0.35));
  const Obstacle b = BoxObstacle{{0, 0, 0.5}, {2, 1, 1}, 0.0};
  EXPECT_TRUE(footprint_contains(b, {0.99, 0.49}, 0.0));
  EXPECT_FALSE(footprint_contains(b, {1.2, 0.0}, 0.1));
  EXPECT_TRUE(footprint_contains(b, {1.2, 0.0}, 0.3));
}

TEST(Validate, NamesTheFailingField) {
  Scenario s = minimal();
  EXPECT_EQ(validate(s), "");
  s.obstacles.push_back(BoxObstacle{});
  s.obstacles.push_back(BoxObstacle{{0, 0, 0}, {1, -1, 1}, 0});
  EXPECT_EQ(validate(s), "obstacles[1].box.size: must be in (0, 100] m, got -1");
  s = minimal();
  s.goals.push_back(Goal{{20, 0}, std::nullopt});
  EXPECT_EQ(validate(s), "goals[0]: outside the bounds");
  s = minimal();
  s.disturbances.push_back(Drag{5.0, 4.0, {1, 0, 0}});
  EXPECT_EQ(validate(s), "disturbances[0].drag.end: must exceed start");
  s = minimal();
  s.robot.start.x() = std::nan("");
  EXPECT_EQ(validate(s), "robot.start: must be finite");
  // Every physical quantity has a sane range (a 1e30 m amplitude used to load).
  s = minimal();
  s.terrain.push_back(Rough{{0, 0}, {1, 1}, 1e30, 0.5, 1});
  EXPECT_EQ(validate(s), "terrain[0].rough.amplitude: must be in [0, 2] m, got 1e+30");
  s = minimal();
  s.disturbances.push_back(Kick{1.0, {0, 600, 0}});
  EXPECT_EQ(validate(s), "disturbances[0].kick.impulse: magnitude must be at most 500 N*s");
}

}  // namespace
}  // namespace ptnav
