# HAL component: lifecycle node over the module bus (the DDS bus, or HEBI's where built). The
# HEBI bus's factory goes into snake_hal only (hebi_bus_not_built.cpp says why), not the library.
snake_dc_add_library(hal SOURCES src/hal_settings.cpp src/hal_setup.cpp src/dds_module_bus.cpp src/hal_component.cpp src/hebi_bus_not_built.cpp
  PUBLIC_LIBS snake_dc::hal_core snake_dc::runtime PRIVATE_LIBS snake_dc::module_messages)
if(SNAKE_DC_HAVE_HEBI)
  snake_dc_add_component_executable(snake_hal src/hal_main.cpp snake_dc::hal)
  target_sources(snake_hal PRIVATE src/hebi_bus_factory.cpp)
  target_link_libraries(snake_hal PRIVATE snake_dc::hal_hebi)
else()
  snake_dc_add_component_executable(snake_hal src/hal_main.cpp snake_dc::hal)
endif()
