# Each test file is one gtest executable, declared with one line (STYLE.md §9).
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

add_ptnav_test(scenario_test core/scenario/scenario_test.cpp LIBS ptnav_core)
add_ptnav_test(polar_model_test core/control/polar_model_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_laws_test core/control/reactive_laws_test.cpp LIBS ptnav_core)
add_ptnav_test(reactive_controller_test core/control/reactive_controller_test.cpp LIBS ptnav_core)
add_ptnav_test(closed_loop_sim_test core/control/closed_loop_sim_test.cpp LIBS ptnav_core)
add_ptnav_test(scenario_io_test app/scenario_io_test.cpp)
add_ptnav_test(app_config_test app/app_config_test.cpp)
add_ptnav_test(minco_test core/planning/minco_test.cpp LIBS ptnav_core)
add_ptnav_test(lbfgs_test core/planning/lbfgs_test.cpp LIBS ptnav_core)
add_ptnav_test(trajectory_optimizer_test core/planning/trajectory_optimizer_test.cpp LIBS ptnav_core)
add_ptnav_test(cli_test app/cli_test.cpp LABEL integration)
set_tests_properties(cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")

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
  lbfgs_test
  trajectory_optimizer_test
)
add_custom_target(asan_unit_tests DEPENDS ${PTNAV_ASAN_TESTS})
foreach(t ${PTNAV_ASAN_TESTS})
  set_tests_properties(${t} PROPERTIES LABELS "unit;asan")
endforeach()
add_ptnav_bench(minco_bench bench/minco_bench.cpp)

# High-level planner (issue 5): maps, kinodynamic A*, local target, OMPL baselines, facade.
add_ptnav_test(kinodynamic_astar_test core/planning/kinodynamic_astar_test.cpp LIBS ptnav_core TIMEOUT 300)
add_ptnav_test(obvp_test core/planning/obvp_test.cpp LIBS ptnav_core)
add_ptnav_test(occupancy_map_test core/mapping/occupancy_map_test.cpp LIBS ptnav_core)
add_ptnav_test(elevation_map_test core/mapping/elevation_map_test.cpp LIBS ptnav_core)
add_ptnav_test(grid_planning_map_test core/mapping/grid_planning_map_test.cpp LIBS ptnav_core)

# Navigation (issue 6).
add_ptnav_test(run_metrics_test core/navigation/run_metrics_test.cpp LIBS ptnav_core)
add_ptnav_test(clearance_test core/navigation/clearance_test.cpp LIBS ptnav_core)
add_ptnav_test(latest_worker_test app/latest_worker_test.cpp)
add_ptnav_test(navigator_test app/navigator_test.cpp)
