# SROS2 access-control policies: read, turn into DDS permissions, generate from a graph. No DDS.
find_package(tinyxml2 REQUIRED)
snake_dc_add_library(security
  SOURCES src/security_policy.cpp
  PRIVATE_LIBS tinyxml2::tinyxml2)
