# The peg-array comparison on a denser field (14 pegs per m², at least 12 cm apart), where NC
# jams: the paper reports NC "frequently ... jammed between terrain features", which the default
# field (8 per m²) rarely does in this simulator. Same strategies, poses, trials and seeds as
# peg_array.yaml; only the world differs (docs/reproduction.md).
experiment:
  name: peg_array_dense
  launch: launch/experiment_peg_array.yaml
  overrides:
    sim: ["world_file:=worlds/experiment_peg_array_dense.yaml"]
  duration: 120.0
  strategies: [nc, ndc, pdc, ds, ds_pdc]   # ds_pdc: beyond the paper (docs/reproduction.md)
  poses: 5
  pose_seed: 101
  trials: 4
  trial_seed: 1
  perturbation:
    pose_jitter: 0.01
    angle_noise: 0.002
    torque_noise: 0.05
  jam: {window: 5.0, distance: 0.02}
  sample_period: 0.02
  calibration: {world: worlds/flat.yaml, cycles: 5.0, drift: 120.0}
