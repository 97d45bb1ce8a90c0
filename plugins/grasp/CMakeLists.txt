# The grasp package (thesis chapter 5, issue 4): the grasp-search algorithm library, its port
# types, the drawing of the grasp viewer, and the plugin components.
add_subdirectory(search)
add_subdirectory(ports)
add_subdirectory(drawing)
add_subdirectory(components)
