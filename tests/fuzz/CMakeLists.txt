# Fuzz targets (libFuzzer) for every reader of user input; see tests/fuzz/README.md.
#   PTNAV_FUZZ=ON (the `fuzz` preset, clang): each target is a libFuzzer binary, and ctest runs it
#     for PTNAV_FUZZ_SECONDS (60 in CI) from its seed corpus tests/fuzz/corpus/<target>.
#   Otherwise (release, asan): each target is linked with replay_main.cpp and ctest replays its
#     corpus and tests/fuzz/regressions/<target> (every input a fuzzer ever broke the contract with).
set(PTNAV_FUZZ_TARGETS
  scenario_fuzz       # parse_scenario (app/config/scenario_io.hpp)
  config_fuzz         # parse_app_config (app/config/app_config.hpp)
  set_override_fuzz   # apply_override, i.e. --set KEY=VALUE (app/config/app_config.hpp)
  edit_message_fuzz   # parse_edit_message, the control channel's messages (app/net/control_protocol.hpp)
  high_state_fuzz     # decode_high_state, the A1's UDP datagrams (app/backends/a1/a1_protocol.hpp)
)
# What each target is built from in the fuzz preset: only the reader's own sources and libraries
# (the two protocol codecs are pure and need neither core nor physics).
set(PTNAV_FUZZ_scenario_fuzz_LINK ptnav_fuzz_readers)
set(PTNAV_FUZZ_config_fuzz_LINK ptnav_fuzz_readers)
set(PTNAV_FUZZ_set_override_fuzz_LINK ptnav_fuzz_readers)
set(PTNAV_FUZZ_edit_message_fuzz_SOURCES ${PROJECT_SOURCE_DIR}/app/net/control_protocol.cpp)
set(PTNAV_FUZZ_edit_message_fuzz_LINK nlohmann_json::nlohmann_json fmt::fmt)
set(PTNAV_FUZZ_high_state_fuzz_SOURCES ${PROJECT_SOURCE_DIR}/app/backends/a1/a1_protocol.cpp)
set(PTNAV_FUZZ_high_state_fuzz_LINK)
set(PTNAV_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz target runs under ctest (fuzz preset)")

if(PTNAV_FUZZ)
  # The readers and only what they link (13 translation units instead of all of core and physics,
  # which the fuzz preset would otherwise compile with coverage + ASan): app/config's sources, the
  # scenario model, the clearance rule scenario_checks uses, the mesh reader (assimp) and the
  # simulation parameters' check. A new dependency of app/config shows up here as a link error.
  add_library(ptnav_fuzz_readers STATIC
    ${PROJECT_SOURCE_DIR}/app/config/asset_paths.cpp
    ${PROJECT_SOURCE_DIR}/app/config/yaml_io.cpp
    ${PROJECT_SOURCE_DIR}/app/config/scenario_io.cpp
    ${PROJECT_SOURCE_DIR}/app/config/app_config.cpp
    ${PROJECT_SOURCE_DIR}/app/config/scenario_meshes.cpp
    ${PROJECT_SOURCE_DIR}/app/config/scenario_checks.cpp
    ${PROJECT_SOURCE_DIR}/core/scenario/scenario.cpp
    ${PROJECT_SOURCE_DIR}/core/navigation/clearance.cpp
    ${PROJECT_SOURCE_DIR}/physics/mesh_io.cpp
    ${PROJECT_SOURCE_DIR}/physics/sim_params.cpp)
  target_include_directories(ptnav_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ptnav_fuzz_readers PUBLIC Eigen3::Eigen ptnav_octomap ptnav_ompl yaml-cpp fmt::fmt PRIVATE assimp::assimp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/app/config/asset_paths.cpp PROPERTIES
    COMPILE_DEFINITIONS "PTNAV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  ptnav_warnings(ptnav_fuzz_readers)
  foreach(t ${PTNAV_FUZZ_TARGETS})
    add_executable(${t} ${t}.cpp ${PTNAV_FUZZ_${t}_SOURCES})
    target_link_libraries(${t} PRIVATE ${PTNAV_FUZZ_${t}_LINK})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    ptnav_warnings(${t})
    # New inputs go to a scratch corpus in the build tree; the checked-in seeds are read only.
    set(work ${PROJECT_BINARY_DIR}/fuzz-work/${t})
    file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
    add_test(NAME ${t}
             COMMAND ${t} -max_total_time=${PTNAV_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -malloc_limit_mb=512 -max_len=65536 -print_final_stats=1
                     -artifact_prefix=${work}/artifacts/ ${work}/corpus
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(${t} PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
  add_custom_target(fuzz_targets DEPENDS ${PTNAV_FUZZ_TARGETS})
else()
  foreach(t ${PTNAV_FUZZ_TARGETS})
    add_executable(${t}_replay ${t}.cpp replay_main.cpp)
    target_link_libraries(${t}_replay PRIVATE ptnav_app)
    target_include_directories(${t}_replay PRIVATE ${PROJECT_SOURCE_DIR})
    ptnav_warnings(${t}_replay)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    endif()
    add_test(NAME ${t}_replay COMMAND ${t}_replay ${inputs})
    set_tests_properties(${t}_replay PROPERTIES LABELS unit WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
  # The HighState seeds are the encoder's output: checked against it (regenerate:
  # build/release/tests/fuzz/make_high_state_seeds tests/fuzz/corpus/high_state_fuzz).
  add_executable(make_high_state_seeds make_high_state_seeds.cpp)
  target_link_libraries(make_high_state_seeds PRIVATE ptnav_app)
  target_include_directories(make_high_state_seeds PRIVATE ${PROJECT_SOURCE_DIR})
  ptnav_warnings(make_high_state_seeds)
  add_test(NAME high_state_seeds_test
           COMMAND make_high_state_seeds --check ${CMAKE_CURRENT_SOURCE_DIR}/corpus/high_state_fuzz)
  set_tests_properties(high_state_seeds_test PROPERTIES LABELS unit)
endif()
set(PTNAV_FUZZ_TARGETS ${PTNAV_FUZZ_TARGETS} PARENT_SCOPE)
