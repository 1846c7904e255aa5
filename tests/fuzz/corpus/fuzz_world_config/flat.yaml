# Open flat ground: friction calibration and sanity runs.
world:
  name: flat
  terrain: flat
  seed: 1
  ground_friction: 0.1      # mu along the body (skin: slides easily forward)
  lateral_friction: 0.3     # mu across the body: anisotropy 3 (isotropic friction makes a serpenoid slither backward)
  start: {x: 0.0, y: 0.0, heading: 0.0}
