# Runs the contract kit where one of its checks must fail, and checks that it does, with
# the expected message. Used by tests/contract/CMakeLists.txt:
#   cmake -DRUNNER=<agarre-contract> -DLIBRARY=<plugin.so> -DTEST_SPEC=<Catch2 test spec>
#         -DEXPECTED=<text the report must contain> [-DEXPECTED_EXIT=<code>] [-DSETTING=<type.param=value>]
#         -P expect_failure.cmake
set(args --library ${LIBRARY})
if(DEFINED SETTING)
  list(APPEND args --set ${SETTING})
endif()
if(TEST_SPEC)
  # The compact reporter puts each failure on one line (the console reporter wraps at 80 columns).
  list(APPEND args "${TEST_SPEC}" --reporter compact)
endif()
execute_process(COMMAND ${RUNNER} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the contract kit passed, but a check should have failed with: ${EXPECTED}\n${report}")
endif()
if(DEFINED EXPECTED_EXIT AND NOT rc EQUAL EXPECTED_EXIT)
  message(FATAL_ERROR "the contract kit exited with ${rc}, expected ${EXPECTED_EXIT}\n${report}")
endif()
string(FIND "${report}" "${EXPECTED}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the contract kit failed, but its report does not say: ${EXPECTED}\n${report}")
endif()
message(STATUS "failed as expected (exit ${rc}): ${EXPECTED}")
