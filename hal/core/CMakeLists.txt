# HAL core: feedback/command logic and the module bus interface (no middleware, no clock).
add_library(snake_dc_hal_core src/hal_core.cpp)
add_library(snake_dc::hal_core ALIAS snake_dc_hal_core)
set_target_properties(snake_dc_hal_core PROPERTIES EXPORT_NAME hal_core POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_hal_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_hal_core PUBLIC snake_dc::sea_model PRIVATE snake_dc::warnings)
install(TARGETS snake_dc_hal_core EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
