# Simulator core: the SEA snake and its worlds in DART (no middleware).
find_package(DART 6.12 CONFIG REQUIRED COMPONENTS collision-ode utils-urdf)
add_library(snake_dc_sim_core src/world_config.cpp src/snake_simulator.cpp)
add_library(snake_dc::sim_core ALIAS snake_dc_sim_core)
set_target_properties(snake_dc_sim_core PROPERTIES EXPORT_NAME sim_core POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_sim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_sim_core
  PUBLIC snake_dc::hal_core Eigen3::Eigen yaml-cpp
  PRIVATE dart dart-collision-ode dart-utils-urdf snake_dc::interfaces snake_dc::warnings)
install(TARGETS snake_dc_sim_core EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
