# The Khepera: its serial protocol (pure functions), the pty emulator. Uses core.
topocover_add_library(topocover_khepera SOURCES
  src/protocol.cc
  src/khepera_model.cc
  src/emulator.cc
  src/serial_transport.cc
  src/khepera_robot.cc
  src/trial_log.cc
  src/khepera_arena.cc
)
target_link_libraries(topocover_khepera PUBLIC topocover_core topocover_environment topocover_robot_interface topocover_floorsim)
find_package(Threads REQUIRED)
target_link_libraries(topocover_khepera PUBLIC Threads::Threads)
target_link_libraries(topocover_khepera PUBLIC nlohmann_json::nlohmann_json PRIVATE Boost::headers fmt::fmt)
