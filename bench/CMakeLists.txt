# Benchmarks (see bench/README.md). Only added when find_package(benchmark)
# succeeds (top-level CMakeLists.txt).
find_package(Threads REQUIRED)

add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE malt malt_reference benchmark::benchmark Threads::Threads)
malt_warnings(bench_accuracy)

# Recorded in the JSON context so docs/accuracy.md can state how it was built.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _malt_bench_config)
target_compile_definitions(bench_accuracy PRIVATE
  MALT_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  MALT_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  MALT_BENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_malt_bench_config}}")

# Online identifier: ns per update() and per estimate() (bench_identifier.cpp).
add_executable(bench_identifier bench_identifier.cpp)
target_link_libraries(bench_identifier PRIVATE malt benchmark::benchmark Threads::Threads)
malt_warnings(bench_identifier)

# Node core: processing time per DEPTH frame (p50/p99), a plain program.
if(TARGET malt_can)
  add_executable(node_frame_time node_frame_time.cpp)
  target_link_libraries(node_frame_time PRIVATE malt_can)
  malt_warnings(node_frame_time)
endif()

# DEM engine: cost of each effect and throughput on a fixed bed (a plain program).
if(TARGET malt_sim_run)
  add_library(malt_bench_bed STATIC bench_bed.cpp)
  target_include_directories(malt_bench_bed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(malt_bench_bed PUBLIC malt_sim_run)
  malt_warnings(malt_bench_bed)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE malt_bench_bed)
  malt_warnings(bench_sim)
  # What the strain-rate probe (issue 14) adds to a step.
  add_executable(bench_strain_rate bench_strain_rate.cpp)
  target_link_libraries(bench_strain_rate PRIVATE malt_bench_bed)
  malt_warnings(bench_strain_rate)
  if(MALT_BUILD_TESTS)  # a few steps of a tiny bed: the program works, no time is asserted
    add_test(NAME bench_sim_smoke COMMAND bash ${PROJECT_SOURCE_DIR}/tests/sim/bench_sim_smoke.sh $<TARGET_FILE:bench_sim>)
    set_tests_properties(bench_sim_smoke PROPERTIES LABELS dem PROCESSORS 2 TIMEOUT 300)
  endif()
endif()
