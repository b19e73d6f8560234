#include "app/render/run_capture.hpp"

#include <utility>

namespace ptnav::app::render {

namespace {
constexpr double kPathPeriod = 0.1;  // a path point this often [s of sim time]
}

RunCapture::RunCapture(CaptureTimes times, LinkPoseSource links, std::function<void(double, const RunOverlay&)> on_moment)
    : times_(times), links_(std::move(links)), on_moment_(std::move(on_moment)), next_(times.first) {}

void RunCapture::begin(const Scenario& /*scenario*/) {}

RunOverlay RunCapture::overlay(double t) const {
  RunOverlay o;
  o.path = path_;
  o.plan = plan_;
  if (target_.valid) o.target = target_.target_W;
  o.voxels = voxels_;
  o.voxel_size = voxel_size_;
  o.trunk = trunk_;
  if (links_) {
    for (const LinkPose& l : links_()) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translate(l.p_W);
      X.rotate(l.R_W);
      o.links.push_back({l.name, X});
    }
  }
  (void)t;
  return o;
}

void RunCapture::frame(const NavFrame& f) {
  const BackendState& s = *f.state;
  last_t_ = f.t;
  trunk_ = Eigen::Isometry3d::Identity();
  trunk_.translate(s.p_WB);
  trunk_.rotate(s.R_WB);
  if (f.t - last_path_t_ >= kPathPeriod) {
    path_.push_back(s.p_WB);
    last_path_t_ = f.t;
  }
  target_ = f.target;
  // every capture time reached by this frame (several only if the period is below the tick)
  while (next_ >= 0.0 && f.t + 1e-9 >= next_) {
    path_.push_back(s.p_WB);  // up to the robot
    on_moment_(f.t, overlay(f.t));
    path_.pop_back();
    ++captures_;
    next_ = times_.every > 0 ? next_ + times_.every : -1.0;
  }
}

void RunCapture::plan(double /*t*/, const HighLevelResult& r) {
  if (r.event != PlanEvent::kNewPlan || r.trajectory.empty()) return;
  plan_.clear();
  for (double t = 0.0;; t += 0.1) {
    const double tt = std::min(t, r.trajectory.duration());
    const Eigen::Vector2d p = r.trajectory.position(tt);
    plan_.emplace_back(p.x(), p.y(), 0.0);
    if (tt >= r.trajectory.duration()) break;
  }
}

void RunCapture::map(double /*t*/, const HighLevelResult& r) {
  if (r.occupied.empty()) return;
  voxels_ = r.occupied;
  voxel_size_ = r.voxel_size;
}

void RunCapture::event(double /*t*/, const std::string& /*level*/, const std::string& /*text*/) {}

void RunCapture::finish() {
  if (captures_ == 0) {
    on_moment_(last_t_, overlay(last_t_));
    ++captures_;
  }
}

}  // namespace ptnav::app::render
