# The vision package (thesis ch. 4, §6.6, §7.3): algorithm libraries with no framework
# dependency (camera model, primary perception, drawing), the port types that join them to
# the framework, and the thin plugin components that expose them.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
foreach(dir imagefile camera synthetic perception drawing ports components)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
