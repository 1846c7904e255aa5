add_subdirectory(sea_model)
add_subdirectory(core)
add_subdirectory(component)
