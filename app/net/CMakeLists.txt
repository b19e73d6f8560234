# ptnav_app_net: the control channel (HTTP + WebSocket on the viewer's civetweb server) and its
# protocol (PROTOCOL.md). Uses config and rerun.
add_library(ptnav_app_net)
target_sources(ptnav_app_net PRIVATE
  control_protocol.cpp
  control_channel.cpp
)
target_link_libraries(ptnav_app_net PUBLIC ptnav_app_rerun ptnav_app_config nlohmann_json::nlohmann_json fmt::fmt
  spdlog::spdlog PRIVATE civetweb::civetweb)
ptnav_warnings(ptnav_app_net)
