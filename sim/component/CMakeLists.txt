# Simulator component: lifecycle node around the DART simulator core.
add_library(snake_dc_sim src/simulator_component.cpp)
add_library(snake_dc::sim ALIAS snake_dc_sim)
set_target_properties(snake_dc_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_sim PUBLIC snake_dc::sim_core snake_dc::runtime PRIVATE snake_dc::warnings)
add_executable(snake_sim src/simulator_main.cpp)
target_link_libraries(snake_sim PRIVATE snake_dc::sim)
install(TARGETS snake_dc_sim EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS snake_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
