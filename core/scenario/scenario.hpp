#pragma once
// The scenario model: the one description of a world that the simulation, the mapping, the
// planners, the viewer and the editor all read. Plain values; parsing lives in app/ (CONTRIBUTING.md H2).
//
// Frames: W is the world frame, x forward, y left, z up; yaw is counter-clockwise positive about +z
// (radians). All lengths in metres, times in seconds, forces in N, impulses in N·s.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace ptnav {

// Axis-aligned planning area in W, metres.
struct Bounds {
  Eigen::Vector2d min{-10.0, -10.0};  // lower corner (x, y) [m]
  Eigen::Vector2d max{10.0, 10.0};    // upper corner (x, y) [m]
  bool operator==(const Bounds&) const = default;
};

// Initial robot pose.
struct RobotStart {
  Eigen::Vector3d start{0.0, 0.0, 0.0};  // x [m], y [m], yaw [rad] in W
  bool operator==(const RobotStart&) const = default;
};

// A goal position, visited in order; the yaw is optional.
struct Goal {
  Eigen::Vector2d position{0.0, 0.0};  // x, y in W [m]
  std::optional<double> yaw;           // desired heading at arrival [rad], if given
  bool operator==(const Goal&) const = default;
};

// A box resting anywhere; `center` is its centre, `size` its full extents along its own axes.
struct BoxObstacle {
  Eigen::Vector3d center{0.0, 0.0, 0.5};  // centre in W [m]
  Eigen::Vector3d size{1.0, 1.0, 1.0};    // full extents (x, y, z) in the box frame [m]
  double yaw{0.0};                        // rotation about +z [rad]
  bool operator==(const BoxObstacle&) const = default;
};

// A vertical cylinder standing on z = 0.
struct CylinderObstacle {
  Eigen::Vector2d center{0.0, 0.0};  // axis position (x, y) in W [m]
  double radius{0.3};                // [m]
  double height{1.5};                // from z = 0 [m]
  bool operator==(const CylinderObstacle&) const = default;
};

// A triangle mesh from a file (OBJ, STL, glTF/GLB), loaded by app/physics, never by core.
struct MeshObstacle {
  std::string file;                         // path as written in the scenario (relative to the repo root or the scenario file)
  Eigen::Vector3d position{0.0, 0.0, 0.0};  // mesh origin in W [m]
  double yaw{0.0};                          // rotation about +z [rad]
  double scale{1.0};                        // uniform scale factor
  bool operator==(const MeshObstacle&) const = default;
};

using Obstacle = std::variant<BoxObstacle, CylinderObstacle, MeshObstacle>;

// A ramp of the given width whose surface rises linearly from 0 at `start` to `height` at `end`.
struct Ramp {
  Eigen::Vector2d start{0.0, 0.0};  // low end centre (x, y) [m]
  Eigen::Vector2d end{1.0, 0.0};    // high end centre (x, y) [m]
  double width{1.0};                // across the ramp [m]
  double height{0.3};               // rise at `end` [m]
  bool operator==(const Ramp&) const = default;
};

// A raised flat walkway (solid below) from `start` to `end`, its top at `height`.
struct Plank {
  Eigen::Vector2d start{0.0, 0.0};  // one end centre (x, y) [m]
  Eigen::Vector2d end{3.0, 0.0};    // other end centre (x, y) [m]
  double width{0.35};               // [m]
  double height{0.3};               // top surface above z = 0 [m]
  bool operator==(const Plank&) const = default;
};

// Rough ground in a rectangle: a seeded smooth random surface of the given amplitude.
struct Rough {
  Eigen::Vector2d min{0.0, 0.0};  // lower corner [m]
  Eigen::Vector2d max{1.0, 1.0};  // upper corner [m]
  double amplitude{0.04};         // peak height deviation [m]
  double wavelength{0.5};         // dominant wavelength [m]
  std::uint64_t seed{1};          // makes the surface reproducible
  bool operator==(const Rough&) const = default;
};

using TerrainFeature = std::variant<Ramp, Plank, Rough>;

// An impulse on the trunk at one instant.
struct Kick {
  double time{0.0};                        // [s] since the start of the run
  Eigen::Vector3d impulse{0.0, 0.0, 0.0};  // in W [N·s]
  bool operator==(const Kick&) const = default;
};

// A constant force on the trunk over an interval.
struct Drag {
  double start{0.0};                     // [s]
  double end{0.0};                       // [s], > start
  Eigen::Vector3d force{0.0, 0.0, 0.0};  // in W [N]
  bool operator==(const Drag&) const = default;
};

using Disturbance = std::variant<Kick, Drag>;

// One world: geometry, terrain, the robot's start, its goals and the disturbances.
struct Scenario {
  std::string name;                          // required, non-empty
  std::string description;                   // optional free text
  Bounds bounds;                             // planning area
  RobotStart robot;                          // initial pose
  std::vector<Goal> goals;                   // visited in order
  std::vector<Obstacle> obstacles;           // static obstacles
  std::vector<TerrainFeature> terrain;       // ground shape (flat z = 0 elsewhere)
  std::vector<Disturbance> disturbances;     // pushes on the trunk
  bool operator==(const Scenario&) const = default;
};

// Height of the ground surface (terrain features only, not obstacles) at (x, y) [m].
// Ramps and planks combine by maximum; rough patches add their seeded surface.
double terrain_height(const Scenario& scenario, double x, double y);

// The seeded rough-surface height of one patch at (x, y), zero outside it [m].
double rough_height(const Rough& rough, double x, double y);

// Checks the invariants a loader cannot express by type (positive sizes, finite numbers, goals
// inside the bounds, end > start for drags …) and the sane range of every physical quantity,
// generous for a robot the size of an A1 yet tight enough that no value makes a map allocation, a
// simulation step or a plan unbounded (a rough amplitude of 1e30 m is refused):
//   positions and corners |x|, |y|, |z| <= 1e4 m; each side of the bounds <= 200 m (maps cover it);
//   yaws (start, goals, obstacles) in [-2 pi, 2 pi] rad; box sides, cylinder heights, ramp and
//   plank widths, rough wavelengths in (0, 100] m, cylinder radii in (0, 50] m; mesh scale in
//   (0, 1000]; ramp heights in [0, 10] m, plank heights in (0, 10] m; rough amplitude in [0, 2] m;
//   disturbance times in [0, 1e5] s; kick impulses <= 500 N*s; drag forces <= 5000 N. Returns an empty string when valid, else the
// first problem as "field: reason" (e.g. "obstacles[2].box.size: must be positive").
// Also: obstacles and terrain items must lie inside the bounds (their reference point: a box's
// or cylinder's centre, a mesh's origin, a ramp's or plank's ends, a rough patch's corners), and
// no goal may lie inside the footprint of an obstacle that reaches below kGoalClearHeight.
std::string validate(const Scenario& scenario);

}  // namespace ptnav
