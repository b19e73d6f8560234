# ptnav_app_config: the application config (AppConfig, YAML), scenario files, scenario meshes and
# the one asset-path resolver. Uses core and physics only (README.md here).
add_library(ptnav_app_config)
target_sources(ptnav_app_config PRIVATE
  asset_paths.cpp
  yaml_io.cpp
  scenario_io.cpp
  app_config.cpp
  scenario_meshes.cpp
)
target_link_libraries(ptnav_app_config PUBLIC ptnav_physics ptnav_core yaml-cpp fmt::fmt)
ptnav_warnings(ptnav_app_config)
# The source tree is known to this one file (asset_paths.hpp): no other object file changes with
# the checkout's location, so ccache shares them across checkouts.
set_source_files_properties(asset_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "PTNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
