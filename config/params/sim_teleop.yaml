# Simulator for driving by hand: open 3D ground with the outdoor skin, at the wall clock's pace
# (a teleop's twists and the controller's deadman live in wall time, as on the robot).
sim:
  ros__parameters:
    world_file: worlds/flat_3d.yaml
    mode: realtime
