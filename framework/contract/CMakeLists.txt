# The plugin contract test kit: conformance checks for any plugin library, in tree or out
# of tree (cmake/AgarreContract.cmake registers them with CTest).
add_library(agarre_contract_kit STATIC
  src/harness.cpp
  src/checks.cpp
  src/register.cpp
)
target_include_directories(agarre_contract_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(agarre_contract_kit PUBLIC agarre::framework Catch2::Catch2 PRIVATE agarre::text)
agarre_set_warnings(agarre_contract_kit)

add_executable(agarre_contract src/main.cpp)
add_executable(agarre::contract ALIAS agarre_contract)
target_link_libraries(agarre_contract PRIVATE agarre_contract_kit)
set_target_properties(agarre_contract PROPERTIES
  OUTPUT_NAME agarre-contract
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
agarre_set_warnings(agarre_contract)

install(TARGETS agarre_contract EXPORT agarreTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
