# The grasp-mission machine in Boost.MSM. Boost 1.74's MSM does not compile as C++20 with g++ 12
# (docs/platform-notes.md), so this library is C++17 and links nothing of the framework (whose headers
# are C++20); its header is plain C++ and hides every Boost type. Static, PIC, hidden
# visibility and -fno-gnu-unique, as agarre_add_algorithm_library does for the C++20 ones.
add_library(agarre_sequencing_mission STATIC src/grasp_mission_machine.cpp)
add_library(agarre::sequencing_mission ALIAS agarre_sequencing_mission)
target_include_directories(agarre_sequencing_mission PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(agarre_sequencing_mission PRIVATE Boost::headers)
set_target_properties(agarre_sequencing_mission PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Boost 1.74's MSM includes headers Boost itself deprecates; the notes are not ours to fix.
target_compile_definitions(agarre_sequencing_mission PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS BOOST_ALLOW_DEPRECATED_HEADERS)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(agarre_sequencing_mission PRIVATE -fno-gnu-unique)
endif()
# Full debug information of MSM's template instances costs more than the code: line tables only
# (g++ 12, -O2: 19 s and 1.1 GB with -g, 11 s and 680 MB with -g1).
target_compile_options(agarre_sequencing_mission PRIVATE $<$<CONFIG:RelWithDebInfo>:-g1>)
agarre_set_warnings(agarre_sequencing_mission)
