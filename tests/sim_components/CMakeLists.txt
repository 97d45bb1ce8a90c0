# Tests of the sim plugin (sim/components, issue 7) run as tasks through the real loader and
# executor on a lock-step clock: every sim component in one task, the arm following a constant
# screw played by core.replay, the gripper closing, the outputs' sizes and values, and the
# refusals (no such world, a scene file with errors). Plus the plugin contract kit on agarre_sim.
if(NOT TARGET agarre_sim)
  return()
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(agarre_sim_component_tests
  sim_task_test.cpp
  refusals_test.cpp
  recordings.cpp
)
target_link_libraries(agarre_sim_component_tests PRIVATE agarre_test_support opencv_core Eigen3::Eigen)
# The simulation's source folder (scenes, objects; an absolute path): only on the files that use
# it (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_sim_component_tests SOURCES refusals_test.cpp sim_task_test.cpp
  DEFINITIONS AGARRE_SIM_DIR_FOR_TESTS="${AGARRE_SIM_DIR}")
agarre_set_warnings(agarre_sim_component_tests)
add_dependencies(agarre_sim_component_tests agarre_sim agarre_core)
catch_discover_tests(agarre_sim_component_tests TEST_PREFIX "sim components: " PROPERTIES LABELS render ${AGARRE_GL_TEST_PROPERTIES})

# The contract kit runs each component type alone in a one-component task. The components other
# than sim.world find their world at start(), and two sim.world instances cannot share the
# name 'sim' in one process, so the checks that start instances (absent inputs, determinism,
# throwing neighbour) cannot pass for them: see tests/sim_components/README.md. The checks that
# only load, create and configure run for every type; sim.world runs physics-only on the
# floating-gripper scene (the kit configures it dozens of times).
set(sim_contract_skip
  "~sim.arm: step*" "~sim.arm: same inputs*" "~sim.arm: a throwing neighbour*"
  "~sim.gripper: step*" "~sim.gripper: same inputs*" "~sim.gripper: a throwing neighbour*"
  "~sim.stereo_head: step*" "~sim.stereo_head: same inputs*" "~sim.stereo_head: a throwing neighbour*"
  "~sim.finger_contacts: step*" "~sim.finger_contacts: same inputs*" "~sim.finger_contacts: a throwing neighbour*"
  "~sim.ground_truth: step*" "~sim.ground_truth: same inputs*" "~sim.ground_truth: a throwing neighbour*"
  "~sim.world: same inputs*")
add_test(NAME "contract: agarre_sim"
  COMMAND agarre_contract --library $<TARGET_FILE:agarre_sim>
          --set sim.world.scene=${AGARRE_SIM_DIR}/scenes/floating.xml --set sim.world.render=false
          ${sim_contract_skip})
set_tests_properties("contract: agarre_sim" PROPERTIES LABELS contract ${AGARRE_GL_TEST_PROPERTIES})
