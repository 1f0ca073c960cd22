# GoogleTest suites. Labels: unit (fast, everywhere), reference (uses the
# long-double reference quadrature: host only), c_api.
if(MALT_GTEST_FROM_SOURCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set(MALT_GTEST_LIBS GTest::gtest GTest::gtest_main)
  if(NOT TARGET GTest::gtest)
    add_library(GTest::gtest ALIAS gtest)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
  set(MALT_GTEST_LIBS GTest::gtest GTest::gtest_main)
endif()
include(GoogleTest)

function(malt_test name)
  cmake_parse_arguments(T "" "LABEL;PROCESSORS" "SOURCES;LIBS" ${ARGN})
  if(NOT T_PROCESSORS)
    set(T_PROCESSORS 1)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} ${MALT_GTEST_LIBS})
  malt_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABEL}" PROCESSORS ${T_PROCESSORS} DISCOVERY_TIMEOUT 120)
endfunction()

malt_test(test_firmware_unit LABEL unit
  SOURCES firmware/test_punching.cpp firmware/test_geometry.cpp firmware/test_tip_correction.cpp
          firmware/test_interface_friction.cpp firmware/test_model.cpp firmware/test_validation.cpp
          firmware/test_stability.cpp firmware/test_quadrature_rules.cpp firmware/test_past_tip.cpp
  LIBS malt)
target_include_directories(test_firmware_unit PRIVATE ${PROJECT_SOURCE_DIR}/firmware_lib/src)

# The online soil identifier on synthetic runs (docs/identifier.md).
malt_test(test_identifier LABEL unit SOURCES firmware/test_identifier.cpp LIBS malt)

malt_test(test_firmware_reference LABEL reference
  SOURCES firmware/test_general_failure.cpp firmware/test_reference.cpp firmware/test_corners.cpp
          firmware/test_float_accuracy.cpp
  LIBS malt_reference)

# Allocation counting replaces global operator new/malloc: its own binary.
# AddressSanitizer interposes malloc itself, so these two tests are built in
# the unsanitized presets only (ci and default run them).
string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize=address" MALT_ASAN_AT)
if(MALT_ASAN_AT EQUAL -1)
  set(MALT_COUNT_ALLOCATIONS ON)
else()
  set(MALT_COUNT_ALLOCATIONS OFF)
  message(STATUS "AddressSanitizer build: the allocation-counting tests are left out (they replace malloc too)")
endif()
if(MALT_COUNT_ALLOCATIONS)
  malt_test(test_no_allocation LABEL unit SOURCES firmware/test_no_allocation.cpp LIBS malt)
  # The replaced operators pair malloc with free on purpose.
  target_compile_options(test_no_allocation PRIVATE -Wno-mismatched-new-delete)
endif()

# The C API from a C program (no GoogleTest).
add_executable(test_c_api firmware/test_c_api.c)
target_link_libraries(test_c_api PRIVATE malt m)
malt_warnings(test_c_api)
add_test(NAME c_api COMMAND test_c_api)
set_tests_properties(c_api PROPERTIES LABELS "unit;c_api")


# Helpers shared by the programs (common/): atomic file writes.
if(TARGET malt_files)
  malt_test(test_common LABEL unit SOURCES common/test_atomic_file.cpp LIBS malt_files)
endif()

