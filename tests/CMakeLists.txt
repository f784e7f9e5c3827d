# Every test is of one kind, its CTest label too, and a tree builds the kinds in
# TOPOCOVER_TESTS (docs/building.md):
#   unit     the libraries' tests and the fuzz corpora replayed: what a sanitizer
#            tree runs (scripts/test.sh: build-asan/)
#   timed    tests against real-time deadlines (the Khepera link on the wall clock),
#            which code slowed down by a sanitizer would miss
#   command  tests that run the topocover command: its CLI, the browser pages,
#            batches, the sim traces and the regression trials
set(topocover_sanitizer_env
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp"
    # As scripts/fuzz.sh: images no larger than 64 Mpx (docs/fuzzing.md).
    "OPENCV_IO_MAX_IMAGE_PIXELS=67108864")
function(topocover_register_test name kind)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${kind};${ARG_LABELS}")
  if(TOPOCOVER_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${topocover_sanitizer_env}")
  endif()
endfunction()

# One test program per source file, named after it; CTest names mirror the
# modules (core/..., gridworld/..., apps/...). KIND is unit unless given.
function(topocover_add_test name source)
  cmake_parse_arguments(ARG "" "KIND" "LIBS;LABELS" ${ARGN})
  if(NOT ARG_KIND)
    set(ARG_KIND unit)
  endif()
  if(NOT ARG_KIND IN_LIST TOPOCOVER_TESTS)
    return()
  endif()
  string(REPLACE "/" "_" target "test_${name}")
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}"
    TOPOCOVER_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  if(ARG_KIND STREQUAL "command")
    target_compile_definitions(${target} PRIVATE TOPOCOVER_BINARY="$<TARGET_FILE:topocover>")
  endif()
  topocover_set_warnings(${target})
  add_test(NAME ${name} COMMAND ${target})
  topocover_register_test(${name} ${ARG_KIND} LABELS ${ARG_LABELS})
endfunction()

topocover_add_test(core/coverage_metrics core/coverage_metrics_test.cc LIBS topocover_core)
topocover_add_test(core/heading core/heading_test.cc LIBS topocover_core)
topocover_add_test(core/coverage_timeline core/coverage_timeline_test.cc LIBS topocover_core)
topocover_add_test(core/csv_table core/csv_table_test.cc LIBS topocover_core)
topocover_add_test(core/text_file core/text_file_test.cc LIBS topocover_core)
topocover_add_test(core/json_text core/json_text_test.cc LIBS topocover_core)
topocover_add_test(core/geometry core/geometry_test.cc LIBS topocover_core)
topocover_add_test(core/sensor_stencil core/sensor_stencil_test.cc LIBS topocover_core)
topocover_add_test(controller/random_bounce controller/random_bounce_test.cc
                   LIBS topocover_gridworld topocover_controller)
topocover_add_test(controller/topological_map controller/topological_map_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/free_space_belief controller/free_space_belief_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/landmark_detection controller/landmark_detection_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/safe_path controller/safe_path_test.cc LIBS topocover_controller)
topocover_add_test(controller/topological_coverage controller/topological_coverage_test.cc
                   LIBS topocover_gridworld topocover_controller)
topocover_add_test(controller/floor_motion controller/floor_motion_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/floor_motion_sides controller/floor_motion_sides_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/floor_join controller/floor_join_test.cc
                   LIBS topocover_controller)
topocover_add_test(controller/run_loop controller/run_loop_test.cc
                   LIBS topocover_robot_interface)
topocover_add_test(controller/random_environments controller/random_environments_test.cc
                   LIBS topocover_gridworld topocover_controller)
# The controller's sim traces, byte for byte against the recorded set
# (scripts/sim-traces.sh; `--record` when a change of behaviour is meant).
if("command" IN_LIST TOPOCOVER_TESTS)
  add_test(NAME controller/sim_traces
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/sim-traces.sh $<TARGET_FILE:topocover>)
  topocover_register_test(controller/sim_traces command LABELS regression)
  set_tests_properties(controller/sim_traces PROPERTIES TIMEOUT 600)
endif()
topocover_add_test(environment/parser environment/environment_parser_test.cc
                   LIBS topocover_environment)
topocover_add_test(environment/random_arena environment/random_arena_test.cc LIBS topocover_environment)
topocover_add_test(environment/writer environment/environment_writer_test.cc
                   LIBS topocover_environment)
topocover_add_test(gridworld/rasterize gridworld/rasterize_test.cc LIBS topocover_gridworld)
topocover_add_test(gridworld/occupancy_image gridworld/occupancy_image_test.cc
                   LIBS topocover_gridworld ${OpenCV_LIBS})
