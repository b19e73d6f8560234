# Each test file is one gtest executable, declared with one line (STYLE.md §9). The groups below
# mirror the source tree: tests/<folder>/x_test.cpp tests <folder>/x.hpp, in the order core/*,
# physics, app/<folder> (app folders lowest first, as app/CMakeLists.txt), then the browser tests
# and benchmarks. A new folder gets its own group; tests/golden/README.md says how goldens are made.
# Labels: "unit" (fast, also run under ASan+UBSan), "integration", "browser", "golden".
include(GoogleTest)

add_library(ptnav_test_main STATIC test_main.cpp)
target_include_directories(ptnav_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ptnav_test_main PUBLIC GTest::gtest GTest::gmock spdlog::spdlog)

# add_ptnav_test(name source [LABEL unit|integration|browser|golden] [TIMEOUT s] [LIBS targets...])
# LIBS defaults to ptnav_app; tests of core alone link ptnav_core so the ASan build stays small.
function(add_ptnav_test name source)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(NOT T_LIBS)
    set(T_LIBS ptnav_app)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ptnav_test_main ${T_LIBS})
  ptnav_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

# add_ptnav_bench(name source): a Google Benchmark binary, built but not run by ctest.
function(add_ptnav_bench name source)
  if(PTNAV_BUILD_BENCH)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE benchmark::benchmark ptnav_app)
    ptnav_warnings(${name})
  endif()
endfunction()

