# Simulator component: lifecycle node around the DART simulator core.
# The bus-message converters come from modules/messages, shared with the HAL (not from hal/).
snake_dc_add_library(sim SOURCES src/simulator_settings.cpp src/simulator_setup.cpp src/simulator_component.cpp src/scene_messages.cpp
          src/loop_latency_meter.cpp
  PUBLIC_LIBS snake_dc::sim_core snake_dc::runtime PRIVATE_LIBS snake_dc::module_messages)
snake_dc_add_component_executable(snake_sim src/simulator_main.cpp snake_dc::sim)
