# The peg board without its pegs: open ground for the friction calibration of the bare-module
# regime (experiment_peg_board.yaml), isotropic friction as there.
world:
  name: flat_board
  terrain: flat
  seed: 1
  ground_friction: 0.3
  lateral_friction: 0.3
  start: {x: 0.0, y: 0.0, heading: 0.0}
