# HAL: the SEA Snake's modules (16, ids 1..16 in body order) with the real robot's series spring
# (8 N·m/rad, calibration/sea_snake_spring8.yaml; the simulated modules have the same,
# params/sim_sea_snake_actuator.yaml).
hal:
  ros__parameters:
    calibration_file: calibration/sea_snake_spring8.yaml
    module_count: 16
    module_timeout: 0.5
    command_lifetime: 0.1
    configure_timeout: 5.0
    safe_mode: hold
    velocity_cutoff: 20.0
