#pragma once
// NavViewer over the Rerun recording API (app/rerun/): what `ptnav run` shows in the viewer.
//   world/obstacles, world/terrain, world/goals   the scenario (static)
//   world/robot (+ /body, /heading, /links/*)     the trunk pose every frame, the legs when the
//                                                 backend reports link poses
//   world/robot_path/<k>                          the path driven so far, in pieces of 64 points (32 s)
//   world/map/occupied                            occupied voxels of the sensed map
//   world/map/terrain_cost/<tile>                 the elevation map's terrain cost h and traversable
//                                                 mask (app/viz/terrain_layer.hpp), at most 1 Hz, changed tiles only
//   world/plan/kinodynamic, world/plan/trajectory the A* path; the optimised trajectory coloured by speed
//   world/plan/local_target                       the PT law's target, labelled with its T
//   world/field                                   the PT vector field on a grid around the robot
//   plots/r, plots/delta, plots/cmd/*, plots/speed the time series
//   log                                           replans, goal events and faults
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/nav/nav_viewer.hpp"
#include "app/rerun/recording.hpp"
#include "app/viz/terrain_layer.hpp"
#include "physics/simulation.hpp"

namespace ptnav::app {

// Supplies the robot's link poses (LinkPose: app/backends/backend.hpp) for the viewer, e.g. from a
// backend's ArticulatedRobot capability; may be empty.
using LinkPoseSource = std::function<std::vector<LinkPose>()>;

// The link poses of a backend that offers them (RobotBackend::articulated()); an empty source
// otherwise (the viewer then draws the trunk box). The backend must outlive the source.
LinkPoseSource link_pose_source(const RobotBackend* backend);

// Logs the link poses as Transform3D at world/a1/<link> (at the stream's current time).
void log_link_poses(rerun::RecordingStream* rec, const std::vector<LinkPose>& links);

// Logs the scenario statically: the Z-up world, obstacles (boxes, cylinders, meshes), the terrain
// as a height field over the bounds, and the goals. Shared by `ptnav run`, `walk` and `plan`.
// Mesh files resolve as everywhere else (app/config/asset_paths.hpp), next to `scenario_file`
// first ("" for none); a mesh that cannot be loaded is left out of the drawing.
// `items` false: obstacles and goals are left out (the editor draws them, by id, during `run --edit`).
void log_scenario_world(rerun::RecordingStream* rec, const Scenario& scenario, const std::string& scenario_file = "",
                        bool items = true);
// Logs the kinodynamic (front-end) path at world/plan/kinodynamic (nothing if < 2 points).
void log_kinodynamic_path(rerun::RecordingStream* rec, const std::vector<Eigen::Vector2d>& path);
// Logs the trajectory at world/plan/trajectory in short segments coloured by speed (blue slow →
// red at v_max [m/s]); nothing if empty.
void log_trajectory(rerun::RecordingStream* rec, const Trajectory& trajectory, double v_max);

// Logs the robot's link visuals (boxes, cylinders, spheres, meshes of the URDF) statically at
// world/a1/<link>, in each link's frame; the per-frame link poses then animate them.
void log_robot_visuals(rerun::RecordingStream* rec, const physics::RobotModel& model);

class RerunNavViewer final : public NavViewer {
 public:
  // `rec` must outlive the viewer. `links` (optional) is called once per frame.
  RerunNavViewer(rerun::RecordingStream* rec, LinkPoseSource links = {});
  // The robot is drawn from its links (log_robot_visuals) instead of the trunk box.
  void set_articulated(bool articulated) { articulated_ = articulated; }
  // The file the scenario came from, so that its mesh files resolve next to it ("" for none).
  void set_scenario_file(std::string scenario_file) { scenario_file_ = std::move(scenario_file); }
  // Obstacles and goals are drawn by someone else (the editor's ScenarioViewer, which follows edits).
  void set_items_drawn(bool drawn) { items_drawn_ = drawn; }
  void begin(const Scenario& scenario) override;
  void frame(const NavFrame& frame) override;
  void plan(double t, const HighLevelResult& result) override;
  void map(double t, const HighLevelResult& result) override;
  void event(double t, const std::string& level, const std::string& text) override;
  void finish() override;

 private:
  void set_time(double t, std::int64_t step);
  rerun::RecordingStream* rec_;
  bool items_drawn_{true};
  LinkPoseSource links_;
  static constexpr std::size_t kPathPiecePoints = 64;  // points per piece of world/robot_path/<k>
  std::vector<rerun::Vec3f> path_;     // the current piece of the robot path (<= kPathPiecePoints)
  int path_piece_{0};                  // its index k
  double last_path_log_t_{-1e9};
  std::int64_t step_{0};
  double v_max_{0.5};                  // colour scale of the trajectory [m/s]
  bool articulated_{false};
  std::string scenario_file_;          // mesh files resolve next to it first
  static constexpr double kTerrainPeriod = 1.0;  // terrain cost layer at most this often [s of sim time]
  TerrainCostLayer terrain_;
  double last_terrain_t_{-1e9};
};

}  // namespace ptnav::app
