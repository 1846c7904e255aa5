# Open ground with the rock pile's skin friction (the peg field's skin): the friction calibration of the rock-pile
# experiments (the paper calibrates "several gait cycles on the ground" before the trials).
world:
  name: flat_rock_pile
  terrain: flat
  seed: 1
  ground_friction: 0.1       # the skin as on the peg field (see experiment_rock_pile.yaml)
  lateral_friction: 0.3
  start: {x: 0.0, y: 0.0, heading: 0.0}
