# ptnav_app_backends: the robot backends behind backend.hpp. Each backend is a subfolder with its
# own CMakeLists.txt adding its sources here; a new one (e.g. a1/, the live Unitree A1) is a folder
# and one add_subdirectory() line. Uses config only (README.md here).
add_library(ptnav_app_backends)
target_sources(ptnav_app_backends PRIVATE backend.cpp)
target_link_libraries(ptnav_app_backends PUBLIC ptnav_app_config ptnav_physics ptnav_core spdlog::spdlog fmt::fmt
  nlohmann_json::nlohmann_json Threads::Threads)
target_sources(ptnav_app_backends PRIVATE operator_gate.cpp)
ptnav_warnings(ptnav_app_backends)

add_subdirectory(kinematic)
add_subdirectory(sim)
add_subdirectory(a1)
