# ptnav_app_render: off-screen rendering (EGL surfaceless + OpenGL 3.3 core, PNG via libpng) of a
# scene built from a Scenario. Depends on physics (the A1 model, leg kinematics) and core only, so
# tests and the benchmark can link it without the rest of the app.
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
)
target_include_directories(ptnav_app_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ptnav_app_render PUBLIC ptnav_physics ptnav_core fmt::fmt Threads::Threads
  PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG)
target_compile_definitions(ptnav_app_render PRIVATE PTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(ptnav_app_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
ptnav_warnings(ptnav_app_render)

# The run capture (a NavViewer of app/nav) is compiled into ptnav_app itself; so is the command
# (app/cli/commands/render_command.cpp).
target_sources(ptnav_app PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/run_capture.cpp
)
target_link_libraries(ptnav_app PUBLIC ptnav_app_render)
