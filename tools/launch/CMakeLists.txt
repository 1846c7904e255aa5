# snake_launch and the launch-file reader it shares with snake_experiment.
snake_dc_add_library(launch SOURCES src/launch_spec.cpp src/component_executables.cpp src/run_summary.cpp src/run_recorder.cpp
          src/node_supervisor.cpp src/lifecycle_driver.cpp src/node_state_monitor.cpp src/bag_recorder.cpp
          src/traverse_goal_sender.cpp src/start_stop_stress.cpp src/participant_ids.cpp
  PUBLIC_LIBS snake_dc::runtime Eigen3::Eigen
  PRIVATE_LIBS snake_dc::yaml snake_dc::bag snake_dc::geometry nlohmann_json::nlohmann_json)
# One run of a launch file (snake_launch's program): the launch library and the components it can
# run in-process.
snake_dc_add_library(launch_session SOURCES src/launch_options.cpp src/launch_session.cpp src/controller_summary.cpp
  PUBLIC_LIBS snake_dc::launch
  PRIVATE_LIBS snake_dc::video snake_dc::sim snake_dc::hal snake_dc::controller snake_dc::foxglove_bridge)
snake_dc_add_program(snake_launch SOURCES snake_launch.cpp LIBS snake_dc::launch_session)
# The start-stop stress of the nodes and of snake_launch (docs/reliability.md "Start-stop stress").
snake_dc_add_program(snake_lifecycle_stress SOURCES lifecycle_stress.cpp LIBS snake_dc::launch_session)
