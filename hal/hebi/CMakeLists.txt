# The HAL's HEBI bus: real HEBI modules (the SEA Snake's) through HEBI's C API, and its lookup.
snake_dc_add_library(hal_hebi SOURCES src/hebi_module_bus.cpp src/hebi_lookup.cpp
  PUBLIC_LIBS snake_dc::hal_core PRIVATE_LIBS HEBI::hebi)
# HEBI's library goes with the install under the name programs load it by (its SONAME).
install(FILES ${HEBI_LIBRARY} DESTINATION ${CMAKE_INSTALL_LIBDIR} RENAME libhebi.so.2)
