add_subdirectory(text)

configure_file(include/agarre/config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/agarre/config.hpp @ONLY)

add_library(agarre_framework SHARED
  src/core/parameters.cpp
  src/core/interface.cpp
  src/core/component.cpp
  src/core/log.cpp
  src/host/diagnostics.cpp
  src/host/plugin_host.cpp
  src/host/xml_loader.cpp
  src/host/flat_graph.cpp
  src/host/task.cpp
  src/host/executor.cpp
  src/host/starvation.cpp
  src/host/realtime.cpp
  src/host/hot_swap.cpp
  src/host/control_channel.cpp
  src/host/recording.cpp
  src/host/reference.cpp
  src/host/sequencer.cpp
  src/host/sequencing.cpp
)
add_library(agarre::framework ALIAS agarre_framework)
set_target_properties(agarre_framework PROPERTIES OUTPUT_NAME agarre EXPORT_NAME framework
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(agarre_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(agarre_framework PUBLIC cxx_std_20)
# Boost.DLL on std::filesystem: no boost_filesystem link dependency (docs/platform-notes.md).
# The plugin folder relative to the executable's folder (a relative path: on the whole target).
target_compile_definitions(agarre_framework PRIVATE BOOST_DLL_USE_STD_FS
  AGARRE_PLUGIN_DIR_FROM_BIN="../${CMAKE_INSTALL_LIBDIR}/agarre/plugins")
# The installed plugin folder, absolute (the last default search path): only in the file that
# uses it (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_framework SOURCES src/host/plugin_host.cpp
  DEFINITIONS AGARRE_INSTALL_PLUGIN_DIR_ABS="${CMAKE_INSTALL_FULL_LIBDIR}/agarre/plugins")
target_link_libraries(agarre_framework
  PUBLIC Boost::headers opencv_core Threads::Threads
  PRIVATE agarre::text tinyxml2::tinyxml2 nlohmann_json::nlohmann_json spdlog::spdlog ${CMAKE_DL_LIBS})
agarre_set_warnings(agarre_framework)

add_executable(agarre
  cli/main.cpp
  cli/commands.cpp
  cli/external_commands.cpp
)
target_compile_definitions(agarre PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(agarre PRIVATE agarre::framework agarre::text CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
agarre_set_warnings(agarre)
set_target_properties(agarre PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS agarre_framework EXPORT agarreTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS agarre RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/agarre DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/agarre/config.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/agarre)

# The plugin contract test kit is installed for out-of-tree plugin authors, so it is built
# whenever Catch2 is available, tests or not.
find_package(Catch2 2 QUIET)
if(Catch2_FOUND)
  add_subdirectory(contract)
endif()
