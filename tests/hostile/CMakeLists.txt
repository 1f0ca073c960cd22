# The hostile-input suite (issues 18 and 19): every case a careless or
# hostile user found (crashes, hangs, silent data loss, plausible wrong
# answers) as a regression test, ctest label `hostile`
# (ctest --preset ci -L hostile). Anyone can extend it: one file per kind of
# input, tests named for what they refuse, each failing before its fix.
#   modelcli_*: the model's inputs and the `malt` tool's arguments
#   inputs_*:   forged checkpoints and beds, scenes, replay timestamps and run
#               headers, the CAN node's configuration and command line.
#   files_*:    writing and reading files: devices, FIFOs and directories as
#               outputs and inputs, full disks, --resume's folder, one writer
#               per output directory, the VTK bound (docs/files.md).
# Shell tests exit 77 (skipped) where the machine cannot stage a case (a
# device node or a tmpfs needs root); tests/hostile/README.md says how to
# add a case.

# ---- modelcli_*: the model's inputs and the `malt` tool's arguments
# (issue 18 items 2 and 4, issue 19 items 8-10 and 11's model bullet).
if(TARGET malt_cli)
  # Every hostile value of `malt predict`, `synth`, `validate` through the
  # real program: refused with exit 2 and the allowed range, never a hang.
  add_test(NAME hostile_modelcli_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/modelcli_cli.sh $<TARGET_FILE:malt_cli>)
  set_tests_properties(hostile_modelcli_cli PROPERTIES LABELS hostile TIMEOUT 300)
  # One validation: the same message from the node's TOML, `malt predict`
  # and the C API; validate's "no runs" and "n/a".
  malt_test(hostile_modelcli LABEL hostile
    SOURCES modelcli_same_error.cpp modelcli_validate.cpp
    LIBS malt_node_config malt_validate)
  target_compile_definitions(hostile_modelcli PRIVATE MALT_CLI_PATH="$<TARGET_FILE:malt_cli>")
  add_dependencies(hostile_modelcli malt_cli)
endif()

# ---- inputs_*
if(TARGET malt_sim_run)
  malt_test(hostile_inputs_checkpoint LABEL hostile SOURCES inputs_checkpoint.cpp LIBS malt_sim_run)
  malt_test(hostile_inputs_scene LABEL hostile SOURCES inputs_scene.cpp LIBS malt_sim_run)
endif()
if(TARGET malt_replay)
  malt_test(hostile_inputs_replay LABEL hostile SOURCES inputs_replay.cpp LIBS malt_replay malt_node_config)
  target_compile_definitions(hostile_inputs_replay PRIVATE
                             MALT_REPLAY_DATA="${PROJECT_SOURCE_DIR}/tests/replay/data/inputs")
endif()
if(TARGET malt_node_config)
  malt_test(hostile_inputs_node_config LABEL hostile SOURCES inputs_node_config.cpp LIBS malt_node_config)
endif()
# The programs' own handling: exit statuses, messages, no hang (each case
# runs under `timeout`, so a regression fails instead of hanging ctest).
if(TARGET malt_cli AND TARGET malt_can_node AND TARGET malt_sim)
  add_test(NAME hostile_inputs_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inputs_cli.sh $<TARGET_FILE:malt_cli>
                   $<TARGET_FILE:malt_can_node> $<TARGET_FILE:malt_sim> ${PROJECT_SOURCE_DIR}/tests/replay/data/inputs)
  set_tests_properties(hostile_inputs_cli PROPERTIES LABELS hostile TIMEOUT 300)
endif()

# ---- files_*: writing and reading files (issue 19, items 1-5).
if(TARGET malt_files)
  malt_test(test_hostile_files LABEL hostile
    SOURCES files_writer.cpp files_reader.cpp files_output_directory.cpp
    LIBS malt_files)
endif()
if(TARGET malt_cli)
  add_test(NAME hostile_files_write_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_write_cli.sh $<TARGET_FILE:malt_cli>)
  add_test(NAME hostile_files_devices
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_devices.sh $<TARGET_FILE:malt_cli>)
  set_tests_properties(hostile_files_write_cli hostile_files_devices PROPERTIES
    LABELS hostile TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
if(TARGET malt_cli AND TARGET malt_sim AND TARGET malt_can_node AND TARGET malt-sim-deck)
  set(MALT_HOSTILE_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/data/files_tiny.toml)
  add_test(NAME hostile_files_read_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_read_cli.sh $<TARGET_FILE:malt_cli> $<TARGET_FILE:malt_sim>
                   $<TARGET_FILE:malt_can_node> $<TARGET_FILE:malt-sim-deck> ${MALT_HOSTILE_SCENE})
  set_tests_properties(hostile_files_read_cli PROPERTIES LABELS hostile TIMEOUT 300)
  # Whole (tiny) DEM runs: also label dem, so that the sanitizer preset leaves
  # them out like the other whole runs; PROCESSORS 2 as they (sim_cli).
  add_test(NAME hostile_files_sim_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_sim_cli.sh $<TARGET_FILE:malt_sim> ${MALT_HOSTILE_SCENE})
  add_test(NAME hostile_files_full_disk
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_full_disk.sh $<TARGET_FILE:malt_cli> $<TARGET_FILE:malt_sim>
                   ${MALT_HOSTILE_SCENE})
  set_tests_properties(hostile_files_sim_cli hostile_files_full_disk PROPERTIES
    LABELS "hostile;dem" PROCESSORS 2 TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
