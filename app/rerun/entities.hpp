#pragma once
// Entity paths, colours and series styles of everything ptnav shows in the Rerun viewer, chosen
// once here for the whole application. The default blueprint (blueprint.hpp) shows /world in
// the 3D view, /plots in the time-series view and /log in the text-log view.
#include <string>
#include <string_view>

#include "app/rerun/components.hpp"

namespace ptnav::app::rerun {

namespace entities {
inline constexpr std::string_view kWorld = "world";                       // root of the 3D view (ViewCoordinates: Z up)
inline constexpr std::string_view kObstacles = "world/obstacles";         // scenario boxes, cylinders, meshes (static)
inline constexpr std::string_view kTerrain = "world/terrain";             // ramps, planks, rough ground (static)
inline constexpr std::string_view kGoals = "world/goals";                 // goal markers (static)
inline constexpr std::string_view kRobot = "world/robot";                 // Transform3D of the base; children move with it
inline constexpr std::string_view kRobotBody = "world/robot/body";        // body box / mesh in the base frame
inline constexpr std::string_view kRobotHeading = "world/robot/heading";  // heading arrow in the base frame
inline constexpr std::string_view kRobotLinks = "world/a1";               // the A1's links: world/a1/<link> (Transform3D in W + visuals)
inline constexpr std::string_view kRobotPath = "world/robot_path";        // the path driven so far
inline constexpr std::string_view kStart = "world/start";                 // start marker (ptnav plan)
inline constexpr std::string_view kMapOccupied = "world/map/occupied";    // occupied map cells (points)
inline constexpr std::string_view kMapTerrainCost = "world/map/terrain_cost";  // terrain cost h / traversable mask: tiles world/map/terrain_cost/<i>_<j>
inline constexpr std::string_view kPlanKinodynamic = "world/plan/kinodynamic";  // front-end search path
inline constexpr std::string_view kPlanTrajectory = "world/plan/trajectory";    // optimised trajectory
inline constexpr std::string_view kPlanLocalTarget = "world/plan/local_target"; // the PT law's current target
inline constexpr std::string_view kField = "world/field";                 // the reactive vector field (arrows)
inline constexpr std::string_view kStudy = "world/study";                 // study commands: world/study/<name>
inline constexpr std::string_view kPlots = "plots";                       // root of the time-series views
inline constexpr std::string_view kPlotR = "plots/r";                     // distance to the target r [m]
inline constexpr std::string_view kPlotDelta = "plots/delta";             // heading error δ [rad]
inline constexpr std::string_view kPlotCmd = "plots/cmd";                 // commands (one time-series view)
inline constexpr std::string_view kPlotCmdVx = "plots/cmd/vx";            // commanded forward speed [m/s]
inline constexpr std::string_view kPlotCmdVy = "plots/cmd/vy";            // commanded lateral speed [m/s]
inline constexpr std::string_view kPlotCmdWz = "plots/cmd/wz";            // commanded yaw rate [rad/s]
inline constexpr std::string_view kPlotSpeed = "plots/speed";             // robot speed |v_xy| [m/s] (shown in the commands view)
inline constexpr std::string_view kPlotVelVx = "plots/cmd/vx_achieved";  // achieved forward speed (body frame) [m/s]
inline constexpr std::string_view kPlotVelVy = "plots/cmd/vy_achieved";  // achieved lateral speed (body frame) [m/s]
inline constexpr std::string_view kPlotVelWz = "plots/cmd/wz_achieved";  // achieved yaw rate [rad/s]
inline constexpr std::string_view kPlotRoll = "plots/attitude/roll";      // trunk roll [rad] (no view in the default blueprint)
inline constexpr std::string_view kPlotPitch = "plots/attitude/pitch";    // trunk pitch [rad]
inline constexpr std::string_view kLog = "log";                           // text log (TextLog)
inline constexpr std::string_view kAbout = "about";                       // what this recording is (TextDocument)
inline constexpr std::string_view kProperties = "__properties";           // RecordingInfo (recording name)

// world/study/<name>, plots/<group>/<name>: paths made of a fixed root and a variable part.
inline std::string child(std::string_view root, std::string_view name) {
  return std::string(root) + "/" + std::string(name);
}
}  // namespace entities

namespace colors {
inline constexpr Color kObstacle{214, 96, 42, 255};      // burnt orange
inline constexpr Color kTerrain{139, 119, 101, 255};     // earth
inline constexpr Color kGoal{46, 204, 113, 255};         // green
inline constexpr Color kRobot{52, 120, 246, 255};        // blue
inline constexpr Color kRobotPath{120, 160, 255, 255};   // light blue
inline constexpr Color kMapOccupied{160, 160, 160, 255}; // grey
inline constexpr Color kKinodynamic{241, 196, 15, 255};  // yellow
inline constexpr Color kTrajectory{231, 76, 60, 255};    // red
inline constexpr Color kLocalTarget{255, 0, 255, 255};   // magenta
inline constexpr Color kField{26, 188, 156, 255};        // teal
inline constexpr Color kStart{52, 152, 219, 255};       // start marker: sky blue
inline constexpr Color kRoll{192, 57, 43, 255};          // roll: dark red
inline constexpr Color kPitch{41, 128, 185, 255};        // pitch: dark blue
inline constexpr Color kR{231, 76, 60, 255};             // r: red
inline constexpr Color kDelta{52, 152, 219, 255};        // δ: blue
inline constexpr Color kCmdVx{46, 204, 113, 255};        // vx: green
inline constexpr Color kCmdVy{155, 89, 182, 255};        // vy: purple
inline constexpr Color kCmdWz{243, 156, 18, 255};        // wz: orange
// A palette for several comparable series or trajectories (e.g. study cases), index modulo 8.
inline constexpr Color kPalette[8] = {{230, 25, 75, 255},  {60, 180, 75, 255},  {0, 130, 200, 255},
                                      {245, 130, 48, 255}, {145, 30, 180, 255}, {70, 240, 240, 255},
                                      {240, 50, 230, 255}, {210, 245, 60, 255}};
}  // namespace colors

}  // namespace ptnav::app::rerun
