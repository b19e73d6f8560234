#pragma once
// The PlanningMap the planners use, built over an ElevationMap (2-D grid at the map resolution).
//
// Height-aware collision ("obstacles count only inside the body's height band"): the robot centre
// may stand on cell c when c is traversable (slope and step pass) and no known cell c' within the
// inflation radius R of c has a surface higher than ground(c) + step_critical. On a plank this
// means: the centre cell's 8-neighbours must all be on the plank top (within step_critical), so a
// plank must be >= 3 cells (0.3 m at 0.1 m) wide in the map and the centre is then kept to its
// middle cells (|y| <= 0.1 m on the 0.35 m plank: 4 cells, the two outer ones edges); R does not
// apply to the drops at its sides (nothing there rises above the robot). The A1's feet (±0.13 m)
// need |y| <= 0.045 m, finer than the grid: app/nav/planner_adapter.cpp centres the local target. So 0.15 m rubble
// blocks a robot on the floor beside it (0.15 > 0 + 0.12) but not one on a 0.3 m plank above it,
// and things above body_height were dropped as overhangs when the surface was built.
// R = robot_radius + safety_margin + res·√2 + 0.45·res: obstacles are rasterised conservatively
// (every cell their footprint overlaps) and a query point may sit anywhere in its cell, so res·√2
// guarantees a true clearance >= robot_radius + safety_margin for every point reported free; the
// 0.45·res more covers the points between two free checks spaced <= 0.9·res (how every planner
// here checks motions), so whole checked motions keep that clearance.
//
// Unknown cells (live maps, see elevation_map.hpp): their ground is taken as the highest known
// walkable (traversable) cell within R, or the prior 0 when there is none, so an unseen cell
// between two LiDAR rings on a plank is not "below" the plank top beside it; only known cells can
// block (their surface is compared), and unknown cells are never in O.
//
// Obstacle cells O (for m_o(d_s), clearance and the {s, v} pairs of J_o): cells whose surface rises
// more than step_critical above their own ground (obstacles) or that are untraversable (terrain
// steps such as the edges of a plank). Distances come from an exact Euclidean distance transform
// (Felzenszwalb–Huttenlocher) of O and of its complement; m_o uses a summed-area table.
// obstacle_distance (the optimiser's J_o, called for every sample of every cost evaluation) reads
// a signed distance field sampled at the cell centres from those transforms and interpolates it
// bilinearly (value and exact gradient of the interpolant), the ESDF lookup of Fast-Planner /
// GCOPTER's trilinear interpolation in 2-D: ~10 ns instead of a 3 x 3 site search. A Euclidean
// distance is 1-Lipschitz and concave across the ridges between obstacles, so the interpolant errs
// low there (conservative) and by <= res^2 / (8 d) beside a convex surface at distance d.
//
// Const methods are thread-safe (no mutation after build/update).
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mapping/elevation_map.hpp"
#include "core/planning/planning_map.hpp"

namespace ptnav {

class GridPlanningMap final : public PlanningMap {
 public:
  // Takes the elevation map (layers already computed) and builds every derived layer.
  explicit GridPlanningMap(ElevationMap elevation);

  // Exact map of a scenario: elevation from its geometry (meshes already loaded, in W).
  static GridPlanningMap from_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes,
                                       const MappingParams& params);

  // Live update: one LiDAR scan (points in W). Incremental (a dirty-region update, as the local
  // ESDFs of Fast-Planner / EGO-Planner): the elevation layers only in the tiles holding cells the
  // scan changed, the collision grid around those, the distance transforms only in the columns
  // where an obstacle cell O appeared or vanished and the rows whose column result changed. The
  // result equals a rebuild() from the same elevation map (tests/core/mapping); a scan that
  // changes nothing costs only the fusion of its points.
  void insert_point_cloud(const std::vector<Eigen::Vector3d>& points);
  // Recomputes the elevation map's terrain layers, the collision grid and every distance layer
  // over the whole map (the reference for the incremental update; what every sweep cost before).
  void rebuild();

