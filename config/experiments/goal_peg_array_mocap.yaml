# goal_peg_array.yaml with the goal's pose from the true chassis, as the controller's external pose
# input gives a lab with motion capture: what the goal reaching is with the odometry's error
# taken out (docs/goal_reaching.md).
experiment:
  name: goal_peg_array_mocap
  launch: launch/experiment_peg_array.yaml
  overrides:
    sim: ["world_file:=worlds/experiment_peg_array_3d.yaml"]
  duration: 120.0
  strategies: [nc, pdc, ds, ds_pdc]
  poses: 5
  pose_seed: 301          # report poses (tuning: --pose-seed 901 in docs/goal_reaching.md)
  trials: 4
  trial_seed: 3
  perturbation:
    pose_jitter: 0.01
    angle_noise: 0.002
    torque_noise: 0.05
  jam: {window: 5.0, distance: 0.02}
  sample_period: 0.02
  calibration: {world: worlds/flat_3d.yaml, cycles: 5.0, drift: 0.0}
  goal: {distance: [0.4, 0.8], bearing: [-60, 60], tolerance: 0.15, start: 2.0, pose_source: truth}
