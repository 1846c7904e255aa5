# A project outside this workspace that uses the installed snake_dc package.
cmake_minimum_required(VERSION 3.20)
project(snake_dc_consumer LANGUAGES CXX)
find_package(snake_dc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE snake_dc::interfaces snake_dc::controller_core snake_dc::runtime)
if(NOT EXISTS "${snake_dc_IDL_DIR}/sensor_msgs/msg/JointState.idl")
  message(FATAL_ERROR "IDL files not installed beside the package: ${snake_dc_IDL_DIR}")
endif()
