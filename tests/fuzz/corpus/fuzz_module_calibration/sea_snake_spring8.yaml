# The SEA Snake's modules with the series spring of HEBI's SEA Snake gain scripts (springconstant
# 8.0 N·m/rad, setSEASnakeGains_DirectPWM.m), ids 1..16 in body order. Used with
# params/sim_sea_snake_actuator.yaml, whose simulated springs have the same stiffness.
defaults: {spring_stiffness: 8.0}
modules:
  - {id: 1, order: 0}
  - {id: 2, order: 1}
  - {id: 3, order: 2}
  - {id: 4, order: 3}
  - {id: 5, order: 4}
  - {id: 6, order: 5}
  - {id: 7, order: 6}
  - {id: 8, order: 7}
  - {id: 9, order: 8}
  - {id: 10, order: 9}
  - {id: 11, order: 10}
  - {id: 12, order: 11}
  - {id: 13, order: 12}
  - {id: 14, order: 13}
  - {id: 15, order: 14}
  - {id: 16, order: 15}