  // PlanningMap
  Eigen::Vector2d min_corner() const override { return elevation_.origin(); }
  Eigen::Vector2d max_corner() const override { return elevation_.max_corner(); }
  double resolution() const override { return elevation_.resolution(); }
  bool in_collision(const Eigen::Vector2d& p) const override;
  double clearance(const Eigen::Vector2d& p) const override;
  bool nearest_obstacle(const Eigen::Vector2d& p, double max_range, ObstaclePair* pair) const override;
  bool obstacle_distance(const Eigen::Vector2d& p, double max_range, double* distance,
                         Eigen::Vector2d* gradient) const override;
  double terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const override;
  double obstacle_density(const Eigen::Vector2d& p, double d_s) const override;

  const ElevationMap& elevation() const { return elevation_; }
  // Inflation radius R of the collision grid (see above) [m].
  double inflation_radius() const override { return inflation_; }
  bool blocked(int i, int j) const { return blocked_[static_cast<std::size_t>(elevation_.index(i, j))] != 0; }
  bool obstacle(int i, int j) const { return obstacle_[static_cast<std::size_t>(elevation_.index(i, j))] != 0; }
  bool inside(const Eigen::Vector2d& p) const;
  // A possible drop hidden from the sensor (live maps): cell (i, j) is unknown, an 8-neighbour is
  // known and stands more than step_critical above the lowest known ground within the inflation
  // radius. A LiDAR above a raised strip (a plank, a ramp) cannot see the floor right beside it:
  // the strip's own edge shadows it (occlusion labelling of potential negative obstacles, Heckman
  // et al., IROS 2007). Only meaningful near the sensor, where visible cells have all been hit;
  // the caller decides where to apply it (far away, unknown cells between the beams' rings are normal).
  bool shadow_edge(int i, int j) const;

 private:
  // The exact Euclidean transform of O (value true) or its complement, kept between updates.
  struct DistanceTransform {
    std::vector<double> g;        // column pass: squared distance [cells^2] to the nearest site in the column
    std::vector<int> argj;        // column pass: row of that site
    std::vector<int> nearest;     // index of the nearest site cell (-1: none)
  };
  struct Scratch {                // buffers of the 1-D transform (max(nx, ny) long)
    std::vector<double> f, d, z;
    std::vector<int> arg, v;
  };
  // Collision grid and O in `region`; appends the cells whose O flag changed to `flipped` (if given).
  void update_collision(const CellBox& region, std::vector<int>* flipped);
  void column_pass(bool value, int i, DistanceTransform* t, std::vector<std::uint8_t>* rows_changed);
  void row_pass(int j, DistanceTransform* t);
  void sdf_row(int j);
  void update_summaries();                           // summed-area table and any_terrain_cost_
  void rebuild_distances();
  void update_distances(const std::vector<int>& flipped);
  // Cell column / row of a coordinate, as ElevationMap::cell_of but inline (the hot queries).
  int column(double x) const { return static_cast<int>(std::floor((x - origin_.x()) * inv_res_)); }
  int row(double y) const { return static_cast<int>(std::floor((y - origin_.y()) * inv_res_)); }

  ElevationMap elevation_;
  Eigen::Vector2d origin_;   // elevation_.origin() [m]
  Eigen::Vector2d hi_;       // elevation_.max_corner() [m]
  double inv_res_;           // 1 / resolution [1/m]
  int nx_, ny_;              // grid size (fixed at construction)
  double inflation_;
  std::vector<Eigen::Vector2i> disc_;           // cell offsets within the inflation radius
  int disc_r_{0};                                // disc radius [cells]
  std::vector<int> disc_span_;                   // half-width of the disc's row at offset dj, index dj + disc_r_ (-1: none)
  static constexpr int kCollisionTile = 8;       // tile of the collision update's cover [cells]
  std::vector<double> span_surface_;             // update_collision scratch: row-span maxima of the known surface
  std::vector<double> span_ground_;              // ... and of the known walkable ground, per half-width
  std::vector<std::uint8_t> blocked_;            // robot centre may not be here
  std::vector<std::uint8_t> obstacle_;           // O
  DistanceTransform to_obstacle_;                // nearest O cell
  DistanceTransform to_free_;                    // nearest non-O cell
  Scratch scratch_;                              // (updates only; const queries never touch it)
  std::vector<std::int32_t> sat_;                // summed-area table of O, (nx+1) x (ny+1)
  std::vector<float> sdf_;                       // signed distance to O at the cell centres [m]
  bool any_terrain_cost_{false};                 // some cell has terrain cost > 0
};

}  // namespace ptnav
