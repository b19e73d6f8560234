#pragma once
// What the off-screen renderer draws: a flat list of lit, coloured triangles in the world frame W
// (x forward, y left, z up, metres), built from a Scenario (plus its meshes, the A1's links and,
// for a run, the robot's path, plan, local target and occupied voxels). Plain values; building it
// needs no GL, so it can be tested and timed on its own.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/mapping/triangle_mesh.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::physics {
struct RobotModel;
}

namespace ptnav::app::render {

// One vertex as the GPU reads it (interleaved, 40 bytes).
struct Vertex {
  std::array<float, 3> p{};   // position in W [m]
  std::array<float, 3> n{};   // unit normal in W
  std::array<float, 3> c{};   // linear RGB albedo in [0, 1]
  float grid{0.0f};           // 1: the fragment shader draws the 1 m grid on it (ground, terrain)
};

// A triangle list (three vertices per triangle, no index buffer: flat normals per face).
struct Scene {
  std::vector<Vertex> vertices;                 // 3 per triangle
  Bounds bounds;                                // the scenario's planning area (framing) [m]
  double z_max{1.0};                            // highest point drawn (framing) [m]
  std::optional<Eigen::Isometry3d> robot_pose;  // trunk pose in W, for the chase camera
  std::size_t triangles() const { return vertices.size() / 3; }
};

// The colours, one per kind of thing (linear RGB in [0, 1]): obstacles, terrain and ground are far
// apart so that a top view tells them apart at a glance (and the must-show test can check it).
namespace palette {
inline constexpr std::array<float, 3> kGround{0.80f, 0.80f, 0.76f};     // free flat ground: light grey
inline constexpr std::array<float, 3> kTerrain{0.86f, 0.58f, 0.22f};    // ramps, planks, rough: ochre
inline constexpr std::array<float, 3> kBox{0.22f, 0.33f, 0.62f};        // boxes: slate blue
inline constexpr std::array<float, 3> kCylinder{0.50f, 0.24f, 0.58f};   // cylinders: purple
inline constexpr std::array<float, 3> kMesh{0.18f, 0.50f, 0.20f};       // mesh obstacles: green
inline constexpr std::array<float, 3> kGoal{0.90f, 0.12f, 0.12f};       // goals: red
inline constexpr std::array<float, 3> kGoalDigit{1.0f, 1.0f, 1.0f};     // goal numbers: white
inline constexpr std::array<float, 3> kStart{0.10f, 0.75f, 0.85f};      // robot start arrow: cyan
inline constexpr std::array<float, 3> kPath{0.95f, 0.85f, 0.10f};       // driven path: yellow
inline constexpr std::array<float, 3> kPlan{0.95f, 0.35f, 0.05f};       // current plan: orange
inline constexpr std::array<float, 3> kTarget{1.0f, 0.0f, 0.9f};        // local target: magenta
inline constexpr std::array<float, 3> kVoxel{0.45f, 0.45f, 0.50f};      // occupied voxels: grey
}  // namespace palette

// A link of the robot placed in W (what the run's link-pose source reports).
struct PlacedLink {
  std::string name;                                        // URDF link name
  Eigen::Isometry3d X_WL{Eigen::Isometry3d::Identity()};   // link frame in W
};

// The moment of a run to draw on top of the scenario.
struct RunOverlay {
  std::vector<Eigen::Vector3d> path;        // trunk positions driven so far, in time order [m]
  std::vector<Eigen::Vector3d> plan;        // the current plan, sampled (z ignored: laid on the terrain) [m]
  std::optional<Eigen::Vector2d> target;    // the local target (x, y) [m]
  std::vector<Eigen::Vector3f> voxels;      // occupied voxel centres [m]
  float voxel_size{0.1f};                   // voxel edge [m]
  std::vector<PlacedLink> links;            // the robot's links (empty: drawn at the start pose)
  std::optional<Eigen::Isometry3d> trunk;   // trunk pose (chase camera)
};

// Options of the scene builder.
struct SceneOptions {
  bool robot{true};            // draw the A1 (at the start pose, standing, unless the overlay gives links)
  double ground_tile{1.0};     // edge of a ground tile: flat tiles are 2 triangles, others sampled [m]
  double terrain_cell{0.1};    // sampling step of the terrain height field inside non-flat tiles [m]
};

// Builds the scene of `scenario`. `meshes` holds one placed triangle mesh per MeshObstacle, in
// order (load_scenario_meshes of app/config/scenario_meshes.hpp; empty: mesh obstacles are not drawn). `robot` (may be
// null) gives the A1's visuals. The terrain uses terrain_height() of the scenario.
Scene build_scene(const Scenario& scenario, const std::vector<TriangleMesh>& meshes, const physics::RobotModel* robot,
                  const SceneOptions& options = {}, const RunOverlay* overlay = nullptr);

// The A1 URDF shipped in assets/a1, loaded once (thread-safe, cached).
const physics::RobotModel& a1_model();

// The A1's links standing at the scenario's start pose (legs by inverse kinematics at the nominal
// trunk height, as the simulation spawns it).
std::vector<PlacedLink> standing_links(const physics::RobotModel& model, const Scenario& scenario);

}  // namespace ptnav::app::render
