topocover_add_library(topocover_core SOURCES
  src/clearance.cc
  src/coverage_metrics.cc
  src/coverage_timeline.cc
  src/csv_table.cc
  src/error.cc
  src/heading.cc
  src/sensor_stencil.cc
  src/text_file.cc
)
