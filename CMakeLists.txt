cmake_minimum_required(VERSION 3.25)
project(malt_rt VERSION 0.2.0 LANGUAGES C CXX)

# MALT-RT: penetration resistive force from extended MALT (Iikawa & Katsuragi 2025).
# MALT_FIRMWARE_ONLY builds just the estimator core (MCU cross builds).
option(MALT_FIRMWARE_ONLY "Build only firmware_lib (cross builds for MCUs)" OFF)
option(MALT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MALT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MALT_BUILD_TOOLS "Build the programs in estimator/" ON)
option(MALT_WERROR "Treat warnings in project code as errors" OFF)
option(MALT_GTEST_FROM_SOURCE "Build GoogleTest from /usr/src/googletest (cross builds)" OFF)
# For DEM studies on one's own workstation: every target compiled for this
# CPU (AVX2, FMA where it has them). Faster (docs/sim-performance.md), but
# the binaries may not run on another machine and the last bits of results
# differ from a generic build. Whole build, not one target: Eigen's alignment
# must agree across all objects.
option(MALT_NATIVE_ARCH "Compile for this machine's CPU (-march=native)" OFF)
if(MALT_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)  # install layout (packaging/), also read by firmware_lib
include(cmake/warnings.cmake)
include(cmake/link_closure.cmake)

add_subdirectory(firmware_lib)

if(NOT MALT_FIRMWARE_ONLY)
  if(MALT_BUILD_TOOLS)
    add_subdirectory(common)
    add_subdirectory(msgs)
    add_subdirectory(estimator)
    add_subdirectory(sim)
  endif()
  if(MALT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(MALT_BUILD_BENCH)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
      add_subdirectory(bench)
    else()
      message(STATUS "Google Benchmark not found: bench/ skipped")
    endif()
  endif()
endif()

# Install rules, the exported CMake package malt::malt, pkg-config, and the
# Debian packages (CPack); docs/packaging.md.
add_subdirectory(packaging)
