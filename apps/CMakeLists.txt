add_executable(topocover
  main.cc
  sim_command.cc
  run_json.cc
  compare_command.cc
  calibrate_command.cc
  floor_command.cc
  track_command.cc
  emulate_command.cc
  metrics_command.cc
  evaluate_command.cc
)
target_link_libraries(topocover PRIVATE topocover_evaluation topocover_khepera topocover_vision topocover_calibration topocover_gridworld topocover_controller topocover_core ${OpenCV_LIBS}
                                        CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
topocover_set_warnings(topocover)
