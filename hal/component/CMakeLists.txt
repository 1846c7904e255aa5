# HAL component: lifecycle node over the module bus (DDS bus by default).
snake_dc_add_library(hal SOURCES src/hal_settings.cpp src/dds_module_bus.cpp src/hal_component.cpp
  PUBLIC_LIBS snake_dc::hal_core snake_dc::runtime PRIVATE_LIBS snake_dc::module_messages)
snake_dc_add_component_executable(snake_hal src/hal_main.cpp snake_dc::hal)
