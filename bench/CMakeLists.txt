# Benchmarks of issue 2 (Google Benchmark); results and commands in docs/benchmarks.md.
# They load the in-tree plugins from the build tree's plugin folder.

# The build tree's paths for the benchmarks (bench_paths.hpp): the plugin folder, an absolute
# path, is compiled into bench_paths.cpp alone, so that the benchmark sources carry no path in
# their definitions (cmake/AgarrePathDefinitions.cmake).
add_library(agarre_bench_support STATIC bench_paths.cpp)
target_include_directories(agarre_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
agarre_path_definitions(agarre_bench_support SOURCES bench_paths.cpp
  DEFINITIONS AGARRE_BENCH_PLUGIN_DIR="${AGARRE_BUILD_PLUGIN_DIR}")
agarre_set_warnings(agarre_bench_support)

function(agarre_add_benchmark NAME)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} PRIVATE agarre::framework agarre_bench_support benchmark::benchmark)
  agarre_set_warnings(${NAME})
  add_dependencies(${NAME} agarre_demo)
endfunction()

# The allocation counter replaces the global operator new: only in the executables that
# report allocations. It is shared with the zero-allocation tests, so both count alike.
set(alloc_dir ${PROJECT_SOURCE_DIR}/tests/alloc)

agarre_add_benchmark(agarre_bench_executor executor_overhead_bench.cpp)
agarre_add_benchmark(agarre_bench_image_chain image_chain_bench.cpp ${alloc_dir}/allocation_counter.cpp)
target_include_directories(agarre_bench_image_chain PRIVATE ${alloc_dir})
target_link_libraries(agarre_bench_image_chain PRIVATE opencv_core opencv_imgproc)
agarre_add_benchmark(agarre_bench_parallel parallel_branches_bench.cpp ${alloc_dir}/allocation_counter.cpp)
target_include_directories(agarre_bench_parallel PRIVATE ${alloc_dir})
agarre_add_benchmark(agarre_bench_task_loading task_loading_bench.cpp)

# The vision package's benchmarks (primary perception, active sensing, the stereo pair).
if(AGARRE_WITH_VISION)
  add_subdirectory(vision)
endif()

# The grasp package's benchmark (the fast search against the brute-force reference).
if(AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(grasp)
endif()

# The tracking package's benchmarks (translation methods, stereo, B-spline set-up and tracker).
if(AGARRE_WITH_TRACKING AND AGARRE_WITH_GRASP AND AGARRE_WITH_VISION)
  add_subdirectory(tracking)
endif()

# The approach's loop per stereo frame over a folder of silhouettes (issue 24).
if(AGARRE_WITH_TRACKING AND AGARRE_WITH_CONTROL AND AGARRE_WITH_VISION)
  add_subdirectory(loop)
endif()

# The control package's benchmarks (control-law step against ViSP, target generator).
if(AGARRE_WITH_CONTROL AND AGARRE_WITH_VISION)
  add_subdirectory(control)
endif()

# The simulation's benchmarks (issue 7: geometry, rendering, physics, the world's real-time factor).
if(TARGET agarre::sim_world)
  add_subdirectory(sim)
endif()

# The grasp campaign (issue 8): agarre-campaign, thesis grasp against the baselines.
if(TARGET agarre::sim_world AND TARGET agarre_mission AND NOT TARGET agarre::campaign_core)  # else added by tests/campaign
  add_subdirectory(campaign)
endif()

# The fault campaign (issue 17): else added by tests/faults.
if(TARGET agarre_mission AND TARGET agarre_test AND TARGET agarre::campaign_core AND NOT TARGET agarre::fault_campaign_core)
  add_subdirectory(faults)
endif()

# Grasp trials for the learned quality (issue 24): else added by tests/grasp_trials.
if(TARGET agarre::sim_world AND TARGET agarre::grasp_search AND NOT TARGET agarre::grasp_trials)
  add_subdirectory(grasp_trials)
endif()

# Hot swap (issue 9): set/swap/reload latency and a 25 Hz timeline with swaps.
agarre_add_benchmark(agarre_bench_hot_swap hot_swap_bench.cpp)
target_link_libraries(agarre_bench_hot_swap PRIVATE spdlog::spdlog)  # to quieten the per-swap log lines
