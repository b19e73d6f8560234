// Tests physics/leg_kinematics.hpp: forward kinematics against the URDF tree, the Jacobian against
// finite differences, inverse kinematics round trips over seeded random joint angles.
#include "physics/leg_kinematics.hpp"

#include <random>

#include <gtest/gtest.h>

namespace ptnav::physics {
namespace {

const RobotModel& a1() {
  static const RobotModel m = load_robot_model("assets/a1/a1.urdf");
  return m;
}

Eigen::Vector3d random_q(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> hip(-0.6, 0.6), thigh(-0.5, 1.8), calf(-2.5, -1.0);
  return Eigen::Vector3d(hip(*rng), thigh(*rng), calf(*rng));
}

TEST(LegKinematics, ReadsTheA1Geometry) {
  const LegGeometry g = a1_leg_geometry(a1());
  EXPECT_NEAR(g.hip[0].x(), 0.1805, 1e-12);
  EXPECT_NEAR(g.hip[0].y(), -0.047, 1e-12);
  EXPECT_EQ(g.side[0], -1.0);
  EXPECT_EQ(g.side[1], 1.0);
  EXPECT_NEAR(g.l_abad, 0.0838, 1e-12);
  EXPECT_NEAR(g.l_thigh, 0.2, 1e-12);
  EXPECT_NEAR(g.l_calf, 0.2, 1e-12);
  EXPECT_NEAR(g.foot_radius, 0.02, 1e-12);
}

TEST(LegKinematics, UnitreeStandPosePutsTheFoot318mmBelowTheHip) {
  const LegGeometry g = a1_leg_geometry(a1());
  const Eigen::Vector3d p = foot_position(g, 1, Eigen::Vector3d(0.0, 0.67, -1.3)) - g.hip[1];
  EXPECT_NEAR(p.z(), -0.318, 1e-3);  // Unitree stand: feet 0.318 m below the hips (assets/a1/README.md)
  EXPECT_NEAR(p.y(), 0.0838, 1e-9);
}

TEST(LegKinematics, ForwardKinematicsMatchesTheUrdfTree) {
  const RobotModel& m = a1();
  const LegGeometry g = a1_leg_geometry(m);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(m.joints.size(), 0.0);
    std::array<Eigen::Vector3d, kLegs> ql;
    for (int leg = 0; leg < kLegs; ++leg) {
      ql[leg] = random_q(&rng);
      for (int k = 0; k < 3; ++k) q[static_cast<std::size_t>(g.joint_index[leg * 3 + k])] = ql[leg][k];
    }
    const auto X = link_world_transforms(m, Eigen::Isometry3d::Identity(), q);
    for (int leg = 0; leg < kLegs; ++leg) {
      EXPECT_LT((X[static_cast<std::size_t>(g.foot_link[leg])].translation() - foot_position(g, leg, ql[leg])).norm(), 1e-12);
    }
  }
}

TEST(LegKinematics, JacobianMatchesFiniteDifferences) {
  const LegGeometry g = a1_leg_geometry(a1());
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const int leg = trial % kLegs;
    const Eigen::Vector3d q = random_q(&rng);
    const Eigen::Matrix3d J = foot_jacobian(g, leg, q);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d dq = Eigen::Vector3d::Zero();
      dq[k] = 1e-6;
      const Eigen::Vector3d fd = (foot_position(g, leg, q + dq) - foot_position(g, leg, q - dq)) / 2e-6;
      EXPECT_LT((J.col(k) - fd).norm(), 1e-7);
    }
  }
}

TEST(LegKinematics, InverseKinematicsRoundTrips) {
  const LegGeometry g = a1_leg_geometry(a1());
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % kLegs;
    const Eigen::Vector3d q = random_q(&rng);
    // The solver returns the foot-below-the-hip branch (the only one a walking leg uses).
    if (std::cos(q[1]) + std::cos(q[1] + q[2]) <= 0.05) continue;
    const Eigen::Vector3d p = foot_position(g, leg, q);
    Eigen::Vector3d q2;
    ASSERT_TRUE(leg_inverse_kinematics(g, leg, p, &q2));
    EXPECT_LT((foot_position(g, leg, q2) - p).norm(), 1e-9);
    EXPECT_LT((q2 - q).norm(), 1e-6) << "the knee-back branch is the one we started from";
  }
}

TEST(LegKinematics, UnreachableTargetsArePulledIntoReach) {
  const LegGeometry g = a1_leg_geometry(a1());
  Eigen::Vector3d q;
  EXPECT_FALSE(leg_inverse_kinematics(g, 0, g.hip[0] + Eigen::Vector3d(0.0, -0.0838, -1.0), &q));
  EXPECT_TRUE(q.allFinite());
  EXPECT_NEAR((foot_position(g, 0, q) - g.hip[0]).norm(), std::hypot(0.0838, 0.4), 1e-4);
}

}  // namespace
}  // namespace ptnav::physics
