# Open ground with the rock pile's skin friction: the friction calibration of the rock-pile
# experiments (the paper calibrates "several gait cycles on the ground" before the trials).
world:
  name: flat_rock_pile
  terrain: flat
  seed: 1
  ground_friction: 0.2
  lateral_friction: 0.6
  start: {x: 0.0, y: 0.0, heading: 0.0}
