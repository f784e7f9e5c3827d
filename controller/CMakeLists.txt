# The controller sees the world only through topocover/controller/robot.h. It links
# core and nothing of the robots: a backend header cannot be included from here.
topocover_add_library(topocover_controller SOURCES
  src/random_bounce.cc
)
target_link_libraries(topocover_controller PUBLIC topocover_core)
