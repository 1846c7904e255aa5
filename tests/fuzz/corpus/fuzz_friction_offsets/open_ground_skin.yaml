# Regenerate: install/bin/snake_experiment config/experiments/peg_array_skin.yaml --strategies ds --calibrate-only
# (the real robot, controller.yaml, 5 gait cycles of NC on worlds/flat.yaml; docs/reproduction.md)
# friction offsets measured by snake_experiment's open-ground calibration on worlds/flat.yaml (rad)
lateral: -0.046601662303565716
lateral_regions: [-0.034035120934747934, -0.092709710438504331, -0.028429504915757048]
dorsal: 0
dorsal_regions: [0, 0, 0]
