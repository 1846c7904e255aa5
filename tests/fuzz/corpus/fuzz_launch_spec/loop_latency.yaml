# Loop latency through DDS: the three components as processes, the simulator in realtime mode.
launch:
  name: loop_latency
  namespace: /snake
  duration: 60.0
  plots: false
  output_dir: runs
  nodes:
    - {name: sim, executable: snake_sim, params: [params/sim_realtime.yaml, params/sim_sea_snake_actuator.yaml]}
    - {name: hal, executable: snake_hal, params: [params/hal.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml]}
