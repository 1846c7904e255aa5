# A joystick's sensor_msgs/Joy on /snake/joy -> the teleop's velocity command (controller
# parameter joy_file). Indices of the Logitech Dual Action as CMU's snakelib maps it
# (snakelib_control/param/logi_dual_action_mappings.yaml: axes 0 l_stick_x, 1 l_stick_y,
# 2 r_stick_x, 3 r_stick_y, left and up positive; buttons X A B Y l_bumper ... from 0), in the
# spirit of its joy_to_gait.yaml normal mode: the left stick drives (up: ahead, left: turn left,
# REP 103's counter-clockwise), the right stick's x sidewinds (left: +y). As teleop_twist_joy,
# nothing moves unless the enable button is held: release it and the deadman stops the snake.
joy:
  enable_button: 4          # l_bumper
  linear_x: {axis: 1, scale: 1.0}    # x max_linear
  angular_z: {axis: 0, scale: 1.0}   # x max_angular
  linear_y: {axis: 2, scale: 1.0}    # x max_linear
