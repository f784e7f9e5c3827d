# topocover_set_warnings(target): the project's warning set on one of its own targets.
function(topocover_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wold-style-cast)
  if(TOPOCOVER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# topocover_add_library(name SOURCES ...): a module library with include/ public.
function(topocover_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  topocover_set_warnings(${name})
endfunction()

# topocover_embed_text(OUTPUT file.cc NAMESPACE ns NAMES kA kB FILES a b COMMENT text):
# a C++ source defining one std::string_view per file, holding its text
# (cmake/EmbedText.cmake), rebuilt when a file changes.
function(topocover_embed_text)
  cmake_parse_arguments(ARG "" "OUTPUT;NAMESPACE;COMMENT" "NAMES;FILES" ${ARGN})
  string(REPLACE ";" "\\;" names "${ARG_NAMES}")
  string(REPLACE ";" "\\;" files "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUTPUT} -DNAMESPACE=${ARG_NAMESPACE}
            "-DNAMES=${names}" "-DFILES=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${ARG_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "${ARG_COMMENT}")
endfunction()
