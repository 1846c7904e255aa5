add_subdirectory(control)
add_subdirectory(runtime)
add_subdirectory(controller)
