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
