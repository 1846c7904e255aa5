# Pure: frames, modes, faults, SEA actuator physics. No DDS, YAML or clock.
snake_dc_add_library(modules SOURCES src/sea_actuator.cpp)
