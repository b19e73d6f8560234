# ptnav_app_render: off-screen rendering (EGL surfaceless + OpenGL 3.3 core, PNG via libpng) of a
# scene built from a Scenario, and the capture of moments of a run (a NavViewer). Uses viz, nav,
# config, physics (the A1 model, leg kinematics) and core (README.md here).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)

add_library(ptnav_app_render STATIC)
target_sources(ptnav_app_render PRIVATE
  scene.cpp
  camera.cpp
  image.cpp
  image_compare.cpp
  offscreen_renderer.cpp
  snapshot_writer.cpp
  run_capture.cpp
)
target_link_libraries(ptnav_app_render PUBLIC ptnav_app_viz ptnav_app_nav ptnav_app_config ptnav_physics ptnav_core
  fmt::fmt Threads::Threads PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG)
ptnav_warnings(ptnav_app_render)
