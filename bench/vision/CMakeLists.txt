# Primary-perception benchmark against OpenCV's bare Otsu threshold + findContours.
find_package(benchmark REQUIRED)
add_executable(agarre_vision_perception_bench perception_bench.cpp)
target_link_libraries(agarre_vision_perception_bench PRIVATE agarre::vision_perception benchmark::benchmark)
agarre_set_warnings(agarre_vision_perception_bench)
