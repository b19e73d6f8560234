# Each test file is one gtest executable, declared with one line (CONTRIBUTING.md H5). The groups below
# mirror the source tree: tests/<folder>/x_test.cpp tests <folder>/x.hpp, in the order core/*,
# physics, app/<folder> (app folders lowest first, as app/CMakeLists.txt), then the browser tests
# and benchmarks. A new folder gets its own group; tests/golden/README.md says how goldens are made.
# Labels: "unit" (fast, also run under ASan+UBSan), "integration", "browser", "golden".
include(GoogleTest)

add_library(ptnav_test_main STATIC test_main.cpp)
target_include_directories(ptnav_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ptnav_test_main PUBLIC GTest::gtest GTest::gmock spdlog::spdlog)

# add_ptnav_test(name source [LABEL unit|integration|browser|golden] [TIMEOUT s] [LIBS targets...])
# LIBS defaults to ptnav_app; a test links only the libraries it uses (ptnav_core, ptnav_app_config,
# ptnav_app_nav, ...) where that is enough, so the ASan and TSan stages of CI, which build only the
# tests they run, compile neither the CLI nor the renderer (issue 15: CI time).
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
  set_property(GLOBAL APPEND PROPERTY PTNAV_GTESTS ${name})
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
# ---- the repository stands alone: no file cites a document outside it (CONTRIBUTING.md H6) ----
add_test(NAME standalone_docs_test COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/standalone_docs_check.cmake)
set_tests_properties(standalone_docs_test PROPERTIES LABELS unit)

# ---- core/scenario ----
add_ptnav_test(scenario_test core/scenario/scenario_test.cpp LIBS ptnav_core)

# ---- core/control: the polar model, the PT and CLF laws, the reactive controller, Fig. 4 study ----
add_ptnav_test(polar_model_test core/control/polar_model_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_laws_test core/control/reactive_laws_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_controller_test core/control/reactive_controller_test.cpp LIBS ptnav_core)
add_ptnav_test(closed_loop_sim_test core/control/closed_loop_sim_test.cpp LIBS ptnav_core)
add_ptnav_test(ptc_study_test core/control/ptc_study_test.cpp LIBS ptnav_core)
add_ptnav_test(heading_hold_test core/control/heading_hold_test.cpp LIBS ptnav_core)
add_ptnav_test(lag_compensation_test core/control/lag_compensation_test.cpp LIBS ptnav_core)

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
add_ptnav_test(planner_warm_start_test core/planning/planner_warm_start_test.cpp LIBS ptnav_core TIMEOUT 300)
add_ptnav_test(astar_tail_test core/planning/astar_tail_test.cpp LIBS ptnav_core)
add_ptnav_test(nearest_reachable_test core/planning/nearest_reachable_test.cpp LIBS ptnav_core)

# ---- core/mapping: occupancy, elevation and planning maps ----
add_ptnav_test(occupancy_map_test core/mapping/occupancy_map_test.cpp LIBS ptnav_core)
add_ptnav_test(elevation_map_test core/mapping/elevation_map_test.cpp LIBS ptnav_core)
add_ptnav_test(grid_planning_map_test core/mapping/grid_planning_map_test.cpp LIBS ptnav_core)

# ---- core/navigation: run metrics, clearance, the narrow-terrain and local-target rules, start state, replanning ----
add_ptnav_test(run_metrics_test core/navigation/run_metrics_test.cpp LIBS ptnav_core)
add_ptnav_test(clearance_test core/navigation/clearance_test.cpp LIBS ptnav_core)
add_ptnav_test(narrow_terrain_test core/navigation/narrow_terrain_test.cpp LIBS ptnav_core)
add_ptnav_test(target_rule_test core/navigation/target_rule_test.cpp LIBS ptnav_core)
add_ptnav_test(line_up_aim_test core/navigation/line_up_aim_test.cpp LIBS ptnav_core)
add_ptnav_test(start_state_test core/navigation/start_state_test.cpp LIBS ptnav_core)
add_ptnav_test(replan_policy_test core/navigation/replan_policy_test.cpp LIBS ptnav_core)

