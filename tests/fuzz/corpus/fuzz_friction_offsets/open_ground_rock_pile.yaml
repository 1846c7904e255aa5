# Regenerate: install/bin/snake_experiment config/experiments/rock_pile.yaml --strategies ds --calibrate-only
# (the real robot, both planes, 5 gait cycles of NC on worlds/flat_rock_pile.yaml; docs/reproduction.md)
# friction offsets measured by snake_experiment's open-ground calibration on worlds/flat_rock_pile.yaml (rad)
lateral: -0.046851194462684376
lateral_regions: [-0.034058084607630719, -0.093081350740233146, -0.028824200132704741]
dorsal: 4.5799087278674413e-05
dorsal_regions: [1.3341514602498524e-05, -1.170982794403209e-06, 0.00011440753913586963]
