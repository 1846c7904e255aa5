# Benchmarks: speed is measured here (medians and spreads), never in unit tests.
find_package(benchmark REQUIRED)
if(SNAKE_DC_BUILD_SIM)
  add_executable(sim_rtf sim_rtf.cpp)
  target_link_libraries(sim_rtf PRIVATE snake_dc::sim_core snake_dc::controller_core snake_dc::runtime)
  # The speed anchor: MuJoCo (Debian libmujoco-dev) on the same scenes, in the same run. Not
  # through its CMake package: Debian 12's names /usr/include/libqhull_r, which nothing installs.
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
  find_library(MUJOCO_LIBRARY mujoco REQUIRED)
  add_executable(sim_vs_mujoco sim_vs_mujoco.cpp)
  target_include_directories(sim_vs_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(sim_vs_mujoco PRIVATE snake_dc::sim_core snake_dc::controller_core snake_dc::runtime ${MUJOCO_LIBRARY})
endif()
add_executable(control_step control_step.cpp)
target_link_libraries(control_step PRIVATE snake_dc::controller_core snake_dc::robot_model snake_dc::runtime
                                           benchmark::benchmark)
if(SNAKE_DC_HAVE_HEBI)
  # The loop through HEBI's imitation group (docs/performance.md, "Loop latency through HEBI").
  add_executable(hebi_loop_latency hebi_loop_latency.cpp ${PROJECT_SOURCE_DIR}/hal/component/src/hebi_bus_factory.cpp)
  target_link_libraries(hebi_loop_latency PRIVATE snake_dc::hal snake_dc::hal_hebi snake_dc::controller)
  add_dependencies(hebi_loop_latency snake_controller)
endif()
if(SNAKE_DC_BUILD_SIM)
  # The C++ side of python_binding.py (the same calls the Python module makes).
  add_executable(loop_pieces loop_pieces.cpp)
  target_link_libraries(loop_pieces PRIVATE snake_dc::controller snake_dc::sim snake_dc::hal snake_dc::runtime)
endif()
