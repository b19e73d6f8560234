#pragma once
// What the high-level planner asks of a map. The mapping module implements it from an OctoMap
// occupancy tree plus a 2.5-D elevation/terrain-cost map; tests implement it from analytic shapes.
// Const methods are thread-safe for concurrent readers (no mutation after construction).
#include <Eigen/Core>

namespace ptnav {

// The nearest obstacle surface point s and the unit direction v from s toward free space at p,
// as used by the virtual collision force J_o of eq. (13) (EGO-Planner style {p, v} pair).
struct ObstaclePair {
  Eigen::Vector2d surface{0.0, 0.0};    // s: closest occupied surface point in W [m]
  Eigen::Vector2d direction{1.0, 0.0};  // v: unit vector, pointing from the obstacle into free space
  double distance{0.0};                 // (p - s)·v: signed distance, negative inside [m]
};

class PlanningMap {
 public:
  virtual ~PlanningMap() = default;
  // Lower and upper corner of the mapped area in W [m].
  virtual Eigen::Vector2d min_corner() const = 0;
  virtual Eigen::Vector2d max_corner() const = 0;
  // Map resolution [m].
  virtual double resolution() const = 0;
  // Radius by which in_collision inflates obstacles (robot radius + safety margin + any
  // discretisation slack) [m]; the optimiser keeps its clearance beyond it. 0 if not inflated.
  virtual double inflation_radius() const { return 0.0; }
  // True when the robot's centre at p (footprint inflated by the safety margin) collides, or p is
  // outside the bounds, or p is untraversable terrain.
  virtual bool in_collision(const Eigen::Vector2d& p) const = 0;
  // Distance from p to the nearest obstacle surface, uninflated [m] (capped at some max range).
  virtual double clearance(const Eigen::Vector2d& p) const = 0;
  // The {s, v} pair for p; false when no obstacle lies within `max_range` of p.
  virtual bool nearest_obstacle(const Eigen::Vector2d& p, double max_range, ObstaclePair* pair) const = 0;
  // Signed distance d(p) to the nearest obstacle surface (negative inside) and its gradient, for
  // the optimiser's J_o (evaluated at every sample of every cost evaluation, so it must be cheap).
  // False when no obstacle lies within `max_range` (then *distance and *gradient are not written).
  // The default takes the {s, v} pair: d = (p - s)·v, gradient v (exact for a Euclidean field).
  // Grid maps override it with an interpolated distance field computed once per map update.
  virtual bool obstacle_distance(const Eigen::Vector2d& p, double max_range, double* distance,
                                 Eigen::Vector2d* gradient) const {
    ObstaclePair pair;
    if (!nearest_obstacle(p, max_range, &pair)) return false;
    *distance = (p - pair.surface).dot(pair.direction);
    *gradient = pair.direction;
    return true;
  }
  // Terrain cost h(p) in [0, 1] (0 = flat and smooth, 1 = at the limit), and its gradient if asked.
  virtual double terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const = 0;
  // Fraction of occupied cells within a disc of radius d_s around p, in [0, 1] (m_o(d_s) of eq. (12)).
  virtual double obstacle_density(const Eigen::Vector2d& p, double d_s) const = 0;
};

// The sample-tolerant collision test of the planners' final checks: p counts as colliding only
// when it and its four neighbours `slack` away along x and y are all in collision. Planners check
// motions at <= 0.9 cells, so a point sampled between two of their checks may clip the corner of
// a blocked cell; such a point lies within 0.45 cells of a free one, which the grid map's
// inflation covers (grid_planning_map.hpp): kSampleSlackCells * resolution is the slack to use.
inline constexpr double kSampleSlackCells = 0.45;
inline bool deep_collision(const PlanningMap& map, const Eigen::Vector2d& p, double slack) {
  if (!map.in_collision(p)) return false;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(slack, 0), Eigen::Vector2d(-slack, 0), Eigen::Vector2d(0, slack),
                                   Eigen::Vector2d(0, -slack)}) {
    if (!map.in_collision(p + d)) return false;
  }
  return true;
}

// How far the free space reaches from q along the unit direction dir, in steps of `step` up to
// `limit`: the largest multiple of step not beyond limit whose points from q on are all free.
// *bounded (if given): a collision stopped it before limit. (The free interval across a path:
// the narrow-terrain rule and the optimiser's guide tube.)
inline double free_extent(const PlanningMap& map, const Eigen::Vector2d& q, const Eigen::Vector2d& dir, double limit,
                          double step, bool* bounded = nullptr) {
  double d = 0.0;
  while (d + step <= limit && !map.in_collision(q + (d + step) * dir)) d += step;
  if (bounded) *bounded = d + step <= limit;
  return d;
}

}  // namespace ptnav