# ---- physics: leg kinematics, mesh files, the URDF model, the simulated A1 ----
add_ptnav_test(leg_kinematics_test physics/leg_kinematics_test.cpp LIBS ptnav_physics)
add_ptnav_test(mesh_io_test physics/mesh_io_test.cpp LIBS ptnav_physics)
add_ptnav_test(robot_model_test physics/robot_model_test.cpp LIBS ptnav_physics)
# simulation_test loads scenario files and resolves meshes through app/config.
add_ptnav_test(simulation_test physics/simulation_test.cpp LABEL integration TIMEOUT 600)
# Obstacles added, moved and removed during a run (issue 11, item 6).
add_ptnav_test(simulation_edit_test physics/simulation_edit_test.cpp LIBS ptnav_app_config)
# The LiDAR's terrain rays: our grid walk against Bullet's heightfield ray test (issue 14, item 3).
add_ptnav_test(heightfield_ray_test physics/heightfield_ray_test.cpp LIBS ptnav_app ptnav_bullet)

# ---- app/config: AppConfig, scenario files, strict YAML, the checks every command applies ----
add_ptnav_test(scenario_io_test app/config/scenario_io_test.cpp LIBS ptnav_app_config)
add_ptnav_test(app_config_test app/config/app_config_test.cpp LIBS ptnav_app_config)
add_ptnav_test(yaml_io_test app/config/yaml_io_test.cpp)
add_ptnav_test(scenario_checks_test app/config/scenario_checks_test.cpp)

