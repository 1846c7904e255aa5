# A figure eight for `snakectl teleop --script teleop/figure_eight.yaml` (and the teleop demo):
# crawl ahead, a left loop, a right loop, stop. linear_x m/s, angular_z rad/s (REP 103: > 0 is
# counter-clockwise), each step held for `duration` s of wall time (run the simulator in
# realtime mode: params/sim_realtime.yaml).
steps:
  - {duration: 3.0, linear_x: 0.05}
  - {duration: 26.0, linear_x: 0.05, angular_z: 0.5}
  - {duration: 26.0, linear_x: 0.05, angular_z: -0.5}
  - {duration: 2.0}
