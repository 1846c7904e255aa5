# The whole stack on HEBI's imitation group, what to run first without a robot: the HAL drives 16
# imitated modules through HEBI's C API (commands come back as feedback at 200 Hz), the controller
# runs its gait on them, and the live view and run.mcap show it. No simulator: no ground truth, so
# no displacement in summary.json; the gait is in /snake/joint_states.
#   snake_launch install/share/snake_dc/config/launch/hebi_imitation.yaml --viewer 8765
launch:
  name: hebi_imitation
  namespace: /snake
  duration: 0.0            # until Ctrl-C
  output_dir: runs
  plots: false
  nodes:
    - {name: hal, executable: snake_hal, params: [params/hal.yaml, params/hal_hebi_imitation.yaml]}
    - {name: controller, executable: snake_controller, params: [params/controller.yaml]}
