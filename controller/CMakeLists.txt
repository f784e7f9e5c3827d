# The controller sees the world only through topocover/controller/robot.h. It links
# core and nothing of the robots: a backend header cannot be included from here.
topocover_add_library(topocover_controller SOURCES
  src/random_bounce.cc
  src/topological_map.cc
  src/landmark_detection.cc
  src/safe_path.cc
  src/free_space_belief.cc
  src/topological_coverage.cc
  src/boustrophedon_oracle.cc
)
target_link_libraries(topocover_controller PUBLIC topocover_core)
target_link_libraries(topocover_controller PRIVATE Boost::headers)