# The guard that keeps the CAN node's links small (cmake/link_closure.cmake)
# passes a clean link closure and refuses each way of reaching a forbidden one.
add_test(NAME link_guard_refuses_forbidden_links
         COMMAND ${CMAKE_COMMAND} -DMALT_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake
                 -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/link_guard "-DGENERATOR=${CMAKE_GENERATOR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_link_guard.cmake)
set_tests_properties(link_guard_refuses_forbidden_links PROPERTIES LABELS unit TIMEOUT 120)

# CAN node: codec, DBC agreement, core behaviour, configuration.
if(TARGET malt_node_config)
  malt_test(test_can_node LABEL unit
    SOURCES can/test_can_codec.cpp can/test_dbc_agreement.cpp can/test_node_core.cpp can/test_node_config.cpp
          can/test_identifier_quantum.cpp can/test_node_identifier.cpp
    LIBS malt_node_config)
  target_include_directories(test_can_node PRIVATE ${PROJECT_SOURCE_DIR}/tests/firmware)
  target_compile_definitions(test_can_node PRIVATE MALT_DBC_PATH="${PROJECT_SOURCE_DIR}/msgs/can/malt_node.dbc"
                                                   MALT_EXAMPLE_CONFIG="${PROJECT_SOURCE_DIR}/config/node.example.toml")
  if(MALT_COUNT_ALLOCATIONS)
    malt_test(test_node_no_allocation LABEL unit SOURCES can/test_node_no_allocation.cpp LIBS malt_can)
    target_compile_options(test_node_no_allocation PRIVATE -Wno-mismatched-new-delete)
  endif()
endif()

# The real-SocketCAN test (qemu guest): input maker and judge run on the host.
if(TARGET malt_can_node)
  add_executable(node_scenario canvm/node_scenario.cpp)
  target_link_libraries(node_scenario PRIVATE malt_can)
  malt_warnings(node_scenario)
  add_test(NAME can_scenario_simulated COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/canvm/simulated_scenario.sh $<TARGET_FILE:node_scenario>)
  set_tests_properties(can_scenario_simulated PROPERTIES LABELS unit)
  # Real SocketCAN in a qemu guest (software emulation, ~15 s); 2,000 latency
  # round trips here, 10,000 in scripts/run_can_benchmarks.sh.
  add_test(NAME can_node_in_qemu_guest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/canvm/run_node_in_guest.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(can_node_in_qemu_guest PROPERTIES LABELS canvm TIMEOUT 600 ENVIRONMENT "LATENCY_FRAMES=2000"
                       RUN_SERIAL TRUE)
endif()

# Validation pipeline (needs the estimator programs' libraries).
if(TARGET malt_validate)
  malt_test(test_validation LABEL unit
    SOURCES estimator/test_regression.cpp estimator/test_event_log.cpp estimator/test_validator.cpp
            estimator/test_input_fields.cpp estimator/test_study_anova.cpp estimator/test_study.cpp
    LIBS malt_validate)
endif()

# `malt validate --publish` through the real command line (LCM file provider).
if(TARGET malt_cli)
  malt_test(test_validate_publish LABEL unit SOURCES estimator/test_validate_publish.cpp LIBS malt_validate)
  target_compile_definitions(test_validate_publish PRIVATE MALT_CLI_PATH="$<TARGET_FILE:malt_cli>")
  add_dependencies(test_validate_publish malt_cli)
  # `malt validate --study-report`: the files, and the errors of empty logs.
  malt_test(test_study_report_cli LABEL unit SOURCES estimator/test_study_report_cli.cpp LIBS malt_validate)
  target_compile_definitions(test_study_report_cli PRIVATE MALT_CLI_PATH="$<TARGET_FILE:malt_cli>")
  add_dependencies(test_study_report_cli malt_cli)
endif()

# Interop with LCM's stock tools (lcm-logplayer, lcm-logger), over UDP multicast
# with ttl=0 inside a private network namespace (unshare -n). Exit 77 = skipped
# (LCM tools missing or no network namespace available). RUN_SERIAL: the live
# path is timing-sensitive (LCM drops messages when a subscriber falls behind).
if(TARGET malt_cli)
  foreach(interop_test logplayer_to_live_validator live_stream_recorded_by_lcm_logger)
    add_test(NAME interop_${interop_test}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/${interop_test}.sh $<TARGET_FILE:malt_cli>)
    set_tests_properties(interop_${interop_test} PROPERTIES
      LABELS interop TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  endforeach()
endif()

# Replay of recorded bus and LCM logs through the node core.
if(TARGET malt_replay)
  malt_test(test_replay LABEL unit SOURCES replay/test_replay.cpp LIBS malt_replay)
  # Committed inputs replay to committed outputs, byte for byte.
  add_test(NAME replay_golden_outputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay/golden_replay.sh $<TARGET_FILE:malt_cli>)
  set_tests_properties(replay_golden_outputs PROPERTIES LABELS unit TIMEOUT 120)
endif()

# DEM simulator.
if(TARGET malt_sim_engine)
  malt_test(test_sim_unit LABEL unit
    SOURCES sim/test_contact_kernel.cpp sim/test_collisions.cpp sim/test_intruder_surface.cpp sim/test_world.cpp
    sim/test_partner_plan.cpp sim/test_pair_block.cpp sim/test_neighbor_list.cpp sim/test_wall_moments.cpp
    sim/test_walls.cpp sim/test_pinned_grains.cpp
    LIBS malt_sim_engine)
  malt_test(test_sim_analysis LABEL unit SOURCES sim/test_strain_rate.cpp sim/test_pile_slope.cpp
    sim/test_failure_mode.cpp LIBS malt_sim_analysis)
endif()
if(TARGET malt_sim_run)
  malt_test(test_sim_run LABEL unit SOURCES sim/test_scene_and_run.cpp sim/test_strain_rate_run.cpp
    sim/test_repose_scene.cpp LIBS malt_sim_run)
  # Whole sand piles (a few hundred grains, seconds each): dem.
  malt_test(test_repose_runs LABEL dem PROCESSORS 2 SOURCES sim/test_repose_runs.cpp LIBS malt_sim_run)
  target_compile_definitions(test_repose_runs PRIVATE MALT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/sim/data")
  # A whole DEM run (~9 s): label dem, run by the ci preset, not under sanitizers.
  # Whole runs use every core (OpenMP): PROCESSORS keeps ctest -j from
  # running anything beside them, since two OpenMP jobs on two cores spin
  # against each other (measured: 12 s + 14 s alone, 237 s each together).
  malt_test(test_dem_runs LABEL dem PROCESSORS 2 SOURCES sim/test_dem_runs.cpp LIBS malt_sim_run)
  target_compile_definitions(test_dem_runs PRIVATE MALT_SCENES_DIR="${PROJECT_SOURCE_DIR}/sim/scenes")
endif()
if(TARGET malt_sim_study)
  # Study files, their matrix, selection and refusals, the scenes they make.
  malt_test(test_sim_study LABEL unit SOURCES sim/test_study.cpp LIBS malt_sim_study)
endif()
if(TARGET malt_sim AND TARGET malt_sim_study)
  # A tiny study through the binary: interrupted, resumed, merged (dem).
  malt_test(test_study_runs LABEL dem PROCESSORS 2 SOURCES sim/test_study_runs.cpp LIBS malt_sim_study)
  target_compile_definitions(test_study_runs PRIVATE MALT_SIM_BINARY="$<TARGET_FILE:malt_sim>"
    MALT_STUDIES_DIR="${PROJECT_SOURCE_DIR}/sim/studies")
  add_dependencies(test_study_runs malt_sim)
  if(TARGET malt_cli)
    target_compile_definitions(test_study_runs PRIVATE MALT_CLI_BINARY="$<TARGET_FILE:malt_cli>")
    add_dependencies(test_study_runs malt_cli)
  endif()
endif()
if(TARGET malt_sim AND NOT CMAKE_CROSSCOMPILING)
  # malt-sim study --batch slurm: the scripts generated and checked, submit.sh
  # against a fake sbatch; then (real LIGGGHTS) every array task run as plain
  # bash, the merge, and --liggghts-select. ~20 s. Exit 77 = skipped (no liggghts).
  add_test(NAME study_batch_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/study_batch_cli.sh $<TARGET_FILE:malt_sim>
                   ${PROJECT_SOURCE_DIR}/sim/studies/ci_tiny.toml)
  set_tests_properties(study_batch_cli PROPERTIES LABELS liggghts PROCESSORS 2 TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
if(TARGET malt_identify)  # not in the firmware-only cross builds
  # `malt identify`'s inputs: candump and DEM LCM logs of known answer, bad lines named.
  malt_test(test_identify_input LABEL unit SOURCES estimator/test_identify_input.cpp LIBS malt_identify)
  target_include_directories(test_identify_input PRIVATE ${PROJECT_SOURCE_DIR}/tests/firmware)
endif()

if(TARGET malt_cli)  # `malt identify` on a CSV of known answer, bad rows named
  add_test(NAME identify_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/estimator/identify_cli.sh $<TARGET_FILE:malt_cli>
                                     ${CMAKE_CURRENT_BINARY_DIR}/identify_cli)
  set_tests_properties(identify_cli PROPERTIES LABELS unit TIMEOUT 60)
endif()
if(TARGET malt_sim AND TARGET malt_cli)
  add_test(NAME sim_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/sim_cli.sh $<TARGET_FILE:malt_sim>
                                $<TARGET_FILE:malt_cli>)
  set_tests_properties(sim_cli PROPERTIES LABELS dem PROCESSORS 2 TIMEOUT 300)  # whole runs: not under sanitizers
endif()
if(TARGET malt_sim)  # malt-sim calibrate on the tiny pile: three small piles
  add_test(NAME calibrate_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/calibrate_cli.sh $<TARGET_FILE:malt_sim>)
  set_tests_properties(calibrate_cli PROPERTIES LABELS dem PROCESSORS 2 TIMEOUT 300)
endif()

# DEM simulator output: intruder meshes (STL), VTK snapshots, LIGGGHTS deck.
if(TARGET malt_sim_io)
  malt_test(test_sim_io LABEL unit
    SOURCES sim/test_intruder_mesh.cpp sim/test_vtk_writer.cpp sim/test_liggghts_deck.cpp
            sim/test_liggghts_engine.cpp
    LIBS malt_sim_io)
  # The deck of a tiny scene through the real LIGGGHTS, one rank, a few
  # hundred steps. Exit 77 = skipped (no liggghts binary).
  if(TARGET malt-sim-deck)
    add_test(NAME liggghts_deck_runs
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_deck_runs.sh $<TARGET_FILE:malt-sim-deck>
                     ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_tiny_scene.toml $<TARGET_FILE:malt_sim>
                     $<TARGET_FILE:malt_cli>)
    set_tests_properties(liggghts_deck_runs PROPERTIES LABELS liggghts TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif()
  if(TARGET malt_sim AND TARGET malt_cli AND NOT CMAKE_CROSSCOMPILING)
    # malt-sim run --engine liggghts against a fake mpirun: refusal, install
    # hints, a short force file, LIGGGHTS's errors, SIGTERM (no LIGGGHTS needed).
    add_test(NAME liggghts_engine_cli
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_engine_cli.sh $<TARGET_FILE:malt_sim>
                     $<TARGET_FILE:malt_cli> ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_tiny_scene.toml)
    set_tests_properties(liggghts_engine_cli PROPERTIES LABELS unit TIMEOUT 120)
    # The tiny scene end to end through the real LIGGGHTS on 2 ranks: run.lcm,
    # samples.csv and the live stream, read by malt validate. Exit 77 = skipped.
    add_test(NAME liggghts_engine_runs
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_engine_runs.sh $<TARGET_FILE:malt_sim>
                     $<TARGET_FILE:malt_cli> ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_tiny_scene.toml)
    set_tests_properties(liggghts_engine_runs PROPERTIES LABELS liggghts PROCESSORS 2 TIMEOUT 300
                         SKIP_RETURN_CODE 77)
    # Interrupted with SIGTERM mid-penetration, then --resume from a restart file. Exit 77 = skipped.
    add_test(NAME liggghts_engine_resume
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_engine_resume.sh $<TARGET_FILE:malt_sim>
                     $<TARGET_FILE:malt_cli> ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_tiny_scene.toml)
    set_tests_properties(liggghts_engine_resume PROPERTIES LABELS liggghts TIMEOUT 300 SKIP_RETURN_CODE 77)
    # Both engines on the same three tiny beds: the engines differ by no more
    # than the seeds do (scripts/liggghts_cross_check.py --check). Exit 77 = skipped.
    add_test(NAME liggghts_cross_check
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_cross_check.sh $<TARGET_FILE:malt_sim>
                     $<TARGET_FILE:malt_cli> ${CMAKE_CURRENT_SOURCE_DIR}/sim/liggghts_tiny_scene.toml)
    set_tests_properties(liggghts_cross_check PROPERTIES LABELS liggghts TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif()
endif()

# Packaging (packaging/, docs/packaging.md), label package: examples/consumer
# built outside the tree against the dev component installed into a
# temporary prefix (CMake package and pkg-config), the Debian packages'
# names and contents (installing them is .ci/run's, as root), and the Python
# reader of the tools' LCM logs. Host builds without sanitizers only: an
# installed sanitized or cross-built library does not link into a plain
# host program.
if(NOT CMAKE_CROSSCOMPILING AND MALT_ASAN_AT EQUAL -1)
  add_test(NAME consumer_against_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_against_install.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(consumer_against_install PROPERTIES LABELS package TIMEOUT 300)
  if(TARGET malt_cli AND TARGET malt_sim)
    # cpack installs every component: after the whole build, as ctest runs.
    add_test(NAME debian_packages_contents
             COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_packages.sh ${CMAKE_BINARY_DIR})
    set_tests_properties(debian_packages_contents PROPERTIES LABELS package TIMEOUT 600)
    # Debian's python3, which python3-malt-rt installs for (and has matplotlib).
    find_program(MALT_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
    add_test(NAME python_maltlog COMMAND ${MALT_SYSTEM_PYTHON3} -m unittest -v test_maltlog
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_maltlog PROPERTIES LABELS "package;unit" TIMEOUT 120
      ENVIRONMENT "PYTHONPATH=${MALT_MSGS_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/msgs/python;MALT_CLI=$<TARGET_FILE:malt_cli>;MALT_REPLAY_DATA=${CMAKE_CURRENT_SOURCE_DIR}/replay/data;MALT_DOCS=${PROJECT_SOURCE_DIR}/docs;PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()

# The hostile-input suite (label hostile): tests/hostile/CMakeLists.txt, README.md.
add_subdirectory(hostile)
