target_sources(ptnav_app_backends PRIVATE kinematic_backend.cpp)  # the ideal robot
