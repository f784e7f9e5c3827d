topocover_add_library(topocover_gridworld SOURCES
  src/occupancy_image.cc
  src/rasterize.cc
  src/world_source.cc
  src/grid_world.cc
  src/sector_stencil.cc
  src/sim_robot.cc
  src/coverage_stats.cc
  src/simulation.cc
  src/world_image.cc
  src/map_image.cc
  src/png_file.cc
)
target_link_libraries(topocover_gridworld
  PUBLIC topocover_core topocover_environment topocover_robot_interface
  PRIVATE ${OpenCV_LIBS} yaml-cpp)
target_include_directories(topocover_gridworld SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
