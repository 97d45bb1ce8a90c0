# Image files read with their size checked before decoding (plugins/vision/imagefile, issue 17).
add_executable(agarre_image_file_tests image_header_test.cpp)
target_link_libraries(agarre_image_file_tests PRIVATE agarre_catch_main agarre::vision_image_file opencv_imgcodecs Catch2::Catch2)
agarre_set_warnings(agarre_image_file_tests)
catch_discover_tests(agarre_image_file_tests TEST_PREFIX "image file: ")
