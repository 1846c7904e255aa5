# The peg array of the experiments: the demo's field (4 cm pegs, 8 per m², at least 18 cm apart),
# large enough around the start region that a random heading stays among pegs for 120 s.
world:
  name: experiment_peg_array
  terrain: peg_array
  seed: 7
  ground_friction: 0.1      # mu along the body (see peg_array.yaml)
  lateral_friction: 0.3     # mu across the body
  obstacle_friction: 0.2
  pegs:
    layout: random
    radius: 0.02
    height: 0.15
    density: 8.0
    min_gap: 0.18
    region: {x_min: -9.0, x_max: 9.0, y_min: -9.0, y_max: 9.0}
  start:
    random: true
    region: {x_min: -1.0, x_max: 1.0, y_min: -1.0, y_max: 1.0}
    clearance: 0.02
