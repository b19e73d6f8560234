// Tests core/mapping/grid_planning_map.hpp: the collision grid's guarantee against exact geometry,
// clearance and {s, v} pairs against brute force, m_o, h's gradient, the height band (bridge
// rubble), and the live update.
#include "core/mapping/grid_planning_map.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "tests/core/planning/random_scenarios.hpp"

namespace ptnav {
namespace {

using testing::min_footprint_distance;

TEST(GridPlanningMap, FreeMeansClearOfObstaclesByRadiusAndMargin) {
  const MappingParams mp;
  const double required = mp.robot_radius + mp.safety_margin;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(0.0, 20.0);
  int free_count = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario s = testing::random_scenario(seed);
    const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
    const double res = map.resolution();
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector2d p(pos(rng), pos(rng));
      const double exact = min_footprint_distance(s, p);
      if (!map.in_collision(p)) {
        ++free_count;
        ASSERT_GE(exact, required) << "seed " << seed << " p " << p.transpose();
      }
      // Not needlessly conservative: far enough from everything is free.
      if (exact > map.inflation_radius() + res * std::sqrt(2.0)) {
        ASSERT_FALSE(map.in_collision(p)) << "seed " << seed << " p " << p.transpose();
      }
      // Clearance: within a cell diagonal of the exact distance (raster and cell-centre transform).
      if (exact > 0.0 && exact < 5.0) {
        const double c = map.clearance(p);
        ASSERT_NEAR(c, exact, res * std::sqrt(2.0)) << p.transpose();
        ObstaclePair pair;
        ASSERT_TRUE(map.nearest_obstacle(p, 10.0, &pair));
        EXPECT_NEAR(pair.direction.norm(), 1.0, 1e-12);
        EXPECT_NEAR((p - pair.surface).dot(pair.direction), pair.distance, 1e-9);
        EXPECT_LE(min_footprint_distance(s, pair.surface), res * std::sqrt(2.0));  // s is on (or near) the boundary
      }
    }
  }
  EXPECT_GT(free_count, 10000);
  EXPECT_THROW(GridPlanningMap::from_scenario(Scenario{}, {}, MappingParams{.resolution = -1.0}), std::invalid_argument);
}