topocover_add_test(gridworld/grid_world gridworld/grid_world_test.cc LIBS topocover_gridworld)
topocover_add_test(gridworld/sector_stencil gridworld/sector_stencil_test.cc
                   LIBS topocover_gridworld)
topocover_add_test(gridworld/sim_robot gridworld/sim_robot_test.cc LIBS topocover_gridworld)
topocover_add_test(gridworld/coverage_stats gridworld/coverage_stats_test.cc
                   LIBS topocover_gridworld)
topocover_add_test(gridworld/datasets gridworld/datasets_test.cc LIBS topocover_gridworld)
topocover_add_test(apps/local_server apps/local_server_test.cc
                   LIBS topocover_local_server Boost::headers)
topocover_add_test(apps/sim_cli apps/sim_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/floor_sim_cli apps/floor_sim_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/arenas apps/arenas_cli_test.cc LIBS topocover_core nlohmann_json::nlohmann_json
                   LABELS arenas KIND command)
topocover_add_test(apps/run_record apps/run_record_test.cc LIBS topocover_runs)
topocover_add_test(apps/run_comparison apps/run_comparison_test.cc LIBS topocover_runs)
topocover_add_test(apps/batch_cli apps/batch_cli_test.cc LIBS nlohmann_json::nlohmann_json
                   LABELS batch KIND command)
topocover_add_test(apps/compare_cli apps/compare_cli_test.cc
                   LIBS nlohmann_json::nlohmann_json fmt::fmt KIND command)
topocover_add_test(apps/gnuplot_figure apps/gnuplot_figure_test.cc
                   LIBS topocover_runs ${OpenCV_LIBS})

topocover_add_test(calibration/intrinsics calibration/intrinsics_test.cc
                   LIBS topocover_calibration ${OpenCV_LIBS})
topocover_add_test(calibration/camera_yaml calibration/camera_yaml_test.cc
                   LIBS topocover_calibration)
topocover_add_test(calibration/floor calibration/floor_test.cc
                   LIBS topocover_calibration ${OpenCV_LIBS})
topocover_add_test(calibration/rectify calibration/rectify_test.cc
                   LIBS topocover_calibration ${OpenCV_LIBS})
