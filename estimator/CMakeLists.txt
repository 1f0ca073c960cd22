# Programs around the estimator core: the `malt` command-line tool and the
# libraries it is built from.
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Boost.Math (header only) for the F distribution of the study ANOVA.
find_package(Boost 1.74 REQUIRED)

# malt_paper (the paper's Tables 1, 2 and 7) lives in msgs/paper/: the
# simulator's study runner needs the same tables and may not link estimator/.

# The model's input fields as files and command lines name them, and the
# one message a refused value gets (node configuration, `malt predict`).
add_library(malt_input_fields fields/input_fields.cpp)
target_include_directories(malt_input_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_input_fields PUBLIC malt)
malt_warnings(malt_input_fields)

# The validation pipeline: runs from LCM in, k and R² out.
add_library(malt_validate
  validate/run_collector.cpp validate/regression.cpp validate/validator.cpp
  validate/report.cpp validate/synthetic.cpp validate/sources.cpp validate/anova.cpp
  validate/study_anova.cpp validate/study.cpp validate/study_report.cpp)
target_include_directories(malt_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_validate PUBLIC malt_paper malt_input_fields malt_msgs malt_lcmlog malt_run_header Eigen3::Eigen Boost::headers)
malt_warnings(malt_validate)

# The CAN node: codec (scaling from the signal table that mirrors
# msgs/can/malt_node.dbc), the SocketCAN socket (Linux) and the pure node
# core. The real-time node links this, its configuration and LCM only
# (checked below).
add_library(malt_can can/signals.cpp can/codec.cpp can/ids.cpp can/dbc.cpp can/candump.cpp can/param_sequence.cpp
  can/socketcan.cpp node/node_core.cpp)
target_include_directories(malt_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_can PUBLIC malt)
malt_warnings(malt_can)

find_package(tomlplusplus QUIET)
add_library(malt_node_config node/node_config.cpp)
target_include_directories(malt_node_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(malt_node_config PUBLIC malt_can malt_input_fields malt_files)  # malt_files: input_file.hpp
if(TARGET tomlplusplus::tomlplusplus)
  target_link_libraries(malt_node_config PUBLIC tomlplusplus::tomlplusplus)
endif()
malt_warnings(malt_node_config)

find_package(nlohmann_json REQUIRED)
# Replay: recorded logs through the same node core, with a report.
add_library(malt_replay replay/replay_input.cpp replay/timeline.cpp replay/replay_engine.cpp replay/replay_report.cpp
  replay/replay_files.cpp replay/hil.cpp replay/latency.cpp)
target_include_directories(malt_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_replay PUBLIC malt_can malt_validate malt_lcmlog malt_run_header nlohmann_json::nlohmann_json)
malt_warnings(malt_replay)

# `malt identify`'s inputs: penetration samples from CSV, candump or DEM LCM
# logs, and the DEM bed they are set against.
add_library(malt_identify identify/penetration_input.cpp identify/bed_reference.cpp)
target_include_directories(malt_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_identify PUBLIC malt_can malt_validate malt_run_header malt_files)
malt_warnings(malt_identify)

add_library(malt_commands cli/predict.cpp cli/identify_command.cpp cli/model_options.cpp cli/number_option.cpp cli/validate_command.cpp cli/replay_command.cpp)
target_include_directories(malt_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_commands PUBLIC malt_validate malt_replay malt_identify malt_node_config malt_files CLI11::CLI11)
target_compile_definitions(malt_commands PRIVATE MALT_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
# Installed, the scripts are found from the program's own place (packaging/).
target_sources(malt_commands PRIVATE cli/scripts_dir.cpp)
file(RELATIVE_PATH malt_scripts_from_bindir /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_DATADIR}/malt/scripts)
target_compile_definitions(malt_commands PRIVATE MALT_SCRIPTS_FROM_BINDIR="${malt_scripts_from_bindir}")
malt_warnings(malt_commands)

add_executable(malt_cli cli/main.cpp)
set_target_properties(malt_cli PROPERTIES OUTPUT_NAME malt)
target_link_libraries(malt_cli PRIVATE malt_commands)
malt_warnings(malt_cli)

# The live node: SocketCAN driver around the core (Linux).
add_executable(malt_can_node node/node_main.cpp)
set_target_properties(malt_can_node PROPERTIES OUTPUT_NAME malt-can-node)
target_link_libraries(malt_can_node PRIVATE malt_node_config malt_msgs pthread)
malt_warnings(malt_can_node)
# It stays small and predictable: a link to any of these, direct or through
# another library, fails the configure step (tests/cmake checks the check).
malt_forbid_links(malt_can_node
  REASON "the real-time node is the CAN core, its configuration, SocketCAN and LCM: replay, validation, Eigen and JSON are the malt tool's"
  LIBRARIES malt_replay malt_validate malt_commands Eigen3::Eigen nlohmann_json::nlohmann_json)

# A test peer measuring DEPTH-in to FORCE-out latency over SocketCAN.
add_executable(malt_can_latency node/latency_probe.cpp)
set_target_properties(malt_can_latency PROPERTIES OUTPUT_NAME malt-can-latency)
target_link_libraries(malt_can_latency PRIVATE malt_can)
malt_warnings(malt_can_latency)
