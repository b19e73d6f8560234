#pragma once
// Tunables of the planning maps (core/mapping). Units SI; sources cited per field.
namespace ptnav {

struct MappingParams {
  double resolution{0.1};          // cell / voxel edge [m] (Fast-Planner and EGO-Planner use 0.1)
  double robot_radius{0.3};        // A1 footprint: circumscribed radius of the 0.5 x 0.3 m body+legs [m]
  double safety_margin{0.1};       // extra clearance the planner must keep, d_c [m]
  // Terrain layers, ANYbotics traversability_estimation style.
  double slope_critical{0.785398};  // slope at which the slope score reaches 0: pi/4 rad (code default)
  double step_critical{0.12};       // step at which the step score reaches 0 (yaml: 0.12 m); also the
                                    // height above the local ground from which something is an obstacle [m]
  double roughness_critical{0.05};  // plane-fit residual std at which the roughness score reaches 0 (yaml) [m]
  double footprint_radius{0.3};     // disc over which traversability is averaged into h(x) [m]
  double body_height{0.45};         // obstacles whose bottom is higher than this above the ground are
                                    // overhangs the A1 walks under (trunk top ~0.4 m when standing) [m]
  double sensor_max_range{10.0};    // LiDAR ray length used for ray insertion [m]
  bool operator==(const MappingParams&) const = default;
};

}  // namespace ptnav
