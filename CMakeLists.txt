cmake_minimum_required(VERSION 3.25)
project(topocover VERSION 0.1.0 LANGUAGES CXX)

# Every option here has its default in place; see docs/building.md.
option(TOPOCOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOPOCOVER_BUILD_TESTS "Build the GoogleTest suites and register them with CTest" ON)
# Which tests a tree builds, a list of kinds (tests/CMakeLists.txt, docs/building.md):
# unit (the libraries' tests, the fuzz corpora replayed), timed (against real-time
# deadlines) and command (the topocover command, its pages, batches, regression trials).
set(TOPOCOVER_TESTS "unit;timed;command" CACHE STRING "The kinds of tests to build: unit, timed, command")
option(TOPOCOVER_BUILD_COMMAND "Build the topocover command" ON)
option(TOPOCOVER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TOPOCOVER_WERROR "Treat compiler warnings as errors" OFF)
option(TOPOCOVER_FUZZ "Build the fuzz targets with libFuzzer, everything instrumented (clang; scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TopocoverWarnings)

if(TOPOCOVER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
foreach(kind IN LISTS TOPOCOVER_TESTS)
  if(NOT kind MATCHES "^(unit|timed|command)$")
    message(FATAL_ERROR "TOPOCOVER_TESTS: '${kind}' is not a kind of test (unit, timed, command)")
  endif()
endforeach()
if("command" IN_LIST TOPOCOVER_TESTS AND TOPOCOVER_BUILD_TESTS AND NOT TOPOCOVER_BUILD_COMMAND)
  message(FATAL_ERROR "TOPOCOVER_TESTS has command, which needs TOPOCOVER_BUILD_COMMAND=ON")
endif()
if(TOPOCOVER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Third-party packages, all from Debian 12 (scripts/debian-packages.txt).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(Ceres 2 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
# FFmpeg's libraries (the ones OpenCV's video I/O is built on), for reading video
# frames as luma without a colour conversion.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# Where the project's datasets live, compiled into tests and tools that need them.
set(TOPOCOVER_DATASETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/datasets)

add_subdirectory(core)
add_subdirectory(report)
add_subdirectory(environment)
add_subdirectory(controller)
add_subdirectory(robots/gridworld)
add_subdirectory(robots/floorsim)
add_subdirectory(robots/khepera)
add_subdirectory(calibration)
add_subdirectory(vision)
add_subdirectory(evaluation)
add_subdirectory(apps)

if(TOPOCOVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TOPOCOVER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TOPOCOVER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
