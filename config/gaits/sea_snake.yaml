# The gait library of the SEA Snake (16 modules, head module lateral; planes alternate).
# Each gait is a compound serpenoid per plane, in this project's convention:
#   theta(s, t) = offset + amplitude * sin(spatial_frequency * s - temporal_frequency * t + phase)
# with s = module index / 15 (0 at the head, 1 at the tail), rad per body length for
# spatial_frequency, rad/s for temporal_frequency (> 0: the wave runs head to tail, "forward").
#
# Source: CMU Biorobotics' snakelib, param/param/gait_param.yaml (kmkar31/snakelib), whose
# compound serpenoid is beta + A sin(wS n - wT t [+ delta on the odd plane]) per module n, times
# (-1)^floor(n/2) for the SEA/ReU modules' alternating mounting. Our URDF's joints are not
# flipped (every lateral axis +z, every dorsal axis +y), so the physical shape is the bracket and
# the conversion is, per plane (snakelib's odd plane is its lateral one, the even its dorsal):
#   amplitude = A, offset = beta, spatial_frequency = 15 wS (wS is per module; s is module/15),
#   temporal_frequency = |wT| (snakelib's signs are its joystick's defaults; here + is forward),
#   lateral phase = delta, dorsal phase = 0.
# Scaled to our robot: where A |wT| would exceed the SEA Snake's motor limit (2.2089 rad/s,
# params/sim_sea_snake_actuator.yaml) the temporal frequency is lowered to a 2.0 rad/s peak
# joint speed, keeping the planes' frequency ratio. Differences from the source are said per gait.
# Snakelib's rolling has wS = 0 (all joints in phase); windows need a wave, so 0.1 rad per body
# length stands for it (a 0.1 rad phase spread over the body).
#
# User gaits: add an entry in this form (or a file of your own: controller parameter gait_file).
gaits:
  paper_undulation:
    summary: "lateral undulation of the paper (Wang et al.): one wave per body, A0 = pi/5"
    lateral: {amplitude: 0.6283185307179586, spatial_frequency: 6.283185307179586, temporal_frequency: 1.5}
    dorsal: {amplitude: 0.0, spatial_frequency: 6.283185307179586, temporal_frequency: 1.5}
  lateral_undulation:
    summary: "snakelib's lateral undulation: two waves per body in the lateral plane"
    lateral: {amplitude: 0.6, spatial_frequency: 11.780972450961723, temporal_frequency: 1.0}
    dorsal: {amplitude: 0.0, spatial_frequency: 11.780972450961723, temporal_frequency: 2.0}
  linear_progression:
    summary: "a travelling vertical wave (snakelib's linear progression; its 0.25 rad lateral offset left out: it curls the body)"
    lateral: {amplitude: 0.0, spatial_frequency: 11.780972450961723, temporal_frequency: 1.2}
    dorsal: {amplitude: 0.9, spatial_frequency: 11.780972450961723, temporal_frequency: 2.2222222222222223}
  sidewinding:
    summary: "sidewinding: lateral and dorsal waves a quarter-wave apart; moves across the body"
    lateral: {amplitude: 0.6, spatial_frequency: 7.5, temporal_frequency: 3.3333333333333335, phase: 0.7853981633974483}
    dorsal: {amplitude: 0.6, spatial_frequency: 7.5, temporal_frequency: 3.3333333333333335}
  rolling:
    summary: "rolling: a body arc rotated about the body's axis (one roll per cycle)"
    lateral: {amplitude: 0.3, spatial_frequency: 0.1, temporal_frequency: 2.0, phase: 1.5707963267948966}
    dorsal: {amplitude: 0.3, spatial_frequency: 0.1, temporal_frequency: 2.0}
  rolling_helix:
    summary: "a rolling helix (pole climbing; on flat ground it rolls)"
    lateral: {amplitude: 1.3, spatial_frequency: 1.5, temporal_frequency: 1.0, phase: 1.5707963267948966}
    dorsal: {amplitude: 1.3, spatial_frequency: 1.5, temporal_frequency: 1.0}
  differential_turning:
    summary: "differential turning: turns in place (snakelib's; the sign of omega sets the direction)"
    lateral: {amplitude: 0.08, spatial_frequency: 7.853981633974483, temporal_frequency: 2.0, phase: -1.5707963267948966}
    dorsal: {amplitude: 0.3, spatial_frequency: 7.853981633974483, temporal_frequency: 2.0}
  reversal_turning:
    summary: "reversal turning (snakelib's): a large lateral wave over a dorsal one"
    lateral: {amplitude: 1.0, spatial_frequency: 7.853981633974483, temporal_frequency: 1.0, phase: 4.7123}
    dorsal: {amplitude: 0.3, spatial_frequency: 4.71238898038469, temporal_frequency: 1.0}
  slithering:
    summary: "slithering: lateral undulation with a dorsal wave at twice its frequency lifting the body"
    lateral: {amplitude: 0.4, spatial_frequency: 7.853981633974483, temporal_frequency: 1.25}
    dorsal: {amplitude: 0.8, spatial_frequency: 11.780972450961723, temporal_frequency: 2.5}