TEST(GridPlanningMap, InsideAnObstacleThePairPointsOut) {
  Scenario s;
  s.name = "t";
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(10, 10);
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(5, 5, 0.5), Eigen::Vector3d(2, 2, 1), 0.0});
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  ObstaclePair pair;
  ASSERT_TRUE(map.nearest_obstacle({5.65, 5.0}, 5.0, &pair));
  EXPECT_LT(pair.distance, 0.0);
  EXPECT_NEAR(pair.direction.x(), 1.0, 1e-9);  // toward the nearest face at x = 6
  EXPECT_NEAR(pair.surface.x(), 6.0, 0.11);
  EXPECT_DOUBLE_EQ(map.clearance({5.65, 5.0}), 0.0);
  // m_o: 0 far away, 1 inside, a fraction at the face.
  EXPECT_DOUBLE_EQ(map.obstacle_density({1.0, 1.0}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(map.obstacle_density({5.0, 5.0}, 0.5), 1.0);
  const double edge = map.obstacle_density({6.0, 5.0}, 0.5);
  EXPECT_GT(edge, 0.3);
  EXPECT_LT(edge, 0.7);
  EXPECT_TRUE(map.in_collision({-0.1, 5.0}));  // out of bounds
}

TEST(GridPlanningMap, HeightBandRubbleBlocksTheFloorNotThePlank) {
  Scenario s;
  s.name = "t";
  s.bounds.min = Eigen::Vector2d(-5, -3);
  s.bounds.max = Eigen::Vector2d(5, 3);
  s.terrain.emplace_back(Ramp{Eigen::Vector2d(-3.3, 0.0), Eigen::Vector2d(-1.5, 0.0), 0.35, 0.3});
  s.terrain.emplace_back(Plank{Eigen::Vector2d(-1.5, 0.0), Eigen::Vector2d(1.5, 0.0), 0.35, 0.3});
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(0.0, -0.5, 0.075), Eigen::Vector3d(3.0, 0.6, 0.15), 0.0});
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(0.0, 0.5, 0.075), Eigen::Vector3d(3.0, 0.6, 0.15), 0.0});
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  EXPECT_FALSE(map.in_collision({0.0, 0.02}));   // on the plank, above the rubble
  EXPECT_FALSE(map.in_collision({-2.4, 0.02}));  // on the ramp
  EXPECT_TRUE(map.in_collision({0.0, 0.16}));    // plank edge: untraversable
  EXPECT_TRUE(map.in_collision({0.0, -0.5}));    // on the rubble
  EXPECT_TRUE(map.in_collision({0.0, -1.0}));    // floor beside the rubble: 0.15 m sticks into the body band
  EXPECT_FALSE(map.in_collision({0.0, -1.8}));   // far enough
  EXPECT_TRUE(map.in_collision({-1.8, 0.4}));    // floor beside the high end of the ramp
  // Terrain cost gradient matches finite differences (bilinear, away from cell-centre lines).
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-2.43, 0.13), Eigen::Vector2d(0.27, 0.07), Eigen::Vector2d(1.61, -0.28)}) {
    Eigen::Vector2d g;
    (void)map.terrain_cost(p, &g);
    const double e = 1e-6;
    const double gx = (map.terrain_cost(p + Eigen::Vector2d(e, 0)) - map.terrain_cost(p - Eigen::Vector2d(e, 0))) / (2 * e);
    const double gy = (map.terrain_cost(p + Eigen::Vector2d(0, e)) - map.terrain_cost(p - Eigen::Vector2d(0, e))) / (2 * e);
    EXPECT_NEAR(g.x(), gx, 1e-6);
    EXPECT_NEAR(g.y(), gy, 1e-6);
  }
}

TEST(GridPlanningMap, ObstacleDistanceInterpolatesTheDistanceFieldWithItsExactGradient) {
  // The optimiser's J_o lookup: close to the exact distance (raster, cell-centre sampling and
  // bilinear interpolation), never much above it, with the interpolant's own gradient.
  const Scenario s = testing::random_scenario(4);
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  const double res = map.resolution();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> pos(0.5, 19.5);
  int checked = 0;
  double worst_low = 0.0, worst_high = 0.0;
  int away = 0, aligned = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2d p(pos(rng), pos(rng));
    const double exact = min_footprint_distance(s, p);
    double d = 0.0;
    Eigen::Vector2d g;
    if (!map.obstacle_distance(p, 10.0, &d, &g)) {
      EXPECT_GT(exact, 10.0 - res * std::sqrt(2.0)) << p.transpose();
      continue;
    }
    ++checked;
    // The raster is conservative (every cell a footprint overlaps): at most a cell diagonal low;
    // sampling at cell centres and interpolating adds at most half a diagonal either way.
    ASSERT_LE(d, std::max(exact, 0.0) + 0.5 * res * std::sqrt(2.0)) << p.transpose();
    if (exact > 0.0) {
      ASSERT_GE(d, exact - 1.5 * res * std::sqrt(2.0)) << p.transpose();
    }
    if (exact > 0.0) worst_low = std::max(worst_low, exact - d);
    worst_high = std::max(worst_high, d - std::max(exact, 0.0));
    EXPECT_LE(g.norm(), std::sqrt(2.0) + 1e-9);  // each component is a difference quotient of a 1-Lipschitz field
    const double e = 1e-7;
    double dp = 0.0, dm = 0.0;
    Eigen::Vector2d unused;
    for (int a = 0; a < 2; ++a) {
      const Eigen::Vector2d step = e * Eigen::Vector2d::Unit(a);
      ASSERT_TRUE(map.obstacle_distance(p + step, 100.0, &dp, &unused));
      ASSERT_TRUE(map.obstacle_distance(p - step, 100.0, &dm, &unused));
      EXPECT_NEAR((dp - dm) / (2 * e), g(a), 1e-5) << p.transpose();
    }
    // Away from the obstacles it mostly points like the {s, v} pair; not everywhere: on the
    // ridges between two obstacles the interpolant blends both directions (as it should).
    ObstaclePair pair;
    if (exact > 3 * res && map.nearest_obstacle(p, 10.0, &pair)) {
      ++away;
      aligned += g.dot(pair.direction) > 0.9 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 15000);
  std::printf("obstacle_distance vs exact: at most %.3f m low, %.3f m high; gradient within 26 deg of the pair "
              "direction at %d of %d points\n", worst_low, worst_high, aligned, away);
  EXPECT_GT(aligned, 0.9 * away);
  // Beyond max_range: no answer.
  double d = 0.0;
  Eigen::Vector2d g;
  EXPECT_FALSE(map.obstacle_distance({1.0, 1.0}, 0.01, &d, &g));
}

