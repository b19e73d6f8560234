# The live Unitree A1 over the high-level UDP protocol: codec, link supervisor, UDP socket, the
# backend, and the fake robot of `ptnav fake-a1` (over the sim backend) (README.md here).
target_sources(ptnav_app_backends PRIVATE
  a1_protocol.cpp
  a1_link_supervisor.cpp
  udp_socket.cpp
  a1_backend.cpp
  fake_a1.cpp
)
