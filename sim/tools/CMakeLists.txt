# Tools of the simulation. agarre-sim-contact-sheet draws the object library (sim/objects) to a
# PNG: docs/images/sim_objects.png is made with it (docs/sim.md, "Object library").
find_package(CLI11 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(agarre-sim-contact-sheet contact_sheet.cpp)
target_link_libraries(agarre-sim-contact-sheet PRIVATE agarre::sim_geometry opencv_core opencv_imgproc opencv_imgcodecs CLI11::CLI11)
# The object library drawn by default (sim/objects); an absolute path, so only on the file that
# uses it (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre-sim-contact-sheet SOURCES contact_sheet.cpp
  DEFINITIONS AGARRE_SIM_OBJECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../objects")
agarre_set_warnings(agarre-sim-contact-sheet)
