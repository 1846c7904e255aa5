# snake_launch and the launch-file reader it shares with snake_experiment.
snake_dc_add_library(launch SOURCES src/launch_spec.cpp src/component_executables.cpp src/run_summary.cpp src/run_recorder.cpp
          src/node_supervisor.cpp src/lifecycle_driver.cpp src/node_state_monitor.cpp src/bag_recorder.cpp
  PUBLIC_LIBS snake_dc::runtime Eigen3::Eigen
  PRIVATE_LIBS snake_dc::yaml snake_dc::bag snake_dc::geometry nlohmann_json::nlohmann_json)
# One run of a launch file (snake_launch's program): the launch library and the components it can
# run in-process.
snake_dc_add_library(launch_session SOURCES src/launch_options.cpp src/launch_session.cpp src/run_artifacts.cpp
  PUBLIC_LIBS snake_dc::launch
  PRIVATE_LIBS snake_dc::video snake_dc::sim snake_dc::hal snake_dc::controller snake_dc::foxglove_bridge)
add_executable(snake_launch snake_launch.cpp)
target_link_libraries(snake_launch PRIVATE snake_dc::launch_session snake_dc::warnings)
# In build/tools, where it finds the component executables (../sim/component, ...) and plot_run.py.
set_target_properties(snake_launch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
install(TARGETS snake_launch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
