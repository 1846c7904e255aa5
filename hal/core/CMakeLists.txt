# HAL core: feedback/command logic and the module bus interface (no middleware, no clock).
snake_dc_add_library(hal_core SOURCES src/hal_core.cpp PUBLIC_LIBS snake_dc::sea_model)
