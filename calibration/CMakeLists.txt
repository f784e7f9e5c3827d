# Camera calibration: the camera model, OpenCV-compatible YAML, chessboard
# intrinsics and the floor plane, fitted with Ceres Solver (a private dependency:
# no Ceres type appears in the public headers).
topocover_add_library(topocover_calibration SOURCES
  src/camera_model.cc
  src/camera_yaml.cc
  src/chessboard.cc
  src/intrinsics.cc
  src/floor.cc
  src/floor_yaml.cc
  src/floor_uncertainty.cc
  src/rectify.cc
)
target_link_libraries(topocover_calibration
  PUBLIC topocover_core nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres ${OpenCV_LIBS} fmt::fmt pugixml::pugixml)
# rectify.h takes and returns cv::Mat: OpenCV core is public.
target_link_libraries(topocover_calibration PUBLIC opencv_core)
target_include_directories(topocover_calibration SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
