#pragma once
// Metrics of one navigation run, accumulated tick by tick (pure: time comes in as arguments).
// The report of `ptnav run` is written from these (app/nav/run_report.hpp).
//
// Local-target arrival-time error (the paper's headline promise): a local target set at t0 with
// planned time T "arrives" at the first tick where r <= arrival_tolerance; its error is
// (t_arrive - t0) - T (positive = late). A target replaced before it arrived counts as
// `superseded`, not as a sample. The distance r at t0 + T is recorded too, for every target still
// active at t0 + T (the PT law promises r(T) = 0). Note: the PT law's r(t) = r0·exp(-c·Phi(t))
// decays super-exponentially, so with any tolerance > 0 the ideal law "arrives" early (at about
// 0.77 T for 3 cm from 1 m with the paper's gains); r(T) is the sharper measure of the promise.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace ptnav {

// Running statistics of a scalar sample stream.
struct SampleStats {
  std::int64_t count{0};                                   // samples seen
  double sum{0.0};                                         // their sum
  double sum_sq{0.0};                                      // sum of squares
  double min{std::numeric_limits<double>::infinity()};     // smallest sample
  double max{-std::numeric_limits<double>::infinity()};    // largest sample
  void add(double x);
  double mean() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
  double stddev() const;                                   // population standard deviation
  bool operator==(const SampleStats&) const = default;
};

// Tracks the arrival of successive local targets.
struct ArrivalTracker {
  double arrival_tolerance{0.10};  // r at or below this counts as arrived [m]
  // The active target, if any.
  bool active{false};
  Eigen::Vector2d target{0, 0};    // in W [m]
  double t0{0.0};                  // time the target was set [s]
  double T{0.0};                   // planned arrival time, relative to t0 [s]
  bool r_at_T_recorded{false};
  bool arrived_now{false};          // the active target has arrived (r(T) still to record)
  // Results.
  SampleStats error;               // (t_arrive - t0) - T [s], arrived targets only
  SampleStats abs_error;           // |error| [s]
  SampleStats r_at_T;              // distance to the target at t0 + T, targets still active then [m]
  // Every target not superseded first: r at t0 + T, or r at its arrival when that came earlier
  // (the navigator moves on at arrival, so r(T) itself is not observed then; r <= tolerance) [m].
  SampleStats r_at_T_all;
  std::int64_t arrived{0};         // targets reached
  std::int64_t superseded{0};      // targets replaced before they were reached
  std::int64_t retimed{0};         // of them, set again with a new T after a disturbance (LocalTargetParams::retime_deviation)
  std::int64_t targets{0};         // targets set (each counted once)
  std::int64_t reached_by_T{0};    // targets reached (r <= arrival_tolerance) by the first tick at or after t0 + T

  // A new target at time t with planned time T; an active one that has not arrived is superseded.
  // A target equal to the active one (same point, same t0) is ignored.
  void set_target(const Eigen::Vector2d& target_W, double t, double T_planned);
  // Drops the active target (e.g. the robot stopped on a fault) without counting it.
  void clear() { active = false; }
  // Feeds the robot position at time t.
  void update(const Eigen::Vector2d& p_W, double t);
};

}  // namespace ptnav
