topocover_add_library(topocover_core SOURCES
  src/clearance.cc
  src/coverage_goal.cc
  src/coverage_metrics.cc
  src/coverage_timeline.cc
  src/csv_table.cc
  src/error.cc
  src/heading.cc
  src/sensor_stencil.cc
  src/text_file.cc
)
configure_file(version/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/topocover/core/version.h @ONLY)
target_include_directories(topocover_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(topocover_core PUBLIC nlohmann_json::nlohmann_json)
