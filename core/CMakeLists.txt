# ptnav_core: pure algorithms (control, planning, mapping, scenario model).
# Links only Eigen, OMPL and OctoMap; no file or socket I/O, threads, wall clock or global RNG.
add_library(ptnav_core)
target_sources(ptnav_core PRIVATE
  scenario/scenario.cpp
  scenario/disc_maps.cpp
  planning/trajectory.cpp
  control/polar_model.cpp
  control/reactive_laws.cpp
  control/reactive_controller.cpp
  control/closed_loop_sim.cpp
  control/ptc_study.cpp
  control/heading_hold.cpp
  control/lag_compensation.cpp
  planning/minco.cpp
  planning/lbfgs.cpp
  planning/trajectory_optimizer.cpp
  mapping/occupancy_map.cpp
  mapping/elevation_map.cpp
  mapping/grid_planning_map.cpp
  mapping/terrain_snapshot.cpp
  planning/obvp.cpp
  planning/kinodynamic_astar.cpp
  planning/ompl_planners.cpp
  planning/local_target.cpp
  planning/planner.cpp
  planning/nearest_reachable.cpp
  navigation/run_metrics.cpp
  navigation/clearance.cpp
  navigation/narrow_terrain.cpp
  navigation/line_up_aim.cpp
  navigation/target_rule.cpp
  navigation/start_state.cpp
  navigation/replan_policy.cpp
)
target_include_directories(ptnav_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ptnav_core PUBLIC Eigen3::Eigen ptnav_octomap ptnav_ompl)
ptnav_warnings(ptnav_core)
