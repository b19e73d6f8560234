#pragma once
// A robot description read from a URDF (urdfdom) with its meshes (assimp): the link tree, inertias,
// joints with limits, collision shapes and visuals. Built once; the simulation turns it into a
// btMultiBody and the viewer draws it with link_world_transforms().
//
// Frames: each link L has the URDF link frame; X_PL is a pose of L in its parent P; X_WL in world W.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physics/mesh_io.hpp"

namespace ptnav::physics {

// One geometric primitive or mesh, placed in its link frame.
struct Shape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind{Kind::kBox};                                 // what it is
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()}; // pose in the link frame
  Eigen::Vector3d size{0.0, 0.0, 0.0};                   // box: full extents; cylinder: (r, r, length along z); sphere: (r, r, r) [m]
  std::string mesh_file;                                 // kMesh: resolved path
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};             // kMesh: per-axis scale
  TriangleMesh mesh;                                     // kMesh: the loaded triangles (file frame, unscaled)
  Eigen::Vector4f rgba{0.6f, 0.6f, 0.6f, 1.0f};          // visual colour
};

// One rigid link.
struct RobotLink {
  std::string name;                                 // URDF link name
  int parent{-1};                                   // index of the parent link, -1 for the root
  int joint{-1};                                    // index of the joint to the parent, -1 for the root
  double mass{0.0};                                 // [kg]
  Eigen::Vector3d com{0.0, 0.0, 0.0};               // centre of mass in the link frame [m]
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()}; // about the COM, link-frame axes [kg m^2]
  std::vector<Shape> collisions;                    // contact geometry
  std::vector<Shape> visuals;                       // drawn geometry
};

// One joint between a parent and a child link.
struct RobotJoint {
  enum class Type { kRevolute, kFixed };
  std::string name;                                      // URDF joint name
  Type type{Type::kFixed};                               // revolute (also "continuous") or fixed
  int parent{-1};                                        // parent link index
  int child{-1};                                         // child link index
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()}; // joint frame in the parent link frame (= child frame at q = 0)
  Eigen::Vector3d axis{1.0, 0.0, 0.0};                   // unit rotation axis in the joint frame
  double lower{0.0};                                     // position limit [rad]
  double upper{0.0};                                     // [rad]
  double effort{0.0};                                    // torque limit [N m]
  double velocity{0.0};                                  // speed limit [rad/s]
};

// A whole robot. Links are ordered parents first; links[0] is the root (the floating base).
struct RobotModel {
  std::string name;                // URDF robot name
  std::string source_file;         // the URDF it came from
  std::vector<RobotLink> links;    // parents before children
  std::vector<RobotJoint> joints;  // joints[links[i].joint] connects link i to its parent
  int find_link(const std::string& link_name) const;   // index, or -1
  int find_joint(const std::string& joint_name) const; // index, or -1
  double total_mass() const;                           // [kg]
};

// Parses URDF text. Mesh file names are resolved against `mesh_dir` (package:// prefixes are
// stripped) and loaded. Throws InputError naming `file` and the field (e.g. "joint[FR_hip_joint].limit")
// for malformed XML, a missing mesh, non-finite or negative inertial data, or an unsupported joint type.
RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& file, const std::string& mesh_dir);
// Reads and parses a URDF file; meshes resolve relative to the file's folder.
RobotModel load_robot_model(const std::string& urdf_path);

// World poses of every link (URDF link frames) for a root pose and joint positions indexed like
// model.joints (fixed joints ignored). `joint_positions` must have model.joints.size() entries.
std::vector<Eigen::Isometry3d> link_world_transforms(const RobotModel& model, const Eigen::Isometry3d& X_W0,
                                                     const std::vector<double>& joint_positions);

}  // namespace ptnav::physics
