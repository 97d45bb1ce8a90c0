# Tests of the object geometry (sim/geometry, thesis §1.2.1): polygon checks, triangulation,
# convex decomposition, mass properties, extrusion, silhouettes, object files and the object
# library in sim/objects/. Own Catch2 main: the library has no framework dependency.
add_executable(agarre_sim_geometry_tests
  catch_main.cpp
  shapes.cpp
  polygon_test.cpp
  triangulation_test.cpp
  convex_decomposition_test.cpp
  mass_properties_test.cpp
  extrusion_test.cpp
  silhouette_test.cpp
  object_file_test.cpp
  object_library_test.cpp
)
target_link_libraries(agarre_sim_geometry_tests PRIVATE agarre::sim_geometry Catch2::Catch2)
target_compile_definitions(agarre_sim_geometry_tests PRIVATE
  SIM_GEOMETRY_MPEG7_DIR="${AGARRE_MPEG7_DIR}"
  SIM_GEOMETRY_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/sim/objects"
  SIM_GEOMETRY_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
agarre_set_warnings(agarre_sim_geometry_tests)
catch_discover_tests(agarre_sim_geometry_tests TEST_PREFIX "sim geometry: ")
