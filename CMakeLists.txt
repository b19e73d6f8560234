cmake_minimum_required(VERSION 3.25)
project(ptnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PTNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PTNAV_BUILD_BENCH "Build the Google Benchmark binaries under tests/bench" ON)
option(PTNAV_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)
option(PTNAV_TSAN "Build with ThreadSanitizer (the tsan preset)" OFF)

# One warning set for every target of ours (CONTRIBUTING.md H1). Dependencies come in as SYSTEM.
function(ptnav_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
endfunction()

if(PTNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PTNAV_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(PTNAV_FUZZ)
  # Coverage instrumentation everywhere; the fuzz binaries add -fsanitize=fuzzer (libFuzzer's main).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: Debian packages (app/setup.sh PKGS) ----
# Known quirks of these packages on Debian, each seen here:
# - OMPL's config gives variables only (package `ompl`, lower case) and names Boost's
#   serialization/filesystem/system .so files that libompl-dev does not pull in (libboost-*-dev do).
# - Bullet: plain find_package(Bullet) runs CMake's FindBullet (absolute paths, the single-precision
#   build: no BT_USE_DOUBLE_PRECISION); Bullet's own CONFIG mode gives relative paths that fail.
# - assimp's config says 5.2.4, so ask for 5.2; find_package(civetweb) needs the civetweb binary package.
# - Every dependency is included as SYSTEM (imported targets are; OMPL, Bullet and OctoMap are wrapped
#   below): with plain -I, Bullet, OMPL and Eigen raise warnings under our warning set.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(Bullet REQUIRED)            # CMake's FindBullet: absolute paths, float build
find_package(assimp 5.2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Protobuf REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(civetweb REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# OMPL and Bullet give variables only: wrap them as SYSTEM interface targets (no warnings from their headers).
add_library(ptnav_ompl INTERFACE)
target_include_directories(ptnav_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ptnav_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
add_library(ptnav_bullet INTERFACE)
target_include_directories(ptnav_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(ptnav_bullet INTERFACE ${BULLET_LIBRARIES})
add_library(ptnav_octomap INTERFACE)
target_include_directories(ptnav_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(ptnav_octomap INTERFACE ${OCTOMAP_LIBRARIES})

if(PTNAV_FUZZ)
  # Only the readers (tests/fuzz/CMakeLists.txt lists the few core and physics sources they use).
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
