# agarre_add_algorithm_library(<target> ALIAS <name> SOURCES src... [PUBLIC libs...] [PRIVATE libs...])
# A framework-free static library of thesis algorithms (docs/design-decisions.md, "Algorithms are libraries, plugins are thin":
# plugins are thin), linked into plugins. Its public headers are in include/ beside the
# CMakeLists, its private ones in src/; it is available as agarre::<name>.
# Built as plugins need it: position-independent; hidden visibility and, with g++,
# -fno-gnu-unique, so that it brings no exported or STB_GNU_UNIQUE symbols into a plugin
# (either keeps a plugin mapped after dlclose(); docs/platform-notes.md, "Plugin loading and unloading").
function(agarre_add_algorithm_library TARGET)
  cmake_parse_arguments(ARG "" "ALIAS" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_SOURCES OR NOT ARG_ALIAS)
    message(FATAL_ERROR "agarre_add_algorithm_library(${TARGET}): SOURCES and ALIAS are required")
  endif()
  add_library(${TARGET} STATIC ${ARG_SOURCES})
  add_library(agarre::${ARG_ALIAS} ALIAS ${TARGET})
  target_include_directories(${TARGET}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${TARGET} PUBLIC cxx_std_20)
  target_link_libraries(${TARGET} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  set_target_properties(${TARGET} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${TARGET} PRIVATE -fno-gnu-unique)
  endif()
  agarre_set_warnings(${TARGET})
endfunction()
