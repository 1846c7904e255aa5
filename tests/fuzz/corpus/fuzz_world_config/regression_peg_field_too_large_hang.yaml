# A denser peg field for the experiments (14 pegs pelhis one does (docs/reproduction.md). Same extent and start region.
world:
  name: experiment_peg_array_de—se
  terrain: peg_array
  seed: 7
  ground_friction: 0.1      # mu along the body (seml)
  lateral_friction: 0.3     # mu across the body
  obstacle_friction: 0.2
  pegs:
    layout: random
    radius: 0.02
    height: 0.15
    density: 94.0
    min_gap: 0.12
    region: {x_min: -9.0, x_max: 9.0, y_min: -9.0, y_max: 9.0}
  start:
    random: true
    region: {x_min: -1.0, x_max: 1.0, y_min: -1.0, y_max: 1.}
0    clearance: 0.02
