# ptnav_physics: the Bullet world, the A1 model (URDF via urdfdom, meshes via assimp), locomotion and
# simulated sensors. Bullet, assimp and urdfdom stay PRIVATE; headers speak Eigen and core types.
add_library(ptnav_physics)
target_sources(ptnav_physics PRIVATE
  physics_info.cpp
  sim_params.cpp
  mesh_io.cpp
  robot_model.cpp
  leg_kinematics.cpp
  trot_controller.cpp
  simulation.cpp
  walk_metrics.cpp
  heightfield_ray.cpp
)
target_link_libraries(ptnav_physics PUBLIC ptnav_core
  PRIVATE ptnav_bullet assimp::assimp urdfdom::urdfdom_model console_bridge::console_bridge)
ptnav_warnings(ptnav_physics)