TEST(GridPlanningMap, LiveScanAddsAnObstacle) {
  // A scan as the robot's LiDAR sees a 0.4 m box 0.8 m tall: its side faces and the floor around.
  // (Live maps cannot tell a box top from a platform: an observed flat top counts as ground and
  // only its edges block; the side-face ring already keeps the robot off it.)
  ElevationMap elevation({0, 0}, {10, 10}, MappingParams{});
  GridPlanningMap map(std::move(elevation));
  EXPECT_FALSE(map.in_collision({5.5, 5.0}));
  std::vector<Eigen::Vector3d> scan;
  for (double t = -0.2; t <= 0.2; t += 0.03) {
    for (double z = 0.0; z <= 0.8; z += 0.05) {
      scan.emplace_back(4.8, 5.0 + t, z);
      scan.emplace_back(5.2, 5.0 + t, z);
      scan.emplace_back(5.0 + t, 4.8, z);
      scan.emplace_back(5.0 + t, 5.2, z);
    }
  }
  for (double x = 3.0; x <= 7.0; x += 0.05) {
    for (double y = 3.0; y <= 7.0; y += 0.05) {
      if (std::abs(x - 5.0) > 0.25 || std::abs(y - 5.0) > 0.25) scan.emplace_back(x, y, 0.0);
    }
  }
  map.insert_point_cloud(scan);
  EXPECT_TRUE(map.in_collision({5.2, 5.0}));
  EXPECT_TRUE(map.in_collision({5.6, 5.0}));
  EXPECT_FALSE(map.in_collision({6.5, 5.0}));
  // Live step edges are marked on both sides of a face, so clearance reads up to two cells short.
  EXPECT_NEAR(map.clearance({6.0, 5.0}), 0.8, 0.25);
  EXPECT_LE(map.clearance({6.0, 5.0}), 0.8);
}

