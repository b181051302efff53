cmake_minimum_required(VERSION 3.16)
project(davil LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# The fuzz build (tools/fuzz.sh): clang, coverage instrumentation and AddressSanitizer on
# everything, and only the libraries and the fuzz targets.
option(DAVIL_FUZZ "build the libFuzzer targets (clang) instead of the project" OFF)
if(DAVIL_FUZZ)
  # OSS-Fuzz's flags: -O1 with line tables (tools/fuzz.sh sets them) builds ~40 % faster than
  # -O2 -g and still names the line of a finding.
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's mujocoConfig.cmake points at /usr/include/libqhull_r, which no package we need
# installs, so the imported target is unusable: find the library and header directly.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(davil_mujoco INTERFACE)
target_include_directories(davil_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(davil_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(NLopt REQUIRED)
if(NOT DAVIL_FUZZ)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
find_package(Java COMPONENTS Development REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)

# Model files are read at run time from here unless DAVIL_MODELS_DIR says otherwise.
set(DAVIL_MODELS_DIR "${CMAKE_SOURCE_DIR}/models")

enable_testing()

add_subdirectory(lcmtypes)
add_subdirectory(robot)
add_subdirectory(node)
add_subdirectory(sim_server)
add_subdirectory(trajectory)
add_subdirectory(controller)
add_subdirectory(rl)
add_subdirectory(policy)
add_subdirectory(env)
add_subdirectory(policy_server)
add_subdirectory(episode)
if(DAVIL_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  # Libraries of the tools and the tests: lcm-logger files, rendering, hostile traffic.
  add_subdirectory(log)
  add_subdirectory(view)
  add_subdirectory(fuzz)
  add_subdirectory(tests)
  add_subdirectory(bench)
  add_subdirectory(tools)
endif()
