# Simulator in realtime mode (keeps pace with the wall clock): for loop-latency measurements and
# for driving the robot by hand. Override control_period for other rates.
sim:
  ros__parameters:
    world_file: worlds/peg_array.yaml
    mode: realtime
    physics_step: 0.001
    control_period: 0.005
