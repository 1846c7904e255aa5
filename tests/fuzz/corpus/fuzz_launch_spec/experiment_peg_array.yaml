# The nodes of the peg-array experiment (config/experiments/peg_array.yaml): the demo's
# components and parameter files on the experiment's larger peg field.
launch:
  name: experiment_peg_array
  namespace: /snake
  duration: 120.0
  plots: false
  nodes:
    - {name: sim, executable: snake_sim, params: [params/sim_peg_array.yaml, params/sim_sea_snake_actuator.yaml, params/sim_experiment_peg_array.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_lockstep.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml]}
