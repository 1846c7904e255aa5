# Simulator: the random peg array, lockstep (deterministic, as fast as the CPU allows).
sim:
  ros__parameters:
    world_file: worlds/peg_array.yaml
    robot_file: robots/sea_snake.urdf
    mode: lockstep
    physics_step: 0.001
    control_period: 0.005     # 200 Hz module feedback
    ground_truth_period: 0.02
