# Controller component: lifecycle node around the control core.
snake_dc_add_library(controller
  SOURCES src/controller_settings.cpp src/gait_library_file.cpp src/joy_mapping_file.cpp
          src/controller_setup.cpp src/controller_component.cpp src/controller_loop.cpp src/controller_state_message.cpp
          src/odometry_publisher.cpp
          src/traverse_server.cpp
  PUBLIC_LIBS snake_dc::controller_core snake_dc::runtime PRIVATE_LIBS snake_dc::robot_model)
snake_dc_add_component_executable(snake_controller src/controller_main.cpp snake_dc::controller)
