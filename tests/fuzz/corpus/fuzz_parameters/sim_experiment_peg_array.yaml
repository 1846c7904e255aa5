# Simulator on the experiments' peg field as the paper ran it: bare modules on the board
# (worlds/experiment_peg_board.yaml; the outdoor skin's field: experiments/peg_array_skin.yaml).
sim:
  ros__parameters:
    world_file: worlds/experiment_peg_board.yaml
