# 3D rock pile (the paper's second environment): rotated boxes partly sunk into the ground.
world:
  name: rock_pile
  terrain: rock_pile
  seed: 3
  ground_friction: 0.2      # the skin along the body (rough rock outdoors; same anisotropy 3 as the peg array)
  lateral_friction: 0.6     # across the body: without anisotropy a serpenoid slithers backward (tested)
  obstacle_friction: 0.6    # a cap: rocks take the skin's coefficients
  rocks:
    count: 60
    size_min: 0.04
    size_max: 0.12
    pile_height: 0.05
    region: {x_min: -0.5, x_max: 2.5, y_min: -1.0, y_max: 1.0}
  start: {x: 0.0, y: 0.0, heading: 0.0}
