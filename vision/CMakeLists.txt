# Vision: the circle Hough detector, the tracker, the synthetic renderer.
topocover_add_library(topocover_vision SOURCES
  src/circle_hough.cc
  src/tracker.cc
  src/renderer.cc
  src/track_video.cc
  src/frame_prefetch.cc
  src/track_report.cc
  src/video_reader.cc
  src/image_file.cc
)
target_link_libraries(topocover_vision
  PUBLIC topocover_core topocover_calibration topocover_environment ${OpenCV_LIBS} nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::LIBAV fmt::fmt)
