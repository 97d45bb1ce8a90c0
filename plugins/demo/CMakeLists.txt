# Small components that exercise the framework: the demo task, tests and benchmarks use them.
agarre_add_plugin(agarre_demo SOURCES
  signal_components.cpp
  image_components.cpp
  plugin.cpp
  LINK opencv_core opencv_imgproc)
