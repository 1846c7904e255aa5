# 3D rock pile (the paper's second environment): rotated boxes partly sunk into the ground.
world:
  name: rock_pile
  terrain: rock_pile
  seed: 3
  ground_friction: 0.1      # the skin along the body: the same skin as on the peg field (docs/reproduction.md: with
                            # the real joint stiffness the robot cannot crawl on open ground at 0.2 / 0.6)
  lateral_friction: 0.3     # across the body: anisotropy 3 (without it a serpenoid slithers backward)
  obstacle_friction: 0.6    # a cap: rocks take the skin's coefficients
  rocks:
    count: 60
    size_min: 0.04
    size_max: 0.12
    pile_height: 0.05
    region: {x_min: -0.5, x_max: 2.5, y_min: -1.0, y_max: 1.0}
  start: {x: 0.0, y: 0.0, heading: 0.0}
