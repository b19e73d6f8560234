target_sources(ptnav_app_backends PRIVATE sim_backend.cpp)  # the Bullet-simulated A1 (physics)
