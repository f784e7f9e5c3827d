# Fuzz targets, one per kind of input the suite reads (docs/fuzzing.md). In the
# ordinary build each is linked with a driver that replays its corpus (CTest label
# fuzz); with -DTOPOCOVER_FUZZ=ON (clang: scripts/fuzz.sh) with libFuzzer, the whole
# build instrumented and under AddressSanitizer and UndefinedBehaviorSanitizer.
set(fuzz_libs_environment topocover_environment)
set(fuzz_libs_khepera_reply topocover_khepera)
set(fuzz_libs_trial_log topocover_khepera)
set(fuzz_libs_run_json topocover_runs)
set(fuzz_libs_camera_yaml topocover_calibration)
set(fuzz_libs_csv topocover_calibration topocover_vision)
set(fuzz_libs_http topocover_local_server)
set(fuzz_libs_points_xml topocover_calibration)
set(fuzz_libs_map_yaml topocover_gridworld)
set(fuzz_libs_image_sequence topocover_vision)
foreach(target environment khepera_reply trial_log run_json camera_yaml csv http points_xml
               map_yaml image_sequence)
  if(TOPOCOVER_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cc replay_main.cc)
    add_test(NAME fuzz/${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    topocover_register_test(fuzz/${target} unit LABELS fuzz)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
  topocover_set_warnings(fuzz_${target})
endforeach()
