# app/net: the control channel (HTTP + WebSocket on the viewer's civetweb server) and its protocol.
target_sources(ptnav_app PRIVATE
  control_protocol.cpp
  control_channel.cpp
)
