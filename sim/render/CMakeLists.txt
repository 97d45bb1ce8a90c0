# The offscreen renderer of the simulated stereo head (issue 7 "Stereo head", thesis §4.1):
# an OpenGL 3.3 core context without GPU or X (EGL surfaceless, EGL device, OSMesa), a scene of
# triangle meshes with grey materials and one directional light, grey/depth/mask images at the
# calibration's intrinsics, and the sensor model (noise, blur, gain).
# libEGL and libOSMesa are loaded with dlopen and every GL function through the backend's
# GetProcAddress: nothing links libGL, libOpenGL, libEGL or libOSMesa (docs/platform-notes.md: OSMesa and
# libGL in one process clash), and a machine without one of them still gets the others.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# Only the headers of libegl-dev and libgl-dev (EGL/egl.h, GL/glcorearb.h) are used.
find_path(AGARRE_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_path(AGARRE_GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)

agarre_add_algorithm_library(agarre_sim_render ALIAS sim_render
  SOURCES
  src/render_backend.cpp
  src/egl_backend.cpp
  src/osmesa_backend.cpp
  src/gl_functions.cpp
  src/gl_context.cpp
  src/render_projection.cpp
  src/shaders.cpp
  src/framebuffers.cpp
  src/material.cpp
  src/texture_pattern.cpp
  src/noise_texture.cpp
  src/noise_bank.cpp
  src/scene_renderer.cpp
  src/sensor_model.cpp
  PUBLIC agarre::vision_camera Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
target_include_directories(agarre_sim_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../geometry/include>)
target_include_directories(agarre_sim_render SYSTEM PRIVATE ${AGARRE_EGL_INCLUDE_DIR} ${AGARRE_GLCOREARB_INCLUDE_DIR})