# ---- app/rerun: the .rrd encoder, recording API, sinks, live server ----
add_ptnav_test(rrd_encoder_test app/rerun/rrd_encoder_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_chunk_test app/rerun/chunk_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_recording_test app/rerun/recording_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_live_server_test app/rerun/live_server_test.cpp LIBS ptnav_app_rerun ptnav_rrd_proto)
add_ptnav_test(rrd_viewer_cli_test app/rerun/viewer_cli_test.cpp LABEL integration)
set_tests_properties(rrd_viewer_cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")

# ---- app/nav: the latest-value handoff, the navigator loop ----
add_ptnav_test(latest_worker_test app/nav/latest_worker_test.cpp LIBS ptnav_app_nav)
add_ptnav_test(navigator_test app/nav/navigator_test.cpp LIBS ptnav_app_nav)
# The navigation step alone, tick by tick (no thread, no clock).
add_ptnav_test(nav_step_test app/nav/nav_step_test.cpp)
# Scenario edits reaching a run at a tick boundary (issue 11, item 6).
add_ptnav_test(live_world_test app/nav/live_world_test.cpp)
# The run report against its format (app/nav/run_report.schema.json; validator tests/json_schema.hpp).
add_ptnav_test(run_report_test app/nav/run_report_test.cpp LIBS ptnav_app_nav)
# Two runs of two scenarios give identical reports apart from the wall-clock fields (issue 15).
add_ptnav_test(run_report_determinism_test app/nav/run_report_determinism_test.cpp LABEL integration TIMEOUT 600)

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
add_ptnav_test(experiments_command_test app/cli/commands/experiments_command_test.cpp LABEL integration TIMEOUT 300)
set_tests_properties(experiments_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_test(run_command_test app/cli/commands/run_command_test.cpp LABEL integration TIMEOUT 300)
set_tests_properties(run_command_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
# End to end: the five experiments (sensed map, simulated A1, --fast) and the fault paths.
add_ptnav_test(nav_session_test app/cli/nav_session_test.cpp LABEL integration TIMEOUT 1800)
# `run --edit`: an obstacle added on the path during the run (issue 11, item 7).
add_ptnav_test(run_channel_test app/cli/run_channel_test.cpp LABEL integration TIMEOUT 300)

# ---- app/render: off-screen rendering and screenshot regression: the comparison and PNG (unit, no GL),
# `ptnav render` and the must-show checks (integration), the goldens (golden; tests/golden/README.md) ----
add_ptnav_test(image_compare_test app/render/image_compare_test.cpp LIBS ptnav_app_render)
add_ptnav_test(render_command_test app/render/render_command_test.cpp LABEL integration TIMEOUT 120)
set_tests_properties(render_command_test PROPERTIES
  ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>;PTNAV_GOLDEN_OUT=${CMAKE_BINARY_DIR}/golden-failures")
add_ptnav_test(render_golden_test app/render/render_golden_test.cpp LABEL golden TIMEOUT 300)
set_tests_properties(render_golden_test PROPERTIES ENVIRONMENT "PTNAV_GOLDEN_OUT=${CMAKE_BINARY_DIR}/golden-failures")
target_compile_definitions(render_golden_test PRIVATE PTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(render_command_test PRIVATE PTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- README.md: "Your first scenario", run as written (tests/readme/first_scenario_test.py) ----
add_test(NAME readme_first_scenario_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme/first_scenario_test.py)
set_tests_properties(readme_first_scenario_test PROPERTIES LABELS integration TIMEOUT 300
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")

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
add_ptnav_bench(soak_bench bench/soak_bench.cpp)  # 30 min simulated (issue 15 item 3); by hand, not in CI
add_ptnav_bench(render_bench bench/render_bench.cpp)
add_ptnav_bench(map_bench bench/map_bench.cpp)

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
  lag_compensation_test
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
  narrow_terrain_test
  target_rule_test
  line_up_aim_test
  start_state_test
  replan_policy_test
  heading_hold_test
  run_report_test
  # found by `bash app/setup.sh asan-all` (2026-12-22): an edit overflowed civetweb's 100 KB
  # worker stack under ASan (app/net/control_channel.cpp, on_full_stack); kept here as its regression
  control_channel_test
  simulation_edit_test  # the LiDAR scan on two threads
)
# (target asan_unit_tests and the labels: below, once every test above and below is defined)

# ---- tests/fuzz: libFuzzer targets, replayed here over their corpus and regression inputs ----
add_subdirectory(fuzz)

# The live A1 backend (issue 12): codec, link supervisor, backend against the fake robot over UDP.
add_ptnav_test(a1_protocol_test app/backends/a1/a1_protocol_test.cpp)
add_ptnav_test(a1_link_supervisor_test app/backends/a1/a1_link_supervisor_test.cpp)
add_ptnav_test(a1_backend_test app/backends/a1/a1_backend_test.cpp LABEL integration TIMEOUT 300)
add_ptnav_test(fake_a1_test app/backends/a1/fake_a1_test.cpp LABEL integration TIMEOUT 120)
set_tests_properties(a1_backend_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_test(NAME a1_independent_peer_test COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/independent_a1_peer.py
         $<TARGET_FILE:ptnav> ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/testdata/a1_short.yaml)
set_tests_properties(a1_independent_peer_test PROPERTIES LABELS integration TIMEOUT 120 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The same peer injecting bad-checksum and short state datagrams (the goal is still reached, each
# counted), and falling silent mid-walk (zero commands within 100 ms, the run exits non-zero).
add_test(NAME a1_independent_peer_faults_test COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/independent_a1_peer.py
         $<TARGET_FILE:ptnav> ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/testdata/a1_short.yaml --faults)
add_test(NAME a1_independent_peer_silence_test COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/independent_a1_peer.py
         $<TARGET_FILE:ptnav> ${PROJECT_SOURCE_DIR}/tests/app/backends/a1/testdata/a1_short.yaml --silent-after 1.0)
set_tests_properties(a1_independent_peer_faults_test a1_independent_peer_silence_test PROPERTIES
                     LABELS integration TIMEOUT 120 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The scenario editor (issue 11): the live document, the control protocol and channel.
add_ptnav_test(scenario_document_test app/editor/scenario_document_test.cpp)
add_ptnav_test(control_protocol_test app/net/control_protocol_test.cpp)
add_ptnav_test(control_channel_test app/net/control_channel_test.cpp LIBS ptnav_app_editor ptnav_app_supervision civetweb::civetweb)
# The editor page in the real viewer: box tool, click on the ground, the box in /api/scenario and
# drawn at the spot; Ctrl+Z / Ctrl+Shift+Z. About 40-60 s on the 2-core machine (serial: SwiftShader).
add_test(NAME editor_browser
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/web/editor_test.cjs --ptnav $<TARGET_FILE:ptnav>
                 --out ${PROJECT_BINARY_DIR}/browser-test-output)
set_tests_properties(editor_browser PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Tele-supervision (issue 12, item 4): the operator's rules with an injected clock.
add_ptnav_test(operator_supervisor_test app/supervision/operator_supervisor_test.cpp)
add_ptnav_test(supervision_session_test app/supervision/supervision_session_test.cpp LABEL integration TIMEOUT 60
               LIBS ptnav_app_supervision)
# The supervision panel in a real browser during `ptnav run --backend a1` against `ptnav fake-a1`
# over UDP on loopback: e-stop press -> first zero HighCmd <= 20 ms, latched until reset, the
# heartbeat stop 1 s after the last check-in, STALE link values. About 60 s (serial: SwiftShader).
add_test(NAME supervise_browser
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/web/supervise_test.cjs --ptnav $<TARGET_FILE:ptnav>
                 --out ${PROJECT_BINARY_DIR}/browser-test-output)
set_tests_properties(supervise_browser PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# ---- Sanitizers (issue 15) ----
# ASan+UBSan (`asan` preset): every gtest executable above and the fuzz replays, including physics,
# navigator, Rerun, live server and the end-to-end runs, with the asan-built `ptnav` behind the CLI
# tests (target `sanitized_tests`). `ctest --preset asan` runs all but the browser tests: their
# chromium + SwiftShader rendering would dominate CI time and exercises no more of our code than
# the CLI tests do (the release suite runs them).
# This block stays at the end of the file: it collects the tests declared above (a test declared
# after it would be missing from `sanitized_tests` and show as "Not Run" under the asan preset).
# ThreadSanitizer (`tsan` preset): the tests of the code that shares state between threads
# (label `tsan`): the planner handoff (latest_worker), the navigator loop, the live server.
# control_channel_test (each WebSocket page's writer thread) and supervision_session_test (its
# watchdog) too. Under TSan control_channel_test leaves out APageThatStopsReadingHoldsUpNobody:
# it pushes 20 MB while one page reads and one does not, and asserts that the reading page keeps
# up (no push waits 1 s, no event lost); at TSan's speed under load the reading page itself falls
# behind (seen once with a build running beside it). Run alone under TSan it passed with no race
# reported (2026-12-21); the release and asan runs keep it.
# The ASan set (its list above) and its label.
add_custom_target(asan_unit_tests DEPENDS ${PTNAV_ASAN_TESTS})
foreach(t ${PTNAV_ASAN_TESTS})
  set_tests_properties(${t} PROPERTIES LABELS "unit;asan")
endforeach()
set(PTNAV_TSAN_TESTS latest_worker_test navigator_test rrd_live_server_test control_channel_test supervision_session_test
                     simulation_edit_test)  # the LiDAR scan on two threads, through edits
get_property(ptnav_gtests GLOBAL PROPERTY PTNAV_GTESTS)
set(ptnav_fuzz_replays)
foreach(t ${PTNAV_FUZZ_TARGETS})
  list(APPEND ptnav_fuzz_replays ${t}_replay)
endforeach()
add_custom_target(sanitized_tests DEPENDS ptnav ${ptnav_gtests} ${ptnav_fuzz_replays} make_high_state_seeds)
add_custom_target(tsan_tests DEPENDS ${PTNAV_TSAN_TESTS})
foreach(t ${PTNAV_TSAN_TESTS})
  get_test_property(${t} LABELS labels)
  set_tests_properties(${t} PROPERTIES LABELS "${labels};tsan")
endforeach()
if(PTNAV_SANITIZE OR PTNAV_TSAN)
  # Shortened under the sanitizers, where a simulated run costs 2-3x its release time: of the five
  # end-to-end experiments only `indoor` (the others run the same code on other worlds; the
  # release suite runs all five), and every fault path.
  set_tests_properties(nav_session_test PROPERTIES ENVIRONMENT "GTEST_FILTER=NavSession.Indoor:NavSessionFaults.*")
endif()
if(PTNAV_TSAN)
  set_tests_properties(control_channel_test PROPERTIES ENVIRONMENT "GTEST_FILTER=-ControlChannelTest.APageThatStopsReadingHoldsUpNobody")
endif()
