# The sim plugin (agarre_sim): thin components over one SimWorld (docs/sim.md "Components").
file(GLOB sim_component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
agarre_add_plugin(agarre_sim SOURCES ${sim_component_sources}
  LINK agarre::sim_world)
target_include_directories(agarre_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
