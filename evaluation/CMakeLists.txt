# Evaluation of real runs: the arena raster, composites, C and L on the floor.
topocover_add_library(topocover_evaluation SOURCES
  src/real_metrics.cc
  src/appearance_composite.cc
  src/path_shape.cc
)
target_link_libraries(topocover_evaluation
  PUBLIC topocover_core topocover_calibration topocover_gridworld ${OpenCV_LIBS})
