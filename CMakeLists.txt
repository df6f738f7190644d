cmake_minimum_required(VERSION 3.20)
project(mintime VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MINTIME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MINTIME_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MINTIME_BUILD_APPS "Build the mintime command-line tool" ON)
option(MINTIME_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# A result must not depend on which kernel instantiation or clone ran (docs/architecture.md): no
# fused multiply-adds where a target has them by default (aarch64, ppc64le; the x86-64 build and
# its AVX2 clones have none to fuse).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffp-contract=off)
endif()

include(GNUInstallDirs)
include(cmake/MintimeModule.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

# Where the CLI finds its plotting scripts: the source tree for a build, the install tree after
# `cmake --install`.
set(MINTIME_SCRIPT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scripts" CACHE PATH "Plot scripts used by the CLI")

mintime_module(core)
target_link_libraries(mintime_core PUBLIC Eigen3::Eigen)
mintime_module(ode)
target_link_libraries(mintime_ode PUBLIC mintime::core PRIVATE Boost::boost)
mintime_module(bvp)
target_link_libraries(mintime_bvp PUBLIC mintime::core)
mintime_module(models)
target_link_libraries(mintime_models PUBLIC mintime::core PRIVATE urdfdom::urdfdom_model)
mintime_module(ocp)
target_link_libraries(mintime_ocp PUBLIC mintime::models PRIVATE Boost::boost)
mintime_module(indirect)
target_link_libraries(mintime_indirect PUBLIC mintime::ocp mintime::bvp PRIVATE mintime::ode)
mintime_module(control)
target_link_libraries(mintime_control PUBLIC mintime::models mintime::ocp mintime::ode
                      PRIVATE NLopt::nlopt Boost::boost)
mintime_module(io)
target_link_libraries(mintime_io PUBLIC mintime::core mintime::models
                      PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
mintime_module(reproduce)
target_link_libraries(mintime_reproduce PUBLIC mintime::control mintime::io mintime::indirect)
mintime_module(solve)
target_link_libraries(mintime_solve PUBLIC mintime::io mintime::indirect
                      PRIVATE nlohmann_json::nlohmann_json)

if(MINTIME_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps/mintime)
endif()

option(MINTIME_BUILD_EXAMPLES "Build the numbered examples" ON)

if(MINTIME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(MINTIME_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(MINTIME_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/MintimeInstall.cmake)
