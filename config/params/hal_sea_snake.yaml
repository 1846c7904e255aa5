# HAL on the SEA Snake's 16 modules through HEBI's C API: the module names head to tail and the
# family as CMU's snakelib_ros2 looks them up (snakelib_control/param/snake_params.yaml, "SEA":
# module_names, family "*", max_torque 7 N·m = calibration/sea_snake_spring8.yaml's torque_limit),
# feedback at 200 Hz as snakelib_ros2 reads it, HEBI's own command lifetime (0.25 s). Starts in hold.
hal:
  ros__parameters:
    bus: hebi
    hebi.imitation: false
    hebi.family: "*"
    hebi.names: [SA022, SA043, SA057, SA040, SA042, SA025, SA037, SA081, SA078, SA026, SA033, SA053, SA047, SA029, SA039, SA028]
    hebi.lookup_timeout: 5.0
    hebi.feedback_frequency: 200.0
    hebi.command_lifetime: 0.25
    safe_mode: hold
