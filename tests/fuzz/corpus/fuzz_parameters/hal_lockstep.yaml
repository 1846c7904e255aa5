# HAL under a lockstep simulator (read after hal.yaml). The command lifetime and the module timeout
# are wall time, the inputs of a lockstep run that are not simulated: a controller answer slower
# than the lifetime (a loaded machine) gets the HAL's hold instead, and the run would differ. 2 s
# still catches a controller or a bus that is really gone.
hal:
  ros__parameters:
    command_lifetime: 2.0
    module_timeout: 2.0     # wall time too: a paused, loaded machine is not a dead bus
