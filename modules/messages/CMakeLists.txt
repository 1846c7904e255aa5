# The frames <-> snake_msgs (the HAL's DDS bus and the simulator component speak it).
snake_dc_add_library(module_messages SOURCES src/module_messages.cpp PUBLIC_LIBS snake_dc::modules snake_dc::interfaces)
