# HAL component: lifecycle node over the module bus (DDS bus by default).
add_library(snake_dc_hal src/dds_module_bus.cpp src/hal_component.cpp)
add_library(snake_dc::hal ALIAS snake_dc_hal)
set_target_properties(snake_dc_hal PROPERTIES EXPORT_NAME hal POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_hal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_hal PUBLIC snake_dc::hal_core snake_dc::runtime PRIVATE snake_dc::warnings)
add_executable(snake_hal src/hal_main.cpp)
target_link_libraries(snake_hal PRIVATE snake_dc::hal)
install(TARGETS snake_dc_hal EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS snake_hal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
