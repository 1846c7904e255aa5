# SEA model: module calibration and the series-elastic actuator as pure functions (shared by the
# HAL and the simulator).
add_library(snake_dc_sea_model src/module_calibration.cpp src/sea_module_model.cpp)
add_library(snake_dc::sea_model ALIAS snake_dc_sea_model)
set_target_properties(snake_dc_sea_model PROPERTIES EXPORT_NAME sea_model POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_sea_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_sea_model PUBLIC yaml-cpp PRIVATE snake_dc::warnings)
install(TARGETS snake_dc_sea_model EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
