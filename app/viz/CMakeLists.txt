# ptnav_app_viz: what each command shows in the viewer (the navigation viewer, the terrain cost
# layer, the study figures). Uses nav, backends, rerun and config (README.md here).
add_library(ptnav_app_viz)
target_sources(ptnav_app_viz PRIVATE
  rerun_nav_viewer.cpp
  terrain_layer.cpp
  study_output.cpp
  study_rerun.cpp
)
target_link_libraries(ptnav_app_viz PUBLIC ptnav_app_nav ptnav_app_rerun ptnav_app_config ptnav_physics ptnav_core
  spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
ptnav_warnings(ptnav_app_viz)
