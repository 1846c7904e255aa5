# HAL component: lifecycle node over the module bus (the DDS bus, or HEBI's where built).
if(SNAKE_DC_HAVE_HEBI)
  set(hebi_sources src/hebi_bus_factory.cpp)
  set(hebi_libs snake_dc::hal_hebi)
else()
  set(hebi_sources src/hebi_bus_not_built.cpp)
  set(hebi_libs)
endif()
snake_dc_add_library(hal SOURCES src/hal_settings.cpp src/dds_module_bus.cpp src/hal_component.cpp ${hebi_sources}
  PUBLIC_LIBS snake_dc::hal_core snake_dc::runtime PRIVATE_LIBS snake_dc::module_messages ${hebi_libs})
snake_dc_add_component_executable(snake_hal src/hal_main.cpp snake_dc::hal)
