# The main job: the peg-array demo, strategy ds, 120 s of sim time in lockstep.
launch:
  name: peg_array_demo
  namespace: /snake
  duration: 120.0          # s of sim time (0: until Ctrl-C)
  single_process: false    # true: compose the three components in the launcher's process
  output_dir: runs
  plots: true
  nodes:                   # configured in this order, activated in reverse
    - {name: sim, executable: snake_sim, params: [params/sim_peg_array.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_lockstep.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml]}
