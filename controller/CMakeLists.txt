# The robot and planner interfaces and the run loop over them (interface/): what a
# robot backend implements and a runner drives. Backends link this target, not the
# controller.
add_library(topocover_robot_interface interface/run_loop.cc)
target_include_directories(topocover_robot_interface
                           PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/interface)
target_link_libraries(topocover_robot_interface PUBLIC topocover_core)
topocover_set_warnings(topocover_robot_interface)

# The controller sees the world only through those interfaces. It links core and
# nothing of the robots: a backend header cannot be included from here.
topocover_add_library(topocover_controller SOURCES
  src/random_bounce.cc
  src/topological_map.cc
  src/landmark_detection.cc
  src/safe_path.cc
  src/free_space_belief.cc
  src/coverage_log.cc
  src/path_parts.cc
  src/cell_lattice.cc
  src/coverage_map.cc
  src/travel.cc
  src/topological_coverage.cc
  src/grid_motion.cc
  src/floor_motion.cc
  src/floor_sensing.cc
  src/floor_lattice.cc
  src/floor_approach.cc
  src/floor_bypass.cc
  src/floor_wall_follow.cc
  src/floor_join.cc
  src/floor_band_pass.cc
  src/boustrophedon_oracle.cc
  src/planner_factory.cc
)
target_link_libraries(topocover_controller PUBLIC topocover_core topocover_robot_interface)
target_link_libraries(topocover_controller PRIVATE Boost::headers)