# ---- the layout: includes follow the dependency direction of README.md's layout table ----
add_test(NAME layering_test COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
set_tests_properties(layering_test PROPERTIES LABELS unit)

# ---- core/scenario ----
add_ptnav_test(scenario_test core/scenario/scenario_test.cpp LIBS ptnav_core)

# ---- core/control: the polar model, the PT and CLF laws, the reactive controller, Fig. 4 study ----
add_ptnav_test(polar_model_test core/control/polar_model_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_laws_test core/control/reactive_laws_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_controller_test core/control/reactive_controller_test.cpp LIBS ptnav_core)
add_ptnav_test(closed_loop_sim_test core/control/closed_loop_sim_test.cpp LIBS ptnav_core)
add_ptnav_test(ptc_study_test core/control/ptc_study_test.cpp LIBS ptnav_core)

# ---- core/planning: MINCO, L-BFGS, the optimiser, kinodynamic A*, OBVP, local target, facade ----
add_ptnav_test(minco_test core/planning/minco_test.cpp LIBS ptnav_core)
add_ptnav_test(trajectory_test core/planning/trajectory_test.cpp LIBS ptnav_core)
add_ptnav_test(lbfgs_test core/planning/lbfgs_test.cpp LIBS ptnav_core)
add_ptnav_test(trajectory_optimizer_test core/planning/trajectory_optimizer_test.cpp LIBS ptnav_core)
add_ptnav_test(trajectory_optimizer_integration_test core/planning/trajectory_optimizer_integration_test.cpp
               LABEL integration LIBS ptnav_core TIMEOUT 120)
add_ptnav_test(kinodynamic_astar_test core/planning/kinodynamic_astar_test.cpp LIBS ptnav_core TIMEOUT 300)
add_ptnav_test(obvp_test core/planning/obvp_test.cpp LIBS ptnav_core)
add_ptnav_test(local_target_test core/planning/local_target_test.cpp LIBS ptnav_core)
# planner_test loads scenario files (app/config), so it links the app.
add_ptnav_test(planner_test core/planning/planner_test.cpp TIMEOUT 300)

# ---- core/mapping: occupancy, elevation and planning maps ----
add_ptnav_test(occupancy_map_test core/mapping/occupancy_map_test.cpp LIBS ptnav_core)
add_ptnav_test(elevation_map_test core/mapping/elevation_map_test.cpp LIBS ptnav_core)
add_ptnav_test(grid_planning_map_test core/mapping/grid_planning_map_test.cpp LIBS ptnav_core)

# ---- core/navigation: run metrics, clearance ----
add_ptnav_test(run_metrics_test core/navigation/run_metrics_test.cpp LIBS ptnav_core)
add_ptnav_test(clearance_test core/navigation/clearance_test.cpp LIBS ptnav_core)

# ---- physics: leg kinematics, mesh files, the URDF model, the simulated A1 ----
add_ptnav_test(leg_kinematics_test physics/leg_kinematics_test.cpp LIBS ptnav_physics)
add_ptnav_test(mesh_io_test physics/mesh_io_test.cpp LIBS ptnav_physics)
add_ptnav_test(robot_model_test physics/robot_model_test.cpp LIBS ptnav_physics)
# simulation_test loads scenario files and resolves meshes through app/config.
add_ptnav_test(simulation_test physics/simulation_test.cpp LABEL integration TIMEOUT 600)

# ---- app/config: AppConfig, scenario files ----
add_ptnav_test(scenario_io_test app/config/scenario_io_test.cpp)
add_ptnav_test(app_config_test app/config/app_config_test.cpp)

# ---- app/rerun: the .rrd encoder, recording API, sinks, live server ----
add_ptnav_test(rrd_encoder_test app/rerun/rrd_encoder_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_chunk_test app/rerun/chunk_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_recording_test app/rerun/recording_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_live_server_test app/rerun/live_server_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_viewer_cli_test app/rerun/viewer_cli_test.cpp LABEL integration)
set_tests_properties(rrd_viewer_cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")

# ---- app/nav: the latest-value handoff, the navigator loop ----
add_ptnav_test(latest_worker_test app/nav/latest_worker_test.cpp)
add_ptnav_test(navigator_test app/nav/navigator_test.cpp)

# ---- app/viz: the terrain cost layer ----
add_ptnav_test(terrain_layer_test app/viz/terrain_layer_test.cpp)

# ---- app/cli: the commands (through the ptnav binary) and the composed navigation run ----
add_ptnav_test(cli_test app/cli/cli_test.cpp LABEL integration)
set_tests_properties(cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_test(study_command_test app/cli/commands/study_command_test.cpp LABEL integration TIMEOUT 120)
set_tests_properties(study_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_test(walk_command_test app/cli/commands/walk_command_test.cpp LABEL integration)
set_tests_properties(walk_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_test(plan_command_test app/cli/commands/plan_command_test.cpp LABEL integration)
set_tests_properties(plan_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_test(run_command_test app/cli/commands/run_command_test.cpp LABEL integration TIMEOUT 300)
set_tests_properties(run_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
# End to end: the five experiments (sensed map, simulated A1, --fast) and the fault paths.
add_ptnav_test(nav_session_test app/cli/nav_session_test.cpp LABEL integration TIMEOUT 1800)

# ---- tests/web: the real viewer in a real browser ----
# Real-viewer tests (Debian chromium + playwright-core + @rerun-io/web-viewer 0.33.0 from assets/web):
# the recording of `ptnav study ptc` opened by URL (`ptnav view`) and through the live server
# (--serve, paced at 0.1 x real time so it is still being written); each clicks the target pad.
# Serial: each needs both cores for SwiftShader. About 60-90 s each on the 2-core machine.
set(PTNAV_VIEWER_file_PRODUCER "study ptc --no-plots --out {tmp}/out")
set(PTNAV_VIEWER_live_PRODUCER "study ptc --no-plots --out {tmp}/out --realtime 0.1")
foreach(mode file live)
  add_test(NAME rrd_viewer_${mode}_browser
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/web/viewer_test.cjs --mode ${mode} --ptnav $<TARGET_FILE:ptnav>
                   --producer ${PTNAV_VIEWER_${mode}_PRODUCER} --entity /world/study/target --rgb 46,204,113
                   --seek min --out ${PROJECT_BINARY_DIR}/browser-test-output)
  set_tests_properties(rrd_viewer_${mode}_browser PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# The recording of a short `ptnav run indoor` in the real viewer: entities, no console error, the
# 3D view against tests/golden/run_indoor_viewer.png (regenerate: UPDATE_GOLDEN=1 ctest -R run_viewer_browser).
# About 70-80 s on the 2-core machine (serial: SwiftShader needs both cores).
add_test(NAME run_viewer_browser
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/web/run_viewer_test.cjs --ptnav $<TARGET_FILE:ptnav>
                 --out ${PROJECT_BINARY_DIR}/browser-test-output)
set_tests_properties(run_viewer_browser PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# ---- tests/bench: Google Benchmark binaries (built, not run by ctest) ----
add_ptnav_bench(reactive_bench bench/reactive_bench.cpp)
add_ptnav_bench(minco_bench bench/minco_bench.cpp)
add_ptnav_bench(planner_bench bench/planner_bench.cpp)
add_ptnav_bench(physics_bench bench/physics_bench.cpp)
add_ptnav_bench(rerun_bench bench/rerun_bench.cpp)
add_ptnav_bench(nav_loop_bench bench/nav_loop_bench.cpp)

# ---- ASan ----
# The unit tests that the ASan+UBSan preset builds and runs (see app/setup.sh).
set(PTNAV_ASAN_TESTS
  scenario_test
  scenario_io_test
  app_config_test
  polar_model_test
  reactive_laws_test
  reactive_controller_test
  closed_loop_sim_test
  minco_test
  trajectory_test
  lbfgs_test
  trajectory_optimizer_test
  ptc_study_test
  occupancy_map_test
  elevation_map_test
  grid_planning_map_test
  obvp_test
  local_target_test
  run_metrics_test
  clearance_test
)
add_custom_target(asan_unit_tests DEPENDS ${PTNAV_ASAN_TESTS})
foreach(t ${PTNAV_ASAN_TESTS})
  set_tests_properties(${t} PROPERTIES LABELS "unit;asan")
endforeach()
