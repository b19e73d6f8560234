# The application: everything that touches the outside world (CLI, YAML, .rrd, web server,
# backends, viewer), one static library per subsystem folder, plus the thin `ptnav` executable
# (app/cli). Each folder has a README.md saying what it owns and what it may use; the layout table
# in the top-level README.md gives the dependency direction, lowest first:
#
#   config -> rerun -> backends -> nav -> viz -> cli      (a folder uses only those to its left)
#
# A new subsystem is a folder with its own CMakeLists.txt defining ptnav_app_<folder>, linked to
# the folders it may use, and one add_subdirectory() line below in dependency order; add it to
# ptnav_app at the end if the command line or the tests need it. Folders other work adds this way:
#   app/net       the HTTP/WebSocket server shared by the live viewer stream and the control page
#                 (after rerun: uses config and rerun)
#   app/backends/a1  the live Unitree A1 backend (a subfolder of backends, see backends/CMakeLists.txt)
#   app/editor    the scenario editor served over app/net (after viz)
#   app/render    the off-screen renderer of recordings (after viz)
#   app/supervision  tele-supervision of a run from its page (after viz: uses net, backends, nav)
add_subdirectory(config)
add_subdirectory(rerun)
add_subdirectory(net)
add_subdirectory(backends)
add_subdirectory(nav)
add_subdirectory(viz)
add_subdirectory(supervision)
add_subdirectory(editor)
add_subdirectory(render)
add_subdirectory(cli)

# What tests and benchmarks link: the whole application library (tests/CMakeLists.txt).
add_library(ptnav_app INTERFACE)
target_link_libraries(ptnav_app INTERFACE ptnav_app_cli)
