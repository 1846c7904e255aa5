# Benchmarks: speed is measured here (medians and spreads), never in unit tests.
find_package(benchmark REQUIRED)
if(SNAKE_DC_BUILD_SIM)
  add_executable(sim_rtf sim_rtf.cpp)
  target_link_libraries(sim_rtf PRIVATE snake_dc::sim_core snake_dc::control_core snake_dc::runtime)
endif()
add_executable(control_step control_step.cpp)
target_link_libraries(control_step PRIVATE snake_dc::control_core benchmark::benchmark)
