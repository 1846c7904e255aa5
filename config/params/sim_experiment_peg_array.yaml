# Simulator on the experiments' peg field (random start poses, see worlds/experiment_peg_array.yaml).
sim:
  ros__parameters:
    world_file: worlds/experiment_peg_array.yaml
