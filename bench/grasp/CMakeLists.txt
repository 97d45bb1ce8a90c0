# Grasp search (issue 4): the fast search against the brute-force reference on a
# 1000-point contour with two holes; results in docs/benchmarks.md and docs/grasp-search.md.
find_package(benchmark REQUIRED)
add_executable(agarre_grasp_search_bench grasp_search_bench.cpp)
target_link_libraries(agarre_grasp_search_bench PRIVATE agarre::grasp_search opencv_imgproc benchmark::benchmark)
agarre_set_warnings(agarre_grasp_search_bench)
