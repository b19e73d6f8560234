// Tests core/navigation/clearance.hpp against hand-computed distances.
#include "core/navigation/clearance.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

TEST(Clearance, BoxCylinderAndMeshDisc) {
  Scenario s;
  BoxObstacle box;
  box.size = {2, 1, 1};
  s.obstacles.emplace_back(box);
  CylinderObstacle cyl;
  cyl.center = {5, 0};
  cyl.radius = 0.5;
  s.obstacles.emplace_back(cyl);
  MeshObstacle mesh;
  mesh.file = "x.obj";
  s.obstacles.emplace_back(mesh);
  const ClearanceModel m = make_clearance_model(s, {FootprintDisc{{0, 6}, 0.3}});
  EXPECT_NEAR(clearance(m, {2.0, 0.0}), 1.0, 1e-12);          // 1 m from the box's +x face
  EXPECT_NEAR(clearance(m, {2.0, 1.5}), std::hypot(1.0, 1.0), 1e-12);  // from its corner
  EXPECT_EQ(clearance(m, {0.2, 0.1}), 0.0);                   // inside
  EXPECT_NEAR(clearance(m, {5.0, 2.0}), 1.5, 1e-12);          // cylinder
  EXPECT_NEAR(clearance(m, {0.0, 5.0}), 0.7, 1e-12);          // mesh disc
}

TEST(Clearance, RotatedBoxMatchesSampledBoundary) {
  Scenario s;
  BoxObstacle box;
  box.center = {1, 2, 0.5};
  box.size = {3, 1, 1};
  box.yaw = 0.7;
  s.obstacles.emplace_back(box);
  const ClearanceModel m = make_clearance_model(s);
  // brute force: distance to densely sampled boundary points, for points outside the box
  std::vector<Eigen::Vector2d> boundary;
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (int k = 0; k < 4000; ++k) {
    const double u = k / 4000.0;
    const Eigen::Vector2d q[4] = {{-1.5 + 3 * u, -0.5}, {-1.5 + 3 * u, 0.5}, {-1.5, -0.5 + u}, {1.5, -0.5 + u}};
    for (const auto& p : q) boundary.emplace_back(1 + c * p.x() - sn * p.y(), 2 + sn * p.x() + c * p.y());
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-4, 6);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d p(U(rng), U(rng));
    const double d = clearance(m, p);
    if (d == 0.0) continue;
    double best = 1e9;
    for (const auto& b : boundary) best = std::min(best, (b - p).norm());
    EXPECT_NEAR(d, best, 2e-3) << p.transpose();
  }
}

}  // namespace
}  // namespace ptnav
