# Controller: the paper's peg-array setting (lateral plane only, A0 = pi/5, eta = 2 pi -> three
# half-wave windows on the body, thresholds +-2 A0), strategy ds.
controller:
  ros__parameters:
    strategy: ds
    planar: true
    module_count: 16
    control_period: 0.005
    window_slope: 30.0
    window_margin: 0.2
    lateral:
      amplitude: 0.6283185307179586
      spatial_frequency: 6.283185307179586
      temporal_frequency: 1.5
      mass: 0.5
      damping: 3.0
      stiffness: 5.0
      torque_deadband: 0.05
      threshold_scale: 2.0
    friction_calibration: startup
    calibration_cycles: 2.0
