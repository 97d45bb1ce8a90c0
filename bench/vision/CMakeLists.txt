# Primary perception (issue 3): the algorithm chain against OpenCV's bare Otsu threshold +
# findContours, and the same chain as a task of vision components (full image, active
# sensing window, the stereo pair on one and two threads).
add_executable(agarre_vision_perception_bench perception_bench.cpp)
target_link_libraries(agarre_vision_perception_bench PRIVATE agarre::vision_perception benchmark::benchmark)
agarre_set_warnings(agarre_vision_perception_bench)

agarre_add_benchmark(agarre_bench_perception_task perception_task_bench.cpp)
target_include_directories(agarre_bench_perception_task PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(agarre_bench_perception_task PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
# The source tree root (for behaviors/): an absolute path, only on the file that uses it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_bench_perception_task SOURCES perception_task_bench.cpp
  DEFINITIONS AGARRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(agarre_bench_perception_task agarre_vision)
