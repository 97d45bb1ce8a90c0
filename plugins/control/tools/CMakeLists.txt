# agarre-landmark: the off-line landmark procedure (thesis §6.4.5, algorithm 6.1) as a command,
# which `agarre landmark ...` runs. In the build's bin folder beside agarre, and installed there.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
add_executable(agarre-landmark agarre_landmark.cpp)
target_link_libraries(agarre-landmark PRIVATE agarre::control_target agarre::control_calibration agarre::vision_image_file opencv_imgcodecs CLI11::CLI11)
agarre_set_warnings(agarre-landmark)
install(TARGETS agarre-landmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