TEST(GridPlanningMap, ShadowEdgeBesideARaisedStrip) {
  // Live map: a 0.3 m strip along x at |y| < 0.2 and the floor at |y| >= 0.5 seen; the cells
  // between (right beside the strip, hidden by its edge from a sensor above it) unseen.
  const MappingParams p;
  GridPlanningMap grid(ElevationMap({-2, -2}, {2, 2}, p));
  std::vector<Eigen::Vector3d> pts;
  for (double x = -1.95; x < 2.0; x += 0.05) {
    for (double y = -1.95; y < 2.0; y += 0.05) {
      if (std::abs(y) < 0.2) pts.emplace_back(x, y, 0.3);
      else if (std::abs(y) >= 0.5) pts.emplace_back(x, y, 0.0);
    }
  }
  grid.insert_point_cloud(pts);
  const ElevationMap& e = grid.elevation();
  const Eigen::Vector2i beside = e.cell_of({0.0, 0.25}), by_floor = e.cell_of({0.0, 0.45});
  EXPECT_FALSE(e.known(beside.x(), beside.y()));
  EXPECT_TRUE(grid.shadow_edge(beside.x(), beside.y()));         // next to the strip: a possible drop
  EXPECT_FALSE(grid.shadow_edge(by_floor.x(), by_floor.y()));    // next to the floor only: level with it
  EXPECT_FALSE(grid.in_collision({0.0, 0.25}));  // the map itself stays optimistic (the caller applies it near the robot)
  // Unseen floor next to seen floor, far from any raised cell: no drop.
  GridPlanningMap flat(ElevationMap({-2, -2}, {2, 2}, p));
  std::vector<Eigen::Vector3d> f;
  for (double x = -1.95; x < 2.0; x += 0.05) f.emplace_back(x, 0.02, 0.0);
  flat.insert_point_cloud(f);
  const Eigen::Vector2i n = flat.elevation().cell_of({0.0, 0.15});
  EXPECT_FALSE(flat.elevation().known(n.x(), n.y()));
  EXPECT_FALSE(flat.shadow_edge(n.x(), n.y()));
  EXPECT_FALSE(flat.in_collision({0.0, 0.15}));
}

// The collision grid (blocked) and O against the rule of the header, evaluated cell by cell with
// two loops over the inflation disc (what update_collision computes with row-span maxima), on
// random partly seen live maps: boxes, planks, gaps and unknown cells near the map's edges.
TEST(GridPlanningMap, CollisionGridEqualsTheDiscRule) {
  const MappingParams p;
  for (std::uint64_t seed = 11; seed <= 13; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    GridPlanningMap map(ElevationMap({-3, -2}, {4, 3}, p));
    for (int scan = 0; scan < 6; ++scan) {
      std::vector<Eigen::Vector3d> pts;
      for (int q = 0; q < 3; ++q) {
        const double x0 = -3.5 + 8.0 * u(rng), y0 = -2.5 + 6.0 * u(rng);
        const double w = 0.1 + 2.0 * u(rng), h = 0.1 + 2.0 * u(rng);
        const double z = u(rng) < 0.4 ? 0.0 : 0.5 * u(rng);
        const double density = u(rng) < 0.5 ? 0.05 : 0.17;
        for (double x = x0; x < x0 + w; x += density)
          for (double y = y0; y < y0 + h; y += density) pts.emplace_back(x, y, z + 0.01 * u(rng));
      }
      map.insert_point_cloud(pts);
      const ElevationMap& e = map.elevation();
      const double res = e.resolution(), step = p.step_critical, R = map.inflation_radius();
      const int r = static_cast<int>(std::ceil(R / res));
      for (int j = 0; j < e.ny(); ++j) {
        for (int i = 0; i < e.nx(); ++i) {
          double g = e.ground(i, j);
          bool blocked = !e.traversable(i, j);
          if (!e.known(i, j)) {
            g = 0.0;
            bool any = false;
            for (int dj = -r; dj <= r; ++dj)
              for (int di = -r; di <= r; ++di) {
                const int ii = i + di, jj = j + dj;
                if (std::hypot(di, dj) * res > R || !e.contains(ii, jj) || !e.known(ii, jj) || !e.traversable(ii, jj)) continue;
                g = any ? std::max(g, e.ground(ii, jj)) : e.ground(ii, jj);
                any = true;
              }
          }
          for (int dj = -r; dj <= r; ++dj)
            for (int di = -r; di <= r; ++di) {
              const int ii = i + di, jj = j + dj;
              if (std::hypot(di, dj) * res > R || !e.contains(ii, jj) || !e.known(ii, jj)) continue;
              if (e.surface(ii, jj) > g + step) blocked = true;
            }
          const bool o = e.known(i, j) && (e.surface(i, j) - g > step || !e.traversable(i, j));
          ASSERT_EQ(map.blocked(i, j), blocked) << seed << "/" << scan << " (" << i << ", " << j << ")";
          ASSERT_EQ(map.obstacle(i, j), o) << seed << "/" << scan << " (" << i << ", " << j << ")";
        }
      }
    }
  }
}

