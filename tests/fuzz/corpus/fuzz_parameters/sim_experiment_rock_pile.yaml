# Simulator on the experiments' rock pile (random start poses, see worlds/experiment_rock_pile.yaml).
sim:
  ros__parameters:
    world_file: worlds/experiment_rock_pile.yaml
