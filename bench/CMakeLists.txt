add_executable(bench_gridworld gridworld_bench.cc)
target_link_libraries(bench_gridworld PRIVATE topocover_gridworld benchmark::benchmark)
topocover_set_warnings(bench_gridworld)

add_executable(bench_controller controller_bench.cc)
target_link_libraries(bench_controller PRIVATE topocover_gridworld topocover_controller
                                               benchmark::benchmark)
target_compile_definitions(bench_controller PRIVATE
                           TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}")
topocover_set_warnings(bench_controller)

add_executable(bench_calibration calibration_bench.cc)
target_link_libraries(bench_calibration PRIVATE topocover_calibration ${OpenCV_LIBS}
                                                benchmark::benchmark)
target_compile_definitions(bench_calibration PRIVATE
                           TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}")
topocover_set_warnings(bench_calibration)

add_executable(bench_vision vision_bench.cc)
target_link_libraries(bench_vision PRIVATE topocover_vision benchmark::benchmark)
target_compile_definitions(bench_vision PRIVATE TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}")
topocover_set_warnings(bench_vision)

add_executable(bench_evaluation evaluation_bench.cc)
target_link_libraries(bench_evaluation PRIVATE topocover_evaluation topocover_vision
                                               benchmark::benchmark)
target_compile_definitions(bench_evaluation PRIVATE
                           TOPOCOVER_DATASETS_DIR="${TOPOCOVER_DATASETS_DIR}")
topocover_set_warnings(bench_evaluation)

add_executable(bench_floorsim floorsim_bench.cc)
target_link_libraries(bench_floorsim PRIVATE topocover_floorsim benchmark::benchmark)
topocover_set_warnings(bench_floorsim)
