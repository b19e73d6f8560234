#pragma once
// The start-state rule of a planning cycle: where a plan requested at time t with latency L
// starts. The robot's position and velocity at t predict its position at t + L; when that point,
// and then the robot's own position, lies in the map's inflated zone (a kick, a new obstacle), the
// plan starts at rest from the nearest free point within `free_search_radius` (the PT law then
// walks the robot back out along the plan's first metres). Pure.
#include <Eigen/Core>

#include "core/planning/planning_map.hpp"

namespace ptnav {

// The nearest point to p that `map` reports free, searched on circles of radius k·resolution
// (k = 1, 2, … up to max_radius), each sampled at about one point per cell (at least 8), from the
// +x direction counter-clockwise. False (out untouched) when there is none.
[[nodiscard]] bool nearest_free(const PlanningMap& map, const Eigen::Vector2d& p, double max_radius, Eigen::Vector2d* out);

// Outcome of the start-state rule.
enum class PlanStartStatus {
  kOk,           // position and velocity are the plan's start
  kNoFreePoint,  // the robot is in the inflated zone with no free point within the radius
};

// The plan's start state.
struct PlanStart {
  PlanStartStatus status{PlanStartStatus::kOk};
  Eigen::Vector2d position{0, 0};  // start position in W [m]
  Eigen::Vector2d velocity{0, 0};  // start velocity in W [m/s]
  bool operator==(const PlanStart&) const = default;
};

// The rule: v0 = v_W clamped to speed v_max [m/s]; p0 = p_W + latency_s·v0; if p0 is in collision
// then p0 = p_W; if that is in collision too, the nearest free point within free_search_radius [m]
// and v0 = 0 (kNoFreePoint when there is none).
[[nodiscard]] PlanStart plan_start_state(const PlanningMap& map, const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W,
                                         double latency_s, double v_max, double free_search_radius = 0.6);

}  // namespace ptnav