topocover_add_test(apps/calibrate_cli apps/calibrate_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(vision/circle_hough vision/circle_hough_test.cc LIBS topocover_vision)
topocover_add_test(vision/track_video vision/track_video_test.cc LIBS topocover_vision)
topocover_add_test(vision/cluttered_floor vision/cluttered_floor_test.cc LIBS topocover_vision)
topocover_add_test(vision/video_reader vision/video_reader_test.cc LIBS topocover_vision)
topocover_add_test(floorsim/fan_caster floorsim/fan_caster_test.cc LIBS topocover_floorsim)
topocover_add_test(floorsim/sensor_models floorsim/sensor_models_test.cc LIBS topocover_floorsim)
topocover_add_test(floorsim/floor_robot floorsim/floor_robot_test.cc LIBS topocover_floorsim)
topocover_add_test(floorsim/landmark_harness floorsim/landmark_harness_test.cc LIBS topocover_floorsim)
topocover_add_test(khepera/protocol khepera/protocol_test.cc LIBS topocover_khepera)
topocover_add_test(khepera/khepera_model khepera/khepera_model_test.cc LIBS topocover_khepera)
topocover_add_test(khepera/emulator khepera/emulator_test.cc LIBS topocover_khepera)
topocover_add_test(khepera/serial_transport khepera/serial_transport_test.cc LIBS topocover_khepera KIND timed)
topocover_add_test(khepera/trial_log khepera/trial_log_test.cc LIBS topocover_khepera)
topocover_add_test(khepera/khepera_robot khepera/khepera_robot_test.cc LIBS topocover_khepera KIND timed)
topocover_add_test(evaluation/floor_geometry evaluation/floor_geometry_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/real_metrics evaluation/real_metrics_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/floor_oracle evaluation/floor_oracle_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/path_shape evaluation/path_shape_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/path_turns evaluation/path_turns_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/floor_timeline evaluation/floor_timeline_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/appearance_composite evaluation/appearance_composite_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(evaluation/same_run evaluation/same_run_test.cc LIBS topocover_evaluation)
topocover_add_test(evaluation/intervals evaluation/intervals_test.cc
                   LIBS topocover_evaluation)
topocover_add_test(apps/metrics_cli apps/metrics_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/floor_oracle_cli apps/floor_oracle_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/evaluate_cli apps/evaluate_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/fidelity apps/fidelity_cli_test.cc LIBS nlohmann_json::nlohmann_json
                   LABELS fidelity KIND command)
topocover_add_test(apps/intervals apps/intervals_cli_test.cc
                   LIBS nlohmann_json::nlohmann_json topocover_calibration LABELS fidelity KIND command)
topocover_add_test(apps/crash_safe apps/crash_safe_cli_test.cc
                   LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS} KIND command)
topocover_add_test(apps/view_cli apps/view_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/track_cli apps/track_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
topocover_add_test(apps/khepera_cli apps/khepera_cli_test.cc LIBS nlohmann_json::nlohmann_json KIND command)
# RUN_SERIAL: the emulator runs 10 times faster than real time, so a test beside it
# that loads both cores would stretch its replies past the deadlines.
if("command" IN_LIST TOPOCOVER_TESTS)
  set_tests_properties(apps/khepera_cli PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

  # Browser tests: Debian's chromium driven headless by playwright-core, which
  # scripts/setup.sh installs from the npm registry into build/web-tools.
  find_program(TOPOCOVER_NODE node)
  find_program(TOPOCOVER_CHROMIUM NAMES chromium chromium-browser)
  if(TOPOCOVER_NODE AND TOPOCOVER_CHROMIUM)
    foreach(page viewer editor evaluation_report monitor)
      add_test(NAME web/${page}
               COMMAND ${TOPOCOVER_NODE} --test --test-reporter=spec
                       ${CMAKE_CURRENT_SOURCE_DIR}/web/${page}.test.mjs)
      set_tests_properties(web/${page} PROPERTIES
        LABELS "command;browser"
        TIMEOUT 300
        ENVIRONMENT "TOPOCOVER_BINARY=$<TARGET_FILE:topocover>;TOPOCOVER_DATASETS_DIR=${TOPOCOVER_DATASETS_DIR};TOPOCOVER_CHROMIUM=${TOPOCOVER_CHROMIUM};TOPOCOVER_NODE_MODULES=${CMAKE_BINARY_DIR}/web-tools/node_modules;TOPOCOVER_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/web-out")
    endforeach()
    # Emulated trials, timed: not beside the other trials (apps/khepera_cli).
    set_tests_properties(web/monitor PROPERTIES RUN_SERIAL TRUE)
  else()
    message(WARNING "Browser tests are not registered: node or chromium is missing "
                    "(scripts/setup.sh installs them).")
  endif()

  # The batch manifest as a Snakemake workflow (workflow/Snakefile), against a local batch.
  add_test(NAME batch/snakemake
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/snakemake_test.sh $<TARGET_FILE:topocover>
                   ${TOPOCOVER_DATASETS_DIR} ${CMAKE_SOURCE_DIR}/workflow)
  set_tests_properties(batch/snakemake PROPERTIES LABELS "command;batch" TIMEOUT 300)
  add_test(NAME batch/slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_test.sh $<TARGET_FILE:topocover>
                   ${TOPOCOVER_DATASETS_DIR} ${CMAKE_SOURCE_DIR}/workflow)
  set_tests_properties(batch/slurm PROPERTIES LABELS "command;cluster" TIMEOUT 700 SKIP_RETURN_CODE 77)

  # The regression trials (datasets/trials/manifest.json), one CTest each so they run
  # in parallel; label `regression` (scripts/test.sh -L regression runs them alone).
  add_executable(test_regression_trials regression/trials_test.cc)
  target_link_libraries(test_regression_trials PRIVATE nlohmann_json::nlohmann_json
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_regression_trials PRIVATE
    TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}"
    TOPOCOVER_BINARY="$<TARGET_FILE:topocover>")
  topocover_set_warnings(test_regression_trials)
  foreach(trial box_cylinder two_rooms pillars l_shape diagonal)
    add_test(NAME regression/${trial} COMMAND test_regression_trials
             --gtest_filter=Datasets/Trial.TheVideoGivesTheExpectedCAndL/${trial})
    set_tests_properties(regression/${trial} PROPERTIES LABELS "command;regression" TIMEOUT 600)
  endforeach()
  add_test(NAME regression/manifest COMMAND test_regression_trials
           --gtest_filter=TrialManifest.*)
  set_tests_properties(regression/manifest PROPERTIES LABELS "command;regression")
endif()

# The fuzz targets' corpora replayed (libFuzzer runs: scripts/fuzz.sh).
if(NOT TOPOCOVER_FUZZ AND "unit" IN_LIST TOPOCOVER_TESTS)
  add_subdirectory(fuzz)
endif()
