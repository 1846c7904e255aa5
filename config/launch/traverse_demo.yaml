# A Traverse goal in the peg array: the demo's world, robot and controller (peg_array_demo.yaml,
# strategy ds, lockstep), and once every node is active the launcher asks the controller's
# Traverse action (snake_msgs/action/Traverse) for a point 0.6 m ahead and 0.3 m to the left of
# where the body then lies. The goal steers the gait on the odometry heading with the compliance
# on; traverse.csv has its feedback, summary.json's "traverse" its result. The same goal from a
# second terminal during any run: snakectl action send_goal traverse snake_msgs/action/Traverse \
#   "{target: {x: 0.6, y: 0.3}, relative: true, tolerance: 0.15}" --feedback
launch:
  name: traverse_demo
  namespace: /snake
  duration: 90.0
  output_dir: runs
  plots: true
  nodes:
    - {name: sim, executable: snake_sim, params: [params/sim_peg_array.yaml, params/sim_sea_snake_actuator.yaml, params/sim_demo.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_lockstep.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml]}
  traverse: {x: 0.6, y: 0.3, relative: true, tolerance: 0.15}
