# Zero-allocation proofs: an executable of its own, because it replaces the global operator
# new to count every heap allocation in the process.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=thread")
  return()  # ThreadSanitizer owns the allocator; the proofs run in the release and asan builds
endif()
add_executable(agarre_alloc_tests
  allocation_counter.cpp
  zero_allocation_test.cpp
  image_sharing_test.cpp
)
target_link_libraries(agarre_alloc_tests PRIVATE agarre_test_support opencv_core)
agarre_set_warnings(agarre_alloc_tests)
add_dependencies(agarre_alloc_tests agarre_demo)
catch_discover_tests(agarre_alloc_tests TEST_PREFIX "alloc: ")
