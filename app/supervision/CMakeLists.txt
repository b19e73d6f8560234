# ptnav_app_supervision: tele-supervision of a run from its page: the operator's rules (lease,
# heartbeat, arm, latched e-stops) and the session serving them over the control channel with
# the robot's telemetry. Uses net, backends and nav (README.md here).
add_library(ptnav_app_supervision)
target_sources(ptnav_app_supervision PRIVATE
  operator_supervisor.cpp
  supervision_session.cpp
)
target_link_libraries(ptnav_app_supervision PUBLIC ptnav_app_nav ptnav_app_net ptnav_app_backends ptnav_core
  nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog Threads::Threads)
ptnav_warnings(ptnav_app_supervision)
