# Primary visual perception (thesis ch. 4): algorithm libraries with no framework
# dependency, and the thin plugin components that expose them.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
foreach(dir camera perception components)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
