# Tests of the shared text helpers (framework/text): markup escaping, fixed decimals, replacing a
# file whole.
add_executable(agarre_text_tests markup_escape_test.cpp fixed_test.cpp atomic_write_test.cpp)
target_link_libraries(agarre_text_tests PRIVATE agarre_test_support agarre::text Catch2::Catch2)
agarre_set_warnings(agarre_text_tests)
catch_discover_tests(agarre_text_tests TEST_PREFIX "text: ")
