# The plugin contract kit run on every in-tree plugin, and on fixtures that break one rule
# each, to show that each check does fail with its message.
set(contract_data ${CMAKE_CURRENT_BINARY_DIR}/data)
set(contract_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${contract_data} ${contract_scratch})

# core.replay plays a recording made at test time by the real recorder.
add_test(NAME "contract: record the ramp that core.replay plays"
  COMMAND agarre run ${CMAKE_CURRENT_SOURCE_DIR}/record_ramp.xml --clock free --quiet
          --set recorder.file=${contract_data}/ramp.agrec)
set_tests_properties("contract: record the ramp that core.replay plays" PROPERTIES
  FIXTURES_SETUP contract_recording LABELS contract)

agarre_add_contract_test(agarre_demo)
agarre_add_contract_test(agarre_core SET
  core.replay.file=${contract_data}/ramp.agrec
  core.recorder.file=${contract_scratch}/recorded.agrec)
set_tests_properties("contract: agarre_core" PROPERTIES FIXTURES_REQUIRED contract_recording)

if(AGARRE_WITH_VISION)
  # The vision sensors play files made at test time by the vision package's own example task.
  add_test(NAME "contract: make the stereo sequence the vision sensors play"
    COMMAND agarre run ${PROJECT_SOURCE_DIR}/tasks/make_stereo_sequence.xml --cycles 3 --quiet
            --set left_files.folder=${contract_data}/sequence/left
            --set left_files.video=${contract_data}/left.avi
            --set right_files.folder=${contract_data}/sequence/right)
  set_tests_properties("contract: make the stereo sequence the vision sensors play" PROPERTIES
    FIXTURES_SETUP contract_sequence LABELS contract)
  agarre_add_contract_test(agarre_vision SET
    vision.still_image.file=${PROJECT_SOURCE_DIR}/docs/images/perception_stereo.png
    vision.stereo_sequence.left=${contract_data}/sequence/left
    vision.stereo_sequence.right=${contract_data}/sequence/right
    vision.camera.url=${contract_data}/left.avi
    vision.frame_writer.folder=${contract_scratch}/frames vision.frame_writer.window=off)
  set_tests_properties("contract: agarre_vision" PROPERTIES FIXTURES_REQUIRED contract_sequence)
endif()

if(AGARRE_WITH_GRASP AND TARGET agarre_grasp)
  # grasp.search and grasp.annotate need no files; with absent inputs they write nothing.
  agarre_add_contract_test(agarre_grasp)
endif()

if(AGARRE_WITH_TRACKING AND TARGET agarre_tracking)
  # The tracking components need no files (empty calibration: the simulated head); with absent
  # inputs they write nothing.
  agarre_add_contract_test(agarre_tracking)
endif()

if(AGARRE_WITH_CONTROL AND TARGET agarre_control)
  # control.target_generator needs a landmark file (the simulated head's, in the source tree);
  # control.visual_servo needs none (empty calibration: the simulated head, built in). With
  # absent inputs the generator writes nothing and the servo only its "no_target" status.
  agarre_add_contract_test(agarre_control SET control.target_generator.landmark=${AGARRE_SIM_LANDMARK})
endif()

# Each check of the kit, shown to fail on a fixture that breaks its rule.
function(agarre_expect_contract_failure name fixture test_spec expected)
  add_test(NAME "contract kit: ${name}"
    COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:agarre_contract> -DLIBRARY=$<TARGET_FILE:${fixture}>
            "-DTEST_SPEC=${test_spec}" "-DEXPECTED=${expected}" ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties("contract kit: ${name}" PROPERTIES LABELS contract)
endfunction()

agarre_expect_contract_failure("flags a library that does not load" fixture_missing_dependency
  "fixture_missing_dependency.so: loads as an agarre plugin"
  "the host did not load it completely: cannot load: missing dependency 'libfixture_helper.so'")
agarre_expect_contract_failure("flags a partly loaded library" fixture_throwing_constructor
  "fixture_throwing_constructor.so: loads as an agarre plugin"
  "the host did not load it completely: partly loaded: the constructor of 'fixture.throwing_constructor' threw: no calibration file found")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  agarre_expect_contract_failure("flags a library that stays mapped after unload" fixture_pinned
    "fixture_pinned.so: loads and unloads*"
    "it stays mapped after unload: dlclose() did not unmap it")
endif()
agarre_expect_contract_failure("flags a port declared in configure" fixture_lying_manifest
  "fixture.extra_port_in_configure: manifest*"
  "the manifest (read from the prototype) differs from an instance after configure() with defaults (instance 1): output 'debug' is not declared")
agarre_expect_contract_failure("flags a prototype unlike later instances" fixture_lying_manifest
  "fixture.changing_prototype: manifest*"
  "the manifest (read from the prototype) differs from an instance when constructed (instance 1): output 'value' is missing")
agarre_expect_contract_failure("flags a default outside its range" fixture_sloppy
  "fixture.bad_default: parameter defaults*"
  "the default of parameter 'gain' (2) does not pass its own validation: value 2 is out of range [0, 1]")
agarre_expect_contract_failure("flags a refusal without a message" fixture_sloppy
  "fixture.silent_refusal: configure*"
  "configure() with defaults refused without a message")
agarre_expect_contract_failure("flags an output type never fixed at configure" fixture_sloppy
  "fixture.untyped_dynamic: configure*"
  "configure() succeeded but declared no type for output 'out', which is fixed at configure time")
agarre_expect_contract_failure("flags a step that throws" fixture_throwing_step
  "fixture.throwing_step: step*"
  "with every input bound to an absent value, step() threw in cycle 0: lost contact with the force sensor")
agarre_expect_contract_failure("flags a step that reads an absent input" fixture_sloppy
  "fixture.unchecked_input: step*"
  "with every input bound to an absent value, step() threw in cycle 0: input 'in' has no value this cycle")
agarre_expect_contract_failure("flags instances that share state" fixture_sloppy
  "fixture.shared_counter: same inputs*"
  "two instances stepped in turn with the same inputs differ: cycle 0, output 'count': serialized values differ (8 vs 8 bytes, first difference at byte 0)")
agarre_expect_contract_failure("refuses a --set naming an unknown type" agarre_demo
  "" "--set demo.gian.gain=2: the library has no component type 'demo.gian' (did you mean 'demo.gain'?)"
  -DSETTING=demo.gian.gain=2 -DEXPECTED_EXIT=2)
agarre_expect_contract_failure("refuses a --set naming an unknown parameter" agarre_demo
  "" "--set demo.gain.gian=2: component type 'demo.gain' has no parameter 'gian' (did you mean 'gain'?)"
  -DSETTING=demo.gain.gian=2 -DEXPECTED_EXIT=2)