// The incremental update (dirty tiles, column/row-limited distance transforms) must give exactly
// what a rebuild over the whole map gives, after every one of a sequence of random scans: random
// patches of floor, boxes and planks at random heights, seen partly, higher later, with gaps.
TEST(GridPlanningMap, IncrementalUpdateEqualsFullRebuild) {
  const MappingParams p;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    GridPlanningMap map(ElevationMap({-4, -3}, {5, 4}, p));
    for (int scan = 0; scan < 8; ++scan) {
      std::vector<Eigen::Vector3d> pts;
      const int patches = 1 + static_cast<int>(u(rng) * 4);
      for (int q = 0; q < patches; ++q) {
        const double x0 = -4.0 + 9.0 * u(rng), y0 = -3.0 + 7.0 * u(rng);
        const double w = 0.1 + 2.5 * u(rng), h = 0.1 + 2.5 * u(rng);
        const double z = u(rng) < 0.4 ? 0.0 : 0.6 * u(rng);
        const double density = u(rng) < 0.5 ? 0.05 : 0.17;  // 0.17 m spacing leaves unseen cells
        for (double x = x0; x < x0 + w; x += density)
          for (double y = y0; y < y0 + h; y += density) pts.emplace_back(x, y, z + 0.01 * u(rng));
      }
      map.insert_point_cloud(pts);
      // Reference: the same elevation inputs, every layer and field recomputed over the whole map.
      ElevationMap e = map.elevation();
      e.update_layers(e.all());
      const GridPlanningMap ref(e);
      const ElevationMap& a = map.elevation();
      for (int j = 0; j < e.ny(); ++j) {
        for (int i = 0; i < e.nx(); ++i) {
          ASSERT_EQ(a.slope(i, j), e.slope(i, j)) << seed << "/" << scan << " (" << i << ", " << j << ")";
          ASSERT_EQ(a.step(i, j), e.step(i, j));
          ASSERT_EQ(a.roughness(i, j), e.roughness(i, j));
          ASSERT_EQ(a.traversability(i, j), e.traversability(i, j));
          ASSERT_EQ(a.terrain_cost(i, j), e.terrain_cost(i, j));
          ASSERT_EQ(a.traversable(i, j), e.traversable(i, j));
          ASSERT_EQ(map.blocked(i, j), ref.blocked(i, j)) << seed << "/" << scan << " (" << i << ", " << j << ")";
          ASSERT_EQ(map.obstacle(i, j), ref.obstacle(i, j));
          const Eigen::Vector2d c = e.center(i, j);
          double d1 = 0, d2 = 0;
          Eigen::Vector2d g1, g2;
          ASSERT_EQ(map.obstacle_distance(c, 1e9, &d1, &g1), ref.obstacle_distance(c, 1e9, &d2, &g2));
          ASSERT_EQ(d1, d2) << seed << "/" << scan << " (" << i << ", " << j << ")";
          ASSERT_EQ(map.clearance(c), ref.clearance(c));
          ASSERT_EQ(map.obstacle_density(c, 0.4), ref.obstacle_density(c, 0.4));
        }
      }
      for (int k = 0; k < 200; ++k) {
        const Eigen::Vector2d q(-4.0 + 9.0 * u(rng), -3.0 + 7.0 * u(rng));
        ObstaclePair pa, pb;
        ASSERT_EQ(map.nearest_obstacle(q, 50.0, &pa), ref.nearest_obstacle(q, 50.0, &pb));
        if (map.nearest_obstacle(q, 50.0, &pa)) {
          ASSERT_EQ(pa.distance, pb.distance);
          ASSERT_EQ(pa.surface, pb.surface);
        }
        ASSERT_EQ(map.terrain_cost(q), ref.terrain_cost(q));
      }
    }
  }
}

}  // namespace
}  // namespace ptnav
