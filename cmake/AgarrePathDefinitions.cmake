# agarre_path_definitions(<target> SOURCES <file>... DEFINITIONS <NAME=value>...)
#
# Gives compile definitions whose values are absolute paths of this clone (anything built from
# PROJECT_SOURCE_DIR, CMAKE_BINARY_DIR, AGARRE_BUILD_PLUGIN_DIR, AGARRE_MPEG7_DIR,
# CMAKE_INSTALL_FULL_*, $<TARGET_FILE:...>, ...) to the listed source files of <target> only,
# as their COMPILE_DEFINITIONS source-file property, never to the whole target.
#
# Why: the compiler cache (ccache, base_dir = the clone root; cmake/AgarreBuildTools.cmake)
# rewrites the absolute paths in -I and in the source and object arguments, so that a clone of
# the repository in another folder hits the entries an earlier build made; it hashes -D values
# as they are. A definition holding a path therefore makes its translation unit miss in every
# other clone. Put on a target with target_compile_definitions, it makes every TU of the target
# miss (and every consumer's, when PUBLIC); put on the one file that uses the macro, that one TU
# misses and the rest hit. So a path reaches the compiler only in the file that needs it, and
# other files ask that file for it (agarre::test::plugin_dir(), agarre::bench::plugin_dir()).
# Definitions without a path (BOOST_DLL_USE_STD_FS, relative paths) stay on their targets.
#
# Source-file properties belong to a directory: call it in the CMakeLists.txt that creates
# <target> (checked), after the target has its sources. Every target of that directory that
# compiles a listed file gets the definitions with it. Relative SOURCES are relative to the
# current source directory, as for add_executable. Each file must be a source of <target>; a
# definition the file already has is not added again, and one of the same name with another
# value is an error. Values may use generator expressions ($<TARGET_FILE:agarre>).
function(agarre_path_definitions TARGET)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;DEFINITIONS")
  set(usage "agarre_path_definitions(<target> SOURCES <file>... DEFINITIONS <NAME=value>...)")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "agarre_path_definitions(${TARGET}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}' "
                        "(usage: ${usage})")
  endif()
  if(NOT ARG_SOURCES OR NOT ARG_DEFINITIONS)
    message(FATAL_ERROR "agarre_path_definitions(${TARGET}): SOURCES and DEFINITIONS are both required "
                        "(usage: ${usage})")
  endif()
  if(NOT TARGET ${TARGET})
    message(FATAL_ERROR "agarre_path_definitions(${TARGET}): no target named '${TARGET}'; "
                        "call it after the add_executable/add_library that creates it")
  endif()
  get_target_property(aliased ${TARGET} ALIASED_TARGET)
  if(aliased)
    message(FATAL_ERROR "agarre_path_definitions(${TARGET}): '${TARGET}' is an alias; name the target itself ('${aliased}')")
  endif()
  get_target_property(target_dir ${TARGET} SOURCE_DIR)
  if(NOT target_dir STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    message(FATAL_ERROR "agarre_path_definitions(${TARGET}): called in ${CMAKE_CURRENT_SOURCE_DIR}, but the target "
                        "is created in ${target_dir}; source-file properties only reach the targets of the directory "
                        "that sets them, so call it in ${target_dir}/CMakeLists.txt")
  endif()

  # The target's sources as normalized absolute paths (entries with generator expressions skipped).
  get_target_property(target_sources ${TARGET} SOURCES)
  set(known)
  foreach(src IN LISTS target_sources)
    if(src MATCHES "\\$<")
      continue()
    endif()
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE abs)
    list(APPEND known "${abs}")
  endforeach()

  foreach(definition IN LISTS ARG_DEFINITIONS)
    if(NOT definition MATCHES "^[A-Za-z_][A-Za-z0-9_]*(=|$)")
      message(FATAL_ERROR "agarre_path_definitions(${TARGET}): '${definition}' is not a definition NAME=value")
    endif()
  endforeach()

  foreach(src IN LISTS ARG_SOURCES)
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE abs)
    if(NOT abs IN_LIST known)
      message(FATAL_ERROR "agarre_path_definitions(${TARGET}): '${src}' (${abs}) is not a source of ${TARGET}; "
                          "list only files the target compiles (its sources: ${target_sources})")
    endif()
    get_property(existing SOURCE "${abs}" PROPERTY COMPILE_DEFINITIONS)
    set(added)
    foreach(definition IN LISTS ARG_DEFINITIONS)
      if(definition IN_LIST existing)
        continue()
      endif()
      string(REGEX MATCH "^[A-Za-z_][A-Za-z0-9_]*" name "${definition}")
      foreach(other IN LISTS existing)
        if(other MATCHES "^${name}(=|$)")
          message(FATAL_ERROR "agarre_path_definitions(${TARGET}): ${src} already has '${other}' (set earlier in this "
                              "directory, maybe for another target compiling it); it cannot also have '${definition}'")
        endif()
      endforeach()
      list(APPEND added "${definition}")
    endforeach()
    if(added)
      set_property(SOURCE "${abs}" APPEND PROPERTY COMPILE_DEFINITIONS ${added})
    endif()
  endforeach()
endfunction()
