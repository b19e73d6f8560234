#pragma once
// Kinematics of the A1's four legs in the trunk frame B (x forward, y left, z up, origin at the
// trunk link frame). Leg order and joint order follow the SDK: FR, FL, RR, RL; hip (abduction,
// about x), thigh (about y), calf (about y). The foot point is the centre of the foot sphere.
#include <array>

#include <Eigen/Core>

#include "physics/robot_model.hpp"

namespace ptnav::physics {

inline constexpr int kLegs = 4;                // FR, FL, RR, RL
inline constexpr int kJoints = 12;             // 3 per leg
inline constexpr const char* kLegNames[kLegs] = {"FR", "FL", "RR", "RL"};

// The A1 leg geometry, read from a RobotModel by a1_leg_geometry().
struct LegGeometry {
  std::array<Eigen::Vector3d, kLegs> hip{};  // hip (abduction) joint origin in B [m]
  std::array<double, kLegs> side{};          // +1 for left legs, -1 for right
  double l_abad{0.0838};                     // hip -> thigh joint lateral offset [m]
  double l_thigh{0.2};                       // thigh joint -> calf joint [m]
  double l_calf{0.2};                        // calf joint -> foot centre [m]
  double foot_radius{0.02};                  // foot sphere radius [m]
  std::array<int, kJoints> joint_index{};    // index into RobotModel::joints, in SDK order
  std::array<int, kLegs> foot_link{};        // index into RobotModel::links of each foot (or calf)
};

// Reads the geometry from the joints named {FR,FL,RR,RL}_{hip,thigh,calf}_joint and the foot links
// {leg}_foot. Throws InputError (naming model.source_file and the joint) if one is missing or not
// shaped like an A1 leg.
LegGeometry a1_leg_geometry(const RobotModel& model);

// Foot centre in B for joint angles q = (hip, thigh, calf) of `leg`.
Eigen::Vector3d foot_position(const LegGeometry& g, int leg, const Eigen::Vector3d& q);
// d(foot position in B)/dq, 3x3.
Eigen::Matrix3d foot_jacobian(const LegGeometry& g, int leg, const Eigen::Vector3d& q);
// Joint angles placing the foot centre at p_B (knee backwards). Unreachable targets are pulled to
// the reachable workspace; returns false in that case (q is still set).
bool leg_inverse_kinematics(const LegGeometry& g, int leg, const Eigen::Vector3d& p_B, Eigen::Vector3d* q);

}  // namespace ptnav::physics
