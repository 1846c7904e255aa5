# HAL under a lockstep simulator (read after hal.yaml). The command lifetime is wall time, the one
# input of a lockstep run that is not simulated: a controller answer slower than it (a loaded
# machine) gets the HAL's hold instead, and the run would differ. 2 s keeps the hold for a
# controller that is really gone.
hal:
  ros__parameters:
    command_lifetime: 2.0
