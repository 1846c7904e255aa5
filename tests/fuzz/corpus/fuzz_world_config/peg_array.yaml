# Planar random peg array (the paper's first environment): 4 cm pegs, at least 20 cm apart.
world:
  name: peg_array
  terrain: peg_array
  seed: 7
  ground_friction: 0.1      # mu along the body (skin: slides easily forward)
  lateral_friction: 0.3     # mu across the body: anisotropy 3 (isotropic friction makes a serpenoid slither backward)
  obstacle_friction: 0.2
  pegs:
    layout: random
    radius: 0.02
    height: 0.15
    density: 8.0            # pegs per m²
    min_gap: 0.18           # free space between peg surfaces, m
    region: {x_min: -1.2, x_max: 9.0, y_min: -2.0, y_max: 2.0}   # ~330 pegs: the demo stays in them for 120 s
  start: {x: 0.0, y: 0.0, heading: 0.0, clearance: 0.02}
