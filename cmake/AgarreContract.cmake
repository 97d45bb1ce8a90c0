# agarre_add_contract_test(<plugin_target> [SET <type>.<param>=<value> ...] [NAME <test name>])
# Adds a CTest test (named "contract: <plugin_target>" unless NAME is given) that runs the
# plugin contract test kit (agarre-contract) on the plugin library built by <plugin_target>.
# SET gives parameters that some component types need to configure (a file to read, ...).
# Works in the agarre source tree (target agarre_contract) and in a project that found the
# installed package with find_package(agarre) (imported target agarre::contract).
function(agarre_add_contract_test plugin_target)
  cmake_parse_arguments(ARG "" "NAME" "SET" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "agarre_add_contract_test(${plugin_target}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}' "
                        "(expected SET <type>.<param>=<value> ... and NAME <test name>)")
  endif()
  if(NOT TARGET ${plugin_target})
    message(FATAL_ERROR "agarre_add_contract_test(${plugin_target}): no target named '${plugin_target}'; "
                        "call it after agarre_add_plugin(${plugin_target} ...)")
  endif()
  if(TARGET agarre_contract)
    set(runner agarre_contract)
  elseif(TARGET agarre::contract)
    set(runner agarre::contract)
  else()
    message(FATAL_ERROR "agarre_add_contract_test(${plugin_target}): the contract kit runner is not available: "
                        "agarre was built without Catch2 2, so it has no agarre::contract")
  endif()
  if(NOT ARG_NAME)
    set(ARG_NAME "contract: ${plugin_target}")
  endif()
  set(settings)
  foreach(setting IN LISTS ARG_SET)
    list(APPEND settings --set "${setting}")
  endforeach()
  add_test(NAME "${ARG_NAME}" COMMAND ${runner} --library $<TARGET_FILE:${plugin_target}> ${settings})
  set_tests_properties("${ARG_NAME}" PROPERTIES LABELS contract)
endfunction()
