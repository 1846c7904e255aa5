# The real SEA Snake: the HAL on its 16 HEBI modules (params/hal_sea_snake.yaml), the controller
# driven by cmd_vel with the deadman on (no twist for 0.5 s: the wave slows and the body
# straightens), no simulator. The modules hold while the nodes come up (safe_mode hold). First
# power-on: docs/hardware.md. Drive it from a second terminal: snakectl teleop.
launch:
  name: sea_snake
  namespace: /snake
  duration: 0.0            # until Ctrl-C
  output_dir: runs
  plots: false
  nodes:
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_sea_snake.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml, params/controller_teleop.yaml]}
