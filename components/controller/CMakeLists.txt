# Controller component: lifecycle node around the control core.
add_library(snake_dc_controller src/controller_parameters.cpp src/controller_component.cpp)
add_library(snake_dc::controller ALIAS snake_dc_controller)
set_target_properties(snake_dc_controller PROPERTIES EXPORT_NAME controller POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_controller PUBLIC snake_dc::control_core snake_dc::runtime PRIVATE snake_dc::warnings)
add_executable(snake_controller src/controller_main.cpp)
target_link_libraries(snake_controller PRIVATE snake_dc::controller)
install(TARGETS snake_dc_controller EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS snake_controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
