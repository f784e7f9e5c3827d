# The environment format (docs/environment-format.md): its model, parser and writer,
# the arena in floor millimetres (the one conversion to walls and discs), and the
# embedded and random environments. Used by the simulator, the emulator, the
# renderer and the evaluation alike.
topocover_add_library(topocover_environment SOURCES
  src/environment_parser.cc
  src/environment_writer.cc
  src/arena.cc
  src/default_environment.cc
  src/random_environment.cc
  src/random_arena.cc
)
target_link_libraries(topocover_environment PUBLIC topocover_core nlohmann_json::nlohmann_json PRIVATE Boost::headers)
