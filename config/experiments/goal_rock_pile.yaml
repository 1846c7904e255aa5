# Goal reaching in the rock pile (beyond the paper, issue 30): the pile and robot of
# rock_pile.yaml; at 2 s each trial's Traverse goal (the controller's action logic: heading
# control on the odometry through the teleop's steering offset, the compliance on) asks for a
# point 0.4-0.8 m away at -60..60 deg from the heading, drawn per pose and trial (the same for
# every strategy). The trial ends when the odometry says reached, when the goal is jammed
# (traverse.jam_*), or at 120 s. Judged against the true chassis: docs/goal_reaching.md.
experiment:
  name: goal_rock_pile
  launch: launch/experiment_rock_pile.yaml
  duration: 120.0
  strategies: [nc, pdc, ds, ds_pdc]
  poses: 5
  pose_seed: 401          # report poses (tuning: --pose-seed 911 in docs/goal_reaching.md)
  trials: 4
  trial_seed: 4
  perturbation:
    pose_jitter: 0.01
    angle_noise: 0.002
    torque_noise: 0.05
  jam: {window: 5.0, distance: 0.02}
  sample_period: 0.02
  calibration: {world: worlds/flat_3d.yaml, cycles: 5.0, drift: 0.0}
  goal: {distance: [0.4, 0.8], bearing: [-60, 60], tolerance: 0.15, start: 2.0}
