# Runtime shared by every component: DDS participant (loopback default), typed pub/sub and
# services with ROS 2 naming, the lifecycle state machine and node, parameters, component main.
add_library(snake_dc_runtime
  src/ros_names.cpp
  src/dds_participant.cpp
  src/qos.cpp
  src/logging.cpp
  src/lifecycle_state_machine.cpp
  src/lifecycle_node.cpp
  src/parameters.cpp
  src/component_main.cpp
  src/config_files.cpp)
add_library(snake_dc::runtime ALIAS snake_dc_runtime)
set_target_properties(snake_dc_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_include_directories(snake_dc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snake_dc_runtime
  PUBLIC snake_dc::interfaces fastrtps fastcdr yaml-cpp Threads::Threads
  PRIVATE snake_dc::warnings)
install(TARGETS snake_dc_runtime EXPORT snake_dcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Build-tree fallback for shipped config files (installed binaries look next to themselves first).
set_source_files_properties(src/config_files.cpp PROPERTIES
  COMPILE_DEFINITIONS "SNAKE_DC_SOURCE_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/config\"")
