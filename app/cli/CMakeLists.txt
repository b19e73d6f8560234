# ptnav_app_cli: the command line (CLI11), one file per command, and the composition of a
# navigation run (nav_session); `ptnav` is a thin main over it. Uses every app folder (README.md here).
add_library(ptnav_app_cli)
target_sources(ptnav_app_cli PRIVATE
  version.cpp
  cli.cpp
  nav_session.cpp
  run_channel.cpp
  commands/config_command.cpp
  commands/scenario_command.cpp
  commands/walk_command.cpp
  commands/study_command.cpp
  commands/plan_command.cpp
  commands/view_command.cpp
  commands/rrd_demo_command.cpp
  commands/run_command.cpp
  commands/render_command.cpp
  commands/experiments_command.cpp
  commands/fake_a1_command.cpp
  commands/edit_command.cpp
)
target_link_libraries(ptnav_app_cli PUBLIC ptnav_app_render ptnav_app_editor ptnav_app_supervision ptnav_app_net ptnav_app_viz ptnav_app_nav ptnav_app_backends ptnav_app_rerun
  ptnav_app_config ptnav_physics ptnav_core CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json
  Threads::Threads)
ptnav_warnings(ptnav_app_cli)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS "PTNAV_VERSION=\"${PROJECT_VERSION}\"")

add_executable(ptnav main.cpp)
target_link_libraries(ptnav PRIVATE ptnav_app_cli)
ptnav_warnings(ptnav)
# The binary stays at build/<preset>/app/ptnav, where scripts and the README expect it.
set_target_properties(ptnav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
