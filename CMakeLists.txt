cmake_minimum_required(VERSION 3.22)
project(gpgstack VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the planner is judged by its solve times.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GPGSTACK_WERROR "Treat compiler warnings as errors" ON)
option(GPGSTACK_BUILD_TESTS "Build the tests" ON)
option(GPGSTACK_BUILD_BENCHMARKS "Build the benchmarks" ON)
# OFF: only the numerical libraries (names, solver, game, planning, learning,
# simulation, messages), their tools and tests; no Cyclone DDS, Fast DDS, fastddsgen
# or Java needed (idl/ and libs/transport are skipped, but for the transport's DDS-free
# settings, gpgstack_transport_config, built only when a target needs it).
option(GPGSTACK_WITH_DDS "Build the DDS message types and transport (Cyclone DDS, Fast DDS, fastddsgen, Java)" ON)
# ON (clang only): the libFuzzer targets of tests/fuzz (the custom target
# gpgstack_fuzzers builds them and only what they link), with every target of the
# tree compiled for libFuzzer's coverage and ASan + UBSan (cmake/GpgstackFuzzing.cmake).
# The suite's `fuzz` tests make such a tree themselves, without DDS, tests or
# benchmarks (tests/fuzz/build-fuzz-tree.sh); the main build leaves this OFF.
option(GPGSTACK_BUILD_FUZZERS "Build the libFuzzer targets (clang; instruments the whole tree)" OFF)

# Warnings for the project's own targets (third-party headers come in as SYSTEM).
add_library(gpgstack_warnings INTERFACE)
target_compile_options(gpgstack_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  $<$<BOOL:${GPGSTACK_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
if(GPGSTACK_WITH_DDS)
  find_package(CycloneDDS REQUIRED)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
endif()
include(${PROJECT_SOURCE_DIR}/cmake/GpgstackInstall.cmake)
if(GPGSTACK_BUILD_FUZZERS)
  # Before libs/: the instrumentation applies to every target added after it.
  include(${PROJECT_SOURCE_DIR}/cmake/GpgstackFuzzing.cmake)
endif()
if(GPGSTACK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(${PROJECT_SOURCE_DIR}/cmake/GpgstackTesting.cmake)
  enable_testing()
endif()
if(GPGSTACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  include(${PROJECT_SOURCE_DIR}/cmake/GpgstackBenchmark.cmake)
endif()

if(GPGSTACK_WITH_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(libs)
if(GPGSTACK_WITH_DDS)
  add_subdirectory(services)
endif()
if(GPGSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GPGSTACK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Last: the export set and gpgstackConfig.cmake, after every library has called
# gpgstack_install_library (cmake/GpgstackInstall.cmake).
gpgstack_install_package()
