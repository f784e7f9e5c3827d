# The continuous floor: its world of segments and discs, range sensor models (laser,
# sonar, infra-red, ideal sectors), a disc robot implementing the robot interface.
topocover_add_library(topocover_floorsim SOURCES
  src/floor_world.cc
  src/fan_caster.cc
  src/range_sensor_model.cc
  src/laser_model.cc
  src/sonar_model.cc
  src/infrared_model.cc
  src/ideal_sector_model.cc
  src/floor_robot.cc
  src/landmark_harness.cc
)
target_link_libraries(topocover_floorsim
  PUBLIC topocover_core topocover_environment topocover_robot_interface
  PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt Boost::headers)
