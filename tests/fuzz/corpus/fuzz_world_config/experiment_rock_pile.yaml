# The rock pile of the experiments: the demo pile's density (10 rocks per m², 4-12 cm, partly sunk)
# over 6 x 6 m, so a random start pose and heading stays on rocks for 120 s.
world:
  name: experiment_rock_pile
  terrain: rock_pile
  seed: 3
  ground_friction: 0.1      # the skin along the body: the same skin as on the peg field (docs/reproduction.md: with
                            # the real joint stiffness the robot cannot crawl on open ground at 0.2 / 0.6)
  lateral_friction: 0.3     # across the body: anisotropy 3 (without it a serpenoid slithers backward)
  obstacle_friction: 0.6    # a cap: rocks take the skin's coefficients
  rocks:
    count: 360
    size_min: 0.04
    size_max: 0.12
    pile_height: 0.05
    region: {x_min: -3.0, x_max: 3.0, y_min: -3.0, y_max: 3.0}
  start:
    random: true
    region: {x_min: -0.5, x_max: 0.5, y_min: -0.5, y_max: 0.5}
