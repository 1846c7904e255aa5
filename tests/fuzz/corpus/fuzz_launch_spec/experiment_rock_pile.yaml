# The nodes of the rock-pile experiment (config/experiments/rock_pile.yaml).
launch:
  name: experiment_rock_pile
  namespace: /snake
  duration: 120.0
  plots: false
  nodes:
    - {name: sim, executable: snake_sim, params: [params/sim_peg_array.yaml, params/sim_sea_snake_actuator.yaml, params/sim_experiment_rock_pile.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_lockstep.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml, params/controller_rock_pile.yaml]}
