# Control core: the paper's algorithm as a pure library (Eigen only).
add_library(snake_dc_control_core
  src/types.cpp
  src/controller_params.cpp
  src/activation_windows.cpp
  src/shape_admittance.cpp
  src/directional_compliance_controller.cpp)
add_library(snake_dc::control_core ALIAS snake_dc_control_core)
set_target_properties(snake_dc_control_core PROPERTIES EXPORT_NAME control_core
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_control_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_control_core PUBLIC Eigen3::Eigen PRIVATE snake_dc::warnings)
install(TARGETS snake_dc_control_core EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
