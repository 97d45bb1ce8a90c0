# Installs the exported CMake package so that find_package(agarre) gives agarre::framework,
# agarre::contract (when the contract kit is built), agarre_add_plugin() and
# agarre_add_contract_test() to plugin authors outside this source tree.
include(CMakePackageConfigHelpers)

set(AGARRE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/agarre)

# The contract kit's runner is an executable in the same export set: agarre::contract.
if(TARGET agarre_contract)
  set_target_properties(agarre_contract PROPERTIES EXPORT_NAME contract)
endif()

install(EXPORT agarreTargets
  NAMESPACE agarre::
  FILE agarreTargets.cmake
  DESTINATION ${AGARRE_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/agarreConfig.cmake.in
  ${PROJECT_BINARY_DIR}/agarreConfig.cmake
  INSTALL_DESTINATION ${AGARRE_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# The plugin ABI is only promised within a minor version (SOVERSION is major.minor).
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/agarreConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

install(FILES
  ${PROJECT_BINARY_DIR}/agarreConfig.cmake
  ${PROJECT_BINARY_DIR}/agarreConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/AgarrePlugin.cmake
  ${PROJECT_SOURCE_DIR}/cmake/AgarreContract.cmake
  DESTINATION ${AGARRE_INSTALL_CMAKEDIR})
