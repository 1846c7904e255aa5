# Starting programs (no DDS): below the runtime and every tool that spawns one.
snake_dc_add_library(process SOURCES src/child_process.cpp)
# Runtime shared by every component: DDS participant (loopback default), typed pub/sub and
# services with ROS 2 naming, the lifecycle state machine and node, parameters, component main.
snake_dc_add_library(runtime
  SOURCES src/ros_names.cpp src/dds_participant.cpp src/min_period_filter.cpp src/qos.cpp src/logging.cpp
          src/lifecycle_state_machine.cpp src/lifecycle_node.cpp src/parameters.cpp src/parameters_to_yaml.cpp src/parameter_declarations.cpp
          src/dds_security.cpp src/ros_discovery_info.cpp src/parameter_services.cpp
          src/component_main.cpp src/command_line.cpp src/config_files.cpp src/rate_loop.cpp
          src/run_folder.cpp src/action_goals.cpp src/udp_unless_shared_memory.cpp src/shared_memory_leftovers.cpp
  PUBLIC_LIBS snake_dc::process snake_dc::interfaces fastrtps fastcdr yaml-cpp snake_dc::yaml CLI11::CLI11 Threads::Threads)
# Build-tree fallback for shipped config files (installed binaries look next to themselves first).
set_source_files_properties(src/config_files.cpp src/run_folder.cpp PROPERTIES
  COMPILE_DEFINITIONS "SNAKE_DC_SOURCE_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/config\"")
