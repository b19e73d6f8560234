# ptnav_app_nav: the navigator loop, its ports, the planner and controller adapters over core, and
# the run report. Uses backends and config (README.md here).
add_library(ptnav_app_nav)
target_sources(ptnav_app_nav PRIVATE
  navigator.cpp
  nav_step.cpp
  live_world.cpp
  run_report.cpp
  control_adapter.cpp
  planner_adapter.cpp
)
target_link_libraries(ptnav_app_nav PUBLIC ptnav_app_backends ptnav_app_config ptnav_core spdlog::spdlog fmt::fmt
  nlohmann_json::nlohmann_json Threads::Threads)
ptnav_warnings(ptnav_app_nav)
