#pragma once
// Simple stand-ins for the planner and the reactive law, shared by the navigator tests
// (navigator_test.cpp, nav_step_test.cpp) and the loop benchmark (tests/bench/nav_loop_bench.cpp):
// the loop's own duties are tested with parts whose behaviour is obvious; the real planner and
// PT law are exercised in nav_session_test.cpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <thread>

#include "app/nav/navigator.hpp"

namespace ptnav::app::testing_parts {

// A straight line to the goal at 0.5 m/s; the local target is the trajectory point 2 s ahead.
// Optionally slow (wall-time jitter) and failing (every cycle whose job is at or after
// `fail_after_t`, fatally if `fatal`).
class LinePlanner final : public HighLevelPlanner {
 public:
  double fail_after_t{1e9};
  bool fatal{false};
  int max_sleep_ms{0};
  int cycles{0};
  std::mt19937 rng{1};
  HighLevelResult cycle(const HighLevelJob& job, bool) override {
    ++cycles;
    if (max_sleep_ms > 0)  // wall-time jitter that must not change a --fast run
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, max_sleep_ms)(rng)));
    HighLevelResult r;
    if (job.t >= fail_after_t) {
      r.event = PlanEvent::kFailed;
      r.reason = "injected failure";
      r.fatal = fatal;
      return r;
    }
    if (!job.goal_changed && !job.current.empty()) return r;  // keep
    const Eigen::Vector2d d = job.goal_W - job.p_W;
    const double T = std::max(0.1, d.norm() / 0.5);
    r.event = PlanEvent::kNewPlan;
    r.trajectory.pieces.push_back(constant_acceleration_piece(job.p_W, d / T, Eigen::Vector2d::Zero(), T));
    r.trajectory.start_time = job.plan_start_t;
    r.reason = "new goal";
    return r;
  }
  double true_clearance(const Eigen::Vector2d&) const override { return 10.0; }
  NavTarget local_target(const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                         bool new_plan) const override {
    const bool reached = cur.valid && ((cur.target_W - pose.head<2>()).norm() < 0.1 || t >= cur.t0 + cur.T);
    if (cur.valid && !new_plan && !reached) return cur;
    const double tau = std::min(tr.duration(), std::max(0.0, t - tr.start_time) + 2.0);
    NavTarget lt;
    lt.valid = true;
    lt.target_W = tr.position(tau);
    lt.T = 2.0;
    lt.t0 = t;
    return lt;
  }
  std::string name() const override { return "line"; }
};

// Proportional drive to the target in the body frame (stands in for the PT law); NaN from `nan_at` on.
class PController final : public LocalController {
 public:
  double nan_at{1e9};
  NavTarget target;
  void set_target(const NavTarget& t) override { target = t; }
  VelocityCommand step(const Eigen::Vector3d& pose, double t, ControlDiag* diag) override {
    if (t >= nan_at) return VelocityCommand{std::nan(""), 0.0, 0.0};
    const Eigen::Vector2d d = target.target_W - pose.head<2>();
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    diag->r = d.norm();
    const double k = 1.0 / std::max(0.1, target.T - (t - target.t0));
    return VelocityCommand{k * (c * d.x() + s * d.y()), k * (-s * d.x() + c * d.y()), 0.0};
  }
  Eigen::Vector2d field(const Eigen::Vector3d& pose, double) const override { return target.target_W - pose.head<2>(); }
  std::string name() const override { return "p"; }
};

}  // namespace ptnav::app::testing_parts
