#pragma once
// One LiDAR sweep: the one scan type from the sensor to the map. physics::Simulation produces it,
// a robot backend delivers it in BackendState::scan, the navigator merges sweeps and the maps insert
// the points (OccupancyMap::insert_point_cloud, GridPlanningMap::insert_point_cloud).
//
// Frames: W is the world frame; S the sensor frame (here the trunk's axes at the mount point).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ptnav {

// One revolution, taken at one instant.
struct LidarScan {
  double stamp{0.0};                                             // time of the sweep [s, source clock]
  Eigen::Vector3d origin_W{0.0, 0.0, 0.0};                       // sensor origin in W [m]
  Eigen::Quaterniond R_WS{Eigen::Quaterniond::Identity()};       // sensor orientation in W
  std::vector<Eigen::Vector3d> points_W;                         // returns in W [m]; rays without a hit are left out
  std::vector<float> ranges;                                     // per ray, beam-major (beam b, azimuth k at b*samples_per_rev+k),
                                                                 // +inf without a hit [m]; empty when the source gives points only
  int beams{0};                                                  // rows of `ranges`
  int samples_per_rev{0};                                        // columns of `ranges`
  std::int64_t sequence{0};                                      // numbers the sweeps of one source from 1; 0 = none yet
};

}  // namespace ptnav
