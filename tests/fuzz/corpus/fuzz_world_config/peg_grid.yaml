# Regular peg grid, 30 cm pitch.
world:
  name: peg_grid
  terrain: peg_array
  seed: 1
  ground_friction: 0.1
  lateral_friction: 0.3
  pegs:
    layout: grid
    radius: 0.02
    spacing: 0.30
    region: {x_min: -1.05, x_max: 3.0, y_min: -1.05, y_max: 1.05}
  start: {x: 0.15, y: 0.0, heading: 0.0}   # between two peg rows
