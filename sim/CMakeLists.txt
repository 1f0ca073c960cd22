# sim/: the DEM simulator of the paper's penetration experiments.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

add_library(malt_sim_engine
  engine/particles.cpp engine/effects.cpp engine/neighbor_list.cpp engine/partner_plan.cpp engine/world.cpp
  geometry/intruder_surface.cpp)
target_include_directories(malt_sim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_sim_engine PUBLIC malt Eigen3::Eigen OpenMP::OpenMP_CXX)  # malt: the shapes (malt/shape.hpp)
# -fno-math-errno: sqrt becomes one instruction (nothing here reads errno).
# -fno-trapping-math: the block kernel's branch-free selects may compute
# both sides (nothing here reads floating-point exception flags).
target_compile_options(malt_sim_engine PRIVATE -O3 -fno-math-errno -fno-trapping-math)
# No fused multiply-adds (GCC contracts a*b+c by default where the CPU has
# them: aarch64, -march=native): every build and every code path (the block
# kernel's vector body and its scalar tail, grain_contact) then rounds the
# same way, so results do not depend on the thread count, the build or the
# machine. PUBLIC: the tests compare the kernels bit for bit.
target_compile_options(malt_sim_engine PUBLIC -ffp-contract=off)
# The number type of the pair kernel's lanes and law (MALT_SIM_BLOCK_REAL)
# and of the neighbour lists' stored histories (MALT_SIM_LIST_REAL): double,
# or float to measure what single precision buys (docs/sim-performance.md,
# "Single precision": no speed here, and k moves). PUBLIC: every user of the
# engine's headers must see the same types. The tests assume double.
foreach(real MALT_SIM_BLOCK_REAL MALT_SIM_LIST_REAL)
  set(${real} double CACHE STRING "double, or float (an experiment)")
  set_property(CACHE ${real} PROPERTY STRINGS double float)
  if(NOT ${real} MATCHES "^(double|float)$")
    message(FATAL_ERROR "${real} is '${${real}}': double or float")
  endif()
  target_compile_definitions(malt_sim_engine PUBLIC ${real}=${${real}})
endforeach()
malt_warnings(malt_sim_engine)

# Analyses of a bed's state: the shear strain-rate field (Eq. 12-13) and
# the failure mode read from it (Sec. 3.1), the slope of a sand pile (Sec. 2.1.2).
add_library(malt_sim_analysis analysis/strain_rate.cpp analysis/pile_slope.cpp
  analysis/failure_mode.cpp)
target_include_directories(malt_sim_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_sim_analysis PUBLIC malt_sim_engine)
malt_warnings(malt_sim_analysis)

# Scene files (TOML), shared TOML reader in common/.
find_package(tomlplusplus REQUIRED)
add_library(malt_sim_scene scene/scene.cpp)
target_include_directories(malt_sim_scene PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(malt_sim_scene PUBLIC malt_sim_engine malt_files tomlplusplus::tomlplusplus)
malt_warnings(malt_sim_scene)

# Protocols (bed preparation, penetration), checkpoints, LCM messages and
# the run's event log (msgs/: shared with the estimator, which sim does not link).
add_library(malt_sim_run protocols/bed_analysis.cpp protocols/penetration_run.cpp protocols/bed_reuse.cpp
  protocols/strain_rate_probe.cpp protocols/repose_run.cpp io/checkpoint.cpp io/saved_run.cpp io/prepared_bed.cpp
  io/run_messages.cpp io/run_log.cpp io/live_stream.cpp io/liggghts_result.cpp io/strain_rate_output.cpp io/phase_costs_output.cpp io/repose_checkpoint.cpp io/repose_result.cpp)
target_include_directories(malt_sim_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json REQUIRED)
target_link_libraries(malt_sim_run PUBLIC malt_sim_scene malt_sim_analysis malt_sim_io malt_msgs malt_lcmlog
  PRIVATE nlohmann_json::nlohmann_json)
malt_warnings(malt_sim_run)

# Studies (malt-sim study): the study file and its matrix, the scenes made
# from the paper's Tables 1, 2 and 7 (malt_paper, in msgs/), the study's log.
add_library(malt_sim_study study/study_file.cpp study/study_plan.cpp study/study_log.cpp)
target_include_directories(malt_sim_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_sim_study PUBLIC malt_sim_run malt_paper)
malt_warnings(malt_sim_study)

# The command-line program.
find_package(CLI11 REQUIRED)
add_executable(malt_sim cli/main.cpp cli/sim_runner.cpp cli/import_liggghts.cpp cli/repose_runner.cpp
  cli/calibrate.cpp cli/run_folder.cpp cli/study_runner.cpp cli/study_batch.cpp cli/child_process.cpp
  cli/liggghts_runner.cpp)
set_target_properties(malt_sim PROPERTIES OUTPUT_NAME malt-sim)
target_link_libraries(malt_sim PRIVATE malt_sim_run malt_sim_io malt_sim_study CLI11::CLI11 tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json)
malt_warnings(malt_sim)

# Output meshes and snapshots (STL, legacy VTK) and the LIGGGHTS deck of a
# scene. Uses the Scene struct only (no TOML parsing): the engine suffices.
add_library(malt_sim_io geometry/intruder_mesh.cpp io/vtk_writer.cpp liggghts/deck_writer.cpp
  liggghts/liggghts_log.cpp liggghts/liggghts_resume.cpp)
target_include_directories(malt_sim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_sim_io PUBLIC malt_sim_engine malt_files)
malt_warnings(malt_sim_io)

# malt-sim-deck SCENE.toml OUTDIR: the LIGGGHTS deck of a scene file.
add_executable(malt-sim-deck liggghts/deck_main.cpp)
target_link_libraries(malt-sim-deck PRIVATE malt_sim_io malt_sim_scene)
malt_warnings(malt-sim-deck)

# What sim shares with the estimator lives in msgs/ and common/: linking an
# estimator library would also put all of estimator/ in sim's include path.
foreach(program malt_sim malt-sim-deck)
  malt_forbid_links(${program} REASON "sim shares code with the estimator through msgs/ and common/ only"
    LIBRARIES malt_validate malt_can malt_node_config malt_replay malt_commands)
endforeach()
