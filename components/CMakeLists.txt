add_subdirectory(control)
add_subdirectory(runtime)
add_subdirectory(controller)
add_subdirectory(foxglove_bridge)
