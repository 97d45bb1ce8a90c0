# Tests of the control law (plugins/control/servo, thesis §6.3.2, §6.5): unit tests, closed
# loops on a kinematic plant (exact and rough calibration), the zero-allocation proof (its own
# executable: it replaces malloc) and, when ViSP is installed, the peer check against ViSP 3.5.
add_executable(agarre_control_servo_tests
  interaction_matrix_test.cpp
  velocity_twist_test.cpp
  pseudo_inverse_test.cpp
  control_law_test.cpp
  closed_loop_test.cpp
  rough_calibration_test.cpp
)
target_link_libraries(agarre_control_servo_tests PRIVATE agarre_catch_main agarre_control_test_support agarre::control_servo Catch2::Catch2)
agarre_set_warnings(agarre_control_servo_tests)
catch_discover_tests(agarre_control_servo_tests TEST_PREFIX "control servo: ")

add_executable(agarre_control_allocation_tests allocation_test.cpp)
target_link_libraries(agarre_control_allocation_tests PRIVATE agarre_catch_main agarre_control_test_support agarre::control_servo Catch2::Catch2)
agarre_set_warnings(agarre_control_allocation_tests)
catch_discover_tests(agarre_control_allocation_tests TEST_PREFIX "control allocation: ")

# ViSP 3.5 (Debian's libvisp-dev) as the peer: built only when it is installed
# (tests/control_common builds the wrapper agarre_control_visp_reference then).
if(TARGET agarre_control_visp_reference)
  add_executable(agarre_control_visp_peer_tests visp_peer_test.cpp)
  target_link_libraries(agarre_control_visp_peer_tests PRIVATE agarre_catch_main
    agarre_control_visp_reference agarre::control_servo Catch2::Catch2)
  agarre_set_warnings(agarre_control_visp_peer_tests)
  catch_discover_tests(agarre_control_visp_peer_tests TEST_PREFIX "control visp peer: ")
endif()
