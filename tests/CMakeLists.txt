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
add_ptnav_test(scenario_io_test app/scenario_io_test.cpp)
add_ptnav_test(app_config_test app/app_config_test.cpp)
add_ptnav_test(cli_test app/cli_test.cpp LABEL integration)
set_tests_properties(cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")

# The unit tests that the ASan+UBSan preset builds and runs (see app/setup.sh).
set(PTNAV_ASAN_TESTS scenario_test scenario_io_test app_config_test)
add_custom_target(asan_unit_tests DEPENDS ${PTNAV_ASAN_TESTS})
foreach(t ${PTNAV_ASAN_TESTS})
  set_tests_properties(${t} PROPERTIES LABELS "unit;asan")
endforeach()

# Rerun .rrd encoder, recording API, sinks and viewer (app/rerun/).
add_ptnav_test(rrd_encoder_test app/rerun/rrd_encoder_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_chunk_test app/rerun/chunk_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_recording_test app/rerun/recording_test.cpp LIBS ptnav_app ptnav_rrd_proto)
# Real-viewer tests (Debian chromium + playwright-core + @rerun-io/web-viewer 0.33.0 from assets/web):
# a recording opened by URL (`ptnav view`) and through the live server while it is being written.
# Serial: each needs both cores for SwiftShader. About 60–90 s each on the 2-core machine.
foreach(mode file live)
  add_test(NAME rrd_viewer_${mode}_browser
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/web/viewer_test.cjs --mode ${mode} --ptnav $<TARGET_FILE:ptnav>
                   --out ${PROJECT_BINARY_DIR}/browser-test-output)
  set_tests_properties(rrd_viewer_${mode}_browser PROPERTIES LABELS browser TIMEOUT 240 RUN_SERIAL TRUE
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
add_ptnav_test(rrd_live_server_test app/rerun/live_server_test.cpp LIBS ptnav_app ptnav_rrd_proto)
add_ptnav_test(rrd_viewer_cli_test app/rerun/viewer_cli_test.cpp LABEL integration)
set_tests_properties(rrd_viewer_cli_test PROPERTIES ENVIRONMENT "PTNAV_BIN=$<TARGET_FILE:ptnav>")
add_ptnav_bench(rerun_bench bench/rerun_bench.cpp)
