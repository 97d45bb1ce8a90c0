# The tracking package (thesis §4.4, §5.3, §5.4; issue 5): grasp translation between object
# descriptions (second-order moments, homography, B-splines), the grasp search and tracking
# filter (algorithm 5.2) and the external (stereo) grasp tracking.
foreach(dir translation bspline components)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
