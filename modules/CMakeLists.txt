# The modules' contract, below both the HAL and the simulator (as ros2_control's
# hardware_interface sits below controllers and simulator plugins): the bus frames, mode and fault
# codes, the SEA actuator physics (core, pure), and their wire form (messages, snake_msgs).
add_subdirectory(core)
add_subdirectory(messages)
