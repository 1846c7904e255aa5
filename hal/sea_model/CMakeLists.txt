# SEA model: module calibration and the series-elastic actuator as pure functions (shared by the
# HAL and the simulator).
snake_dc_add_library(sea_model SOURCES src/module_calibration.cpp src/sea_module_model.cpp PRIVATE_LIBS snake_dc::yaml)
