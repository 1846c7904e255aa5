# The peg board as the paper ran it: bare modules (no skin, Fig. 1b shows the skin only outdoors),
# so friction on the board is isotropic and the pegs are what propels the robot. Same pegs as
# experiment_peg_array.yaml (world seed 7); mu 0.3 for aluminium shells on the board is an
# assumption (no published value), the same as the skin's across-body mu.
world:
  name: experiment_peg_board
  terrain: peg_array
  seed: 7
  ground_friction: 0.3      # bare modules: isotropic
  lateral_friction: 0.3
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
