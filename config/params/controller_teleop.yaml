# Controller for driving by hand (launch/teleop_demo.yaml): the paper's gait and compliance with
# both planes active, so cmd_vel's sidewinding (linear.y) and turn in place (angular.z alone)
# have their gaits. NC: on open ground DS has nothing to react to, and without a friction
# calibration its absition drifts into PDC (in clutter: strategy ds with a calibration file).
controller:
  ros__parameters:
    strategy: nc
    planar: false
    gait: paper_undulation
    friction_calibration: none
