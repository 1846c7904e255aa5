# HAL: default SEA snake calibration (16 modules, ids 1..16 in body order).
hal:
  ros__parameters:
    calibration_file: ""
    module_count: 16
    module_timeout: 0.5
    command_lifetime: 0.1
    configure_timeout: 5.0
    safe_mode: hold
    velocity_cutoff: 20.0
