# ptnav_app: everything that touches the outside world (CLI, YAML, .rrd, web server, backends,
# renderer), as a library tests can link; `ptnav` is a thin main over it.
add_library(ptnav_app)
target_sources(ptnav_app PRIVATE
  version.cpp
  yaml_io.cpp
  scenario_io.cpp
  app_config.cpp
  cli.cpp
  commands/config_command.cpp
  commands/scenario_command.cpp
  navigator.cpp
  run_report.cpp
  kinematic_backend.cpp
  control_adapter.cpp
  planner_adapter.cpp
  nav_session.cpp
  commands/run_command.cpp
)
target_link_libraries(ptnav_app PUBLIC ptnav_physics ptnav_core yaml-cpp spdlog::spdlog fmt::fmt
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
ptnav_warnings(ptnav_app)
target_compile_definitions(ptnav_app PUBLIC PTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PTNAV_VERSION="${PROJECT_VERSION}")

add_executable(ptnav main.cpp)
target_link_libraries(ptnav PRIVATE ptnav_app)
ptnav_warnings(ptnav)
