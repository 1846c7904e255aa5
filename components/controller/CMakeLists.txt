# The controller: its core (the paper's algorithm, pure) and its lifecycle component.
add_subdirectory(core)
add_subdirectory(component)
