# agarre_add_plugin(NAME SOURCES src... [LINK libs...] [NO_INSTALL] [ALLOW_UNDEFINED])
# Builds a plugin library NAME.so that the agarre host loads at run time. Works in tree
# and, through find_package(agarre), out of tree.
function(agarre_add_plugin NAME)
  cmake_parse_arguments(ARG "NO_INSTALL;ALLOW_UNDEFINED" "OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "agarre_add_plugin(${NAME}): no SOURCES given")
  endif()
  add_library(${NAME} MODULE ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE agarre::framework ${ARG_LINK})
  set_target_properties(${NAME} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED AGARRE_BUILD_PLUGIN_DIR)
    set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AGARRE_BUILD_PLUGIN_DIR})
  endif()
  # Without this g++ marks some symbols STB_GNU_UNIQUE and dlclose() never unmaps the
  # library, so a rebuilt plugin could not be reloaded (docs/platform-notes.md, "Plugin loading and unloading").
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${NAME} PRIVATE -fno-gnu-unique)
  endif()
  # Export only the two symbols the host looks up. Hidden visibility does not hide the
  # instantiations of templates of namespace std (libstdc++ declares it with default
  # visibility), nor the symbols of static libraries linked in; a library loaded later that
  # binds one of them and is itself never unloaded pins the plugin in memory (libgdal,
  # loaded by OpenCV's imgcodecs, binds the plugin's copy of __gnu_cxx::__to_xstring).
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    set(exports ${CMAKE_BINARY_DIR}/agarre_plugin_exports.map)
    if(NOT EXISTS ${exports})
      file(WRITE ${exports} "{\n  global: agarre_plugin_abi; agarre_plugin_entry;\n  local: *;\n};\n")
    endif()
    target_link_options(${NAME} PRIVATE -Wl,--version-script=${exports})
    set_property(TARGET ${NAME} APPEND PROPERTY LINK_DEPENDS ${exports})
  endif()
  # A symbol no LINK library provides fails the build here, not the first dlopen() on a user's
  # machine. Not with the sanitizers: their runtime lives in the executable. ALLOW_UNDEFINED is
  # for the test fixture that is broken in exactly this way.
  if(NOT ARG_ALLOW_UNDEFINED AND CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    target_link_options(${NAME} PRIVATE -Wl,-z,defs)
  endif()
  if(COMMAND agarre_set_warnings)
    agarre_set_warnings(${NAME})
  endif()
  if(NOT ARG_NO_INSTALL)
    if(DEFINED AGARRE_INSTALL_PLUGIN_DIR)
      install(TARGETS ${NAME} LIBRARY DESTINATION ${AGARRE_INSTALL_PLUGIN_DIR})
    else()
      install(TARGETS ${NAME} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/agarre/plugins)
    endif()
  endif()
endfunction()
