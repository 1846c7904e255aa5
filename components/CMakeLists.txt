add_subdirectory(controller/core)
add_subdirectory(runtime)
add_subdirectory(controller)
