# Benchmarks of the simulation (issue 7; results in docs/benchmarks.md): object geometry,
# the offscreen renderer, the physics step, and the whole world's real-time factor with and
# without the stereo head. The sim libraries have no framework dependency: plain executables.
if(TARGET agarre::sim_geometry)
  add_executable(agarre_bench_sim_geometry geometry_bench.cpp)
  target_link_libraries(agarre_bench_sim_geometry PRIVATE agarre::sim_geometry benchmark::benchmark_main)
  # The object library (sim/objects): an absolute path, only on the file that uses it
  # (cmake/AgarrePathDefinitions.cmake).
  agarre_path_definitions(agarre_bench_sim_geometry SOURCES geometry_bench.cpp
    DEFINITIONS AGARRE_SIM_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/sim/objects")
  agarre_set_warnings(agarre_bench_sim_geometry)
endif()

if(TARGET agarre::sim_render)
  # It reuses the renderer tests' meshes (a box, a cylinder), so it needs no sim/geometry.
  add_executable(agarre_bench_sim_render render_bench.cpp ${PROJECT_SOURCE_DIR}/tests/sim_render/test_meshes.cpp)
  target_include_directories(agarre_bench_sim_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim_render)
  target_link_libraries(agarre_bench_sim_render PRIVATE agarre::sim_render benchmark::benchmark)
  agarre_set_warnings(agarre_bench_sim_render)
endif()

if(TARGET agarre::sim_physics AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics_bench.cpp)
  add_executable(agarre_bench_sim_physics physics_bench.cpp)
  target_link_libraries(agarre_bench_sim_physics PRIVATE agarre::sim_physics agarre::sim_geometry agarre::sim_world benchmark::benchmark)
  # The arm's URDF folder (sim/robots) and the MPEG-7 silhouettes (the objects of the piece-count
  # benchmarks): absolute paths, only on the file that uses them (cmake/AgarrePathDefinitions.cmake).
  agarre_path_definitions(agarre_bench_sim_physics SOURCES physics_bench.cpp
    DEFINITIONS AGARRE_SIM_ROBOTS_DIR="${AGARRE_SIM_DIR}/robots" AGARRE_MPEG7_DIR="${AGARRE_MPEG7_DIR}")
  agarre_set_warnings(agarre_bench_sim_physics)
endif()

add_executable(agarre_bench_sim_world world_bench.cpp)
target_link_libraries(agarre_bench_sim_world PRIVATE agarre::sim_world benchmark::benchmark)
agarre_set_warnings(agarre_bench_sim_world)
