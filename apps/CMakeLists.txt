set(TOPOCOVER_WEB_PAGES ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.html
                        ${CMAKE_CURRENT_SOURCE_DIR}/web/editor.html)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_pages.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_pages.cc
          -DNAMESPACE=topocover::cli "-DNAMES=kViewerHtml\;kEditorHtml"
          "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.html\;${CMAKE_CURRENT_SOURCE_DIR}/web/editor.html"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${TOPOCOVER_WEB_PAGES} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the browser pages")

# The browser views' local HTTP server (Boost.Beast), a library of its own so that
# tests can drive it.
add_library(topocover_local_server local_server.cc)
target_include_directories(topocover_local_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topocover_local_server PUBLIC topocover_core PRIVATE Boost::headers fmt::fmt)
topocover_set_warnings(topocover_local_server)

# A run's record (run.json), its builders from a simulator run and from a
# controller's belief, and the browser views of runs and environments.
add_library(topocover_run_record run_record.cc run_json.cc sim_job.cc report_html.cc
            ${CMAKE_CURRENT_BINARY_DIR}/web_pages.cc)
target_include_directories(topocover_run_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topocover_run_record
  PUBLIC topocover_controller topocover_gridworld topocover_core nlohmann_json::nlohmann_json
  PRIVATE topocover_evaluation Boost::headers)
topocover_set_warnings(topocover_run_record)

add_executable(topocover
  main.cc
  view_command.cc
  sim_command.cc
  compare_command.cc
  calibrate_command.cc
  floor_command.cc
  track_command.cc
  render_command.cc
  emulate_command.cc
  khepera_command.cc
  metrics_command.cc
  evaluate_command.cc
)
target_link_libraries(topocover PRIVATE topocover_run_record topocover_local_server topocover_evaluation topocover_khepera topocover_vision topocover_calibration topocover_gridworld topocover_controller topocover_core ${OpenCV_LIBS}
                                        CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
topocover_set_warnings(topocover)
