# The gait library's signature motions (config/gaits/sea_snake.yaml) on open 3D ground with the
# outdoor skin (worlds/flat_3d.yaml: mu 0.1 along, 0.3 across the body), both planes active, NC.
# Run one gait with  -p controller:gait:=<name>  (tests/experiment/test_gait_signatures.cpp;
# the table in docs/gaits.md). 10 s each, one random start (pose seed 901: used for nothing else).
experiment:
  name: gaits_flat
  launch: launch/experiment_peg_array.yaml
  overrides:
    sim: ["world_file:=worlds/flat_3d.yaml"]
    controller: ["planar:=false", "friction_calibration:=none", "gait:=paper_undulation"]
  duration: 10.0
  strategies: [nc]
  poses: 1
  pose_seed: 901
  trials: 1
  trial_seed: 1
  perturbation:
    pose_jitter: 0.0
    angle_noise: 0.0
    torque_noise: 0.0
  jam: {window: 5.0, distance: 0.02}
  sample_period: 0.02
