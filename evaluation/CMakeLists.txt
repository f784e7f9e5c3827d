# Evaluation of real runs: exact floor regions (GEOS), composites, C and L on the floor.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOS REQUIRED IMPORTED_TARGET geos)
topocover_add_library(topocover_evaluation SOURCES
  src/floor_region.cc
  src/camera_view.cc
  src/arena_floor.cc
  src/footprint.cc
  src/swept_region.cc
  src/real_metrics.cc
  src/appearance_composite.cc
  src/path_shape.cc
  src/image_path.cc
  src/intervals.cc
  src/same_run.cc
  src/evaluate_trial.cc
  src/evaluation_report.cc
  src/floor_timeline.cc
  src/evaluate_path.cc
  src/path_turns.cc
  src/floor_oracle.cc
)
target_link_libraries(topocover_evaluation
  PUBLIC topocover_core topocover_calibration topocover_environment topocover_vision
         nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE PkgConfig::GEOS fmt::fmt Boost::headers topocover_report)
