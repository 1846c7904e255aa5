# Simulator component: lifecycle node around the DART simulator core.
# snake_dc::hal for the bus-message converters the simulator shares with the HAL.
snake_dc_add_library(sim SOURCES src/simulator_component.cpp PUBLIC_LIBS snake_dc::sim_core snake_dc::runtime PRIVATE_LIBS snake_dc::module_messages)
snake_dc_add_component_executable(snake_sim src/simulator_main.cpp snake_dc::sim)
