# The one YAML config-file reader (file:line: key errors, duplicate and unknown keys refused).
snake_dc_add_library(yaml SOURCES src/yaml_reader.cpp PUBLIC_LIBS yaml-cpp)
