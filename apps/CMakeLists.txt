topocover_embed_text(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_pages.cc
  NAMESPACE topocover::cli
  NAMES kViewerHtml kEditorHtml kMonitorHtml
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/web/editor.html
        ${CMAKE_CURRENT_SOURCE_DIR}/web/monitor.html
  COMMENT "Embedding the browser pages")

# The browser views' local HTTP server (Boost.Beast), a library of its own so that
# tests can drive it.
add_library(topocover_local_server local_server.cc)
target_include_directories(topocover_local_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topocover_local_server PUBLIC topocover_core PRIVATE Boost::headers fmt::fmt)
topocover_set_warnings(topocover_local_server)

# The commands' pipelines as library calls: a simulator run, a Khepera trial, the
# planner sweep; a run's record (run.json) and its browser views; figures drawn by
# gnuplot.
add_library(topocover_runs run_record.cc run_json.cc sim_job.cc khepera_trial.cc floor_sim.cc
            trial_monitor.cc batch.cc batch_manifest.cc batch_kinds.cc batch_table.cc
            planner_sweep.cc run_comparison.cc gnuplot_figure.cc report_html.cc
            ${CMAKE_CURRENT_BINARY_DIR}/web_pages.cc)
target_include_directories(topocover_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topocover_runs
  PUBLIC topocover_controller topocover_gridworld topocover_khepera topocover_floorsim topocover_evaluation
         topocover_local_server topocover_report topocover_core nlohmann_json::nlohmann_json
  PRIVATE topocover_environment yaml-cpp CLI11::CLI11 Boost::headers
          fmt::fmt)
topocover_set_warnings(topocover_runs)

if(NOT TOPOCOVER_BUILD_COMMAND)
  return()
endif()
add_executable(topocover
  main.cc
  view_command.cc
  edit_command.cc
  env_command.cc
  landmarks_command.cc
  batch_command.cc
  sim_command.cc
  compare_command.cc
  calibrate_command.cc
  floor_command.cc
  track_command.cc
  render_command.cc
  emulate_command.cc
  khepera_command.cc
  metrics_command.cc
  oracle_command.cc
  evaluate_command.cc
)
target_link_libraries(topocover PRIVATE topocover_runs topocover_local_server topocover_evaluation topocover_khepera topocover_vision topocover_calibration topocover_gridworld topocover_controller topocover_core ${OpenCV_LIBS}
                                        CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
topocover_set_warnings(topocover)
