topocover_add_library(topocover_core SOURCES
  src/coverage_metrics.cc
  src/error.cc
  src/heading.cc
  src/sensor_stencil.cc
)
