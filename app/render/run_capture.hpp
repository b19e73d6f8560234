#pragma once
// Moments of a navigation run for the off-screen renderer: a NavViewer that keeps what the run
// shows (the path driven so far, the current plan, the local target, the occupied voxels and the
// robot's links) and hands a RunOverlay to a callback at chosen sim times. Used by
// `ptnav render --run` and `ptnav run --snapshot-every`. Called from the control thread only; the
// callback runs there too (it may hand the overlay to another thread).
#include <functional>
#include <vector>

#include "app/nav/nav_viewer.hpp"
#include "app/render/scene.hpp"
#include "app/viz/rerun_nav_viewer.hpp"

namespace ptnav::app::render {

// When to capture: at `first` and then every `every` seconds of sim time (every <= 0: once).
struct CaptureTimes {
  double first{0.0};   // [s]
  double every{0.0};   // [s]
};

class RunCapture final : public NavViewer {
 public:
  // `links` (may be empty) is called at each capture for the robot's link poses.
  // `on_moment(t, overlay)` is called once per capture time reached, with the frame's sim time.
  RunCapture(CaptureTimes times, LinkPoseSource links, std::function<void(double, const RunOverlay&)> on_moment);
  void begin(const Scenario& scenario) override;
  void frame(const NavFrame& frame) override;
  void plan(double t, const HighLevelResult& result) override;
  void map(double t, const HighLevelResult& result) override;
  void event(double t, const std::string& level, const std::string& text) override;
  // Captures the last frame once more if the run ended before the (first) capture time.
  void finish() override;

  int captures() const { return captures_; }  // moments handed out so far
  double last_time() const { return last_t_; }  // sim time of the last frame [s]

 private:
  RunOverlay overlay(double t) const;
  CaptureTimes times_;
  LinkPoseSource links_;
  std::function<void(double, const RunOverlay&)> on_moment_;
  double next_{0.0};
  int captures_{0};
  double last_t_{0.0};
  double last_path_t_{-1e9};
  std::vector<Eigen::Vector3d> path_;
  std::vector<Eigen::Vector3d> plan_;
  std::vector<Eigen::Vector3f> voxels_;
  float voxel_size_{0.1f};
  NavTarget target_;
  Eigen::Isometry3d trunk_{Eigen::Isometry3d::Identity()};
};

}  // namespace ptnav::app::render
