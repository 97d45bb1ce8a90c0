# The control package's benchmarks (issue 6): one control-law step (4 and 6 d.o.f.) against
# ViSP's vpServo::computeControlLaw on the same features, and one target-generator step. The
# scene and the ViSP wrapper come from tests/control_common (so AGARRE_BUILD_TESTS must be on).
# Results and the command in docs/control.md ("Benchmarks").
if(NOT TARGET agarre_control_test_support)
  message(STATUS "control benchmarks skipped: they use tests/control_common (configure with AGARRE_BUILD_TESTS=ON)")
  return()
endif()
add_executable(agarre_control_bench control_law_bench.cpp target_generator_bench.cpp)
target_link_libraries(agarre_control_bench PRIVATE
  agarre::control_target agarre_control_test_support benchmark::benchmark_main)
if(TARGET agarre_control_visp_reference)
  target_link_libraries(agarre_control_bench PRIVATE agarre_control_visp_reference)
  target_compile_definitions(agarre_control_bench PRIVATE AGARRE_BENCH_WITH_VISP)
endif()
agarre_set_warnings(agarre_control_bench)
