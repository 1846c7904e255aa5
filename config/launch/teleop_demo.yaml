# Drive the snake: the components on open 3D ground in realtime, the controller taking
# geometry_msgs/Twist on /snake/cmd_vel (snakectl teleop, teleop_twist_keyboard, Foxglove's
# Teleop panel, nav2). In a second terminal:
#   snakectl teleop                                  # the keyboard
#   snakectl teleop --script teleop/figure_eight.yaml  # a scripted figure eight
launch:
  name: teleop_demo
  namespace: /snake
  duration: 0.0            # until Ctrl-C
  output_dir: runs
  plots: true
  nodes:
    - {name: sim, executable: snake_sim, params: [params/sim_peg_array.yaml, params/sim_sea_snake_actuator.yaml, params/sim_teleop.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml, params/controller_teleop.yaml]}
