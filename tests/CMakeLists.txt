find_package(GTest REQUIRED)
include(GoogleTest)

# A DDS domain of its own for every test process (helpers/test_domain.cpp), linked into each test.
add_library(snake_dc_test_domain OBJECT helpers/test_domain.cpp)

# snake_dc_add_test(NAME SOURCES... LIBS ...): one gtest executable; every TEST becomes a ctest
# entry (discovered before the test run, so a crash names its test).
function(snake_dc_add_test name)
  # RUN_SERIAL: a test that takes both cores (worker processes) runs alone, not next to the
  # timing-sensitive DDS tests.
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:snake_dc_test_domain>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main snake_dc::warnings)
  # Where tests find the project's files and executables (compiled in: ctest's ENVIRONMENT list
  # does not survive gtest_discover_tests' PROPERTIES).
  target_compile_definitions(${name} PRIVATE
    SNAKE_DC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SNAKE_DC_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set(serial FALSE)
  if(ARG_RUN_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" RUN_SERIAL ${serial})
endfunction()

snake_dc_add_test(test_controller_core
  SOURCES controller/test_activation_windows.cpp controller/test_shape_admittance.cpp
          controller/test_controller.cpp controller/test_controller_params.cpp
          controller/test_body_regions.cpp controller/test_joint_state_step.cpp controller/test_gait_transitions.cpp
          controller/test_teleop.cpp controller/test_body_odometry.cpp controller/test_pose_filter.cpp
          controller/test_traverse_goal.cpp
  LIBS snake_dc::controller_core snake_dc::robot_model snake_dc::runtime LABELS core)
# Own executable: it replaces the global operator new.
snake_dc_add_test(test_controller_step_allocation
  SOURCES controller/test_step_allocation.cpp LIBS snake_dc::controller_core LABELS core)

snake_dc_add_test(test_yaml SOURCES common/yaml/test_yaml_reader.cpp LIBS snake_dc::yaml LABELS common)

snake_dc_add_test(test_runtime_pure
  SOURCES runtime/test_lifecycle_state_machine.cpp runtime/test_parameters.cpp runtime/test_parameter_table.cpp
          runtime/test_rate_loop.cpp runtime/test_child_process.cpp
          runtime/test_command_line.cpp runtime/test_parameter_services.cpp runtime/test_service_wire.cpp
          runtime/test_action_goals.cpp runtime/test_shared_memory_leftovers.cpp
  LIBS snake_dc::runtime LABELS runtime)

add_executable(dds_echo_peer helpers/dds_echo_peer.cpp)
target_link_libraries(dds_echo_peer PRIVATE snake_dc::runtime)
snake_dc_add_test(test_interfaces
  SOURCES interfaces/test_type_names.cpp interfaces/test_roundtrip.cpp
          interfaces/test_loopback_profile.cpp
  LIBS snake_dc::runtime LABELS interfaces)
add_dependencies(test_interfaces dds_echo_peer)

add_library(snake_dc_test_probe STATIC helpers/lifecycle_probe.cpp)
target_link_libraries(snake_dc_test_probe PUBLIC snake_dc::runtime)
add_executable(lifecycle_probe helpers/lifecycle_probe_main.cpp)
target_link_libraries(lifecycle_probe PRIVATE snake_dc_test_probe)
snake_dc_add_test(test_runtime_dds
  SOURCES runtime/test_lifecycle_node.cpp runtime/test_component_process.cpp runtime/test_dds_participant.cpp
          runtime/test_min_period_filter.cpp runtime/test_action_server.cpp runtime/test_udp_unless_shared_memory.cpp
  LIBS snake_dc_test_probe LABELS runtime)
add_executable(min_period_publisher helpers/min_period_publisher_main.cpp)
target_link_libraries(min_period_publisher PRIVATE snake_dc::runtime snake_dc::warnings)
add_dependencies(test_runtime_dds lifecycle_probe snakectl min_period_publisher)

snake_dc_add_test(test_modules SOURCES modules/test_sea_actuator.cpp modules/test_module_messages.cpp
  LIBS snake_dc::module_messages LABELS modules)
# How a body lies: the virtual chassis and the chain's forward kinematics (common/geometry).
snake_dc_add_test(test_geometry SOURCES common/geometry/test_virtual_chassis.cpp LIBS snake_dc::geometry LABELS common)
snake_dc_add_test(test_robot_model SOURCES common/robot_model/test_urdf_chain.cpp LIBS snake_dc::robot_model snake_dc::runtime LABELS common)
snake_dc_add_test(test_hal_core
  SOURCES hal/test_joint_mapping.cpp hal/test_module_calibration.cpp hal/test_hal_core.cpp hal/test_gyro_offset_estimator.cpp
  LIBS snake_dc::hal_core LABELS hal)
# The layers of docs/architecture.md, from CMake's own dependency graph of the targets.
add_test(NAME architecture_layers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/layers_scratch)
set_tests_properties(architecture_layers PROPERTIES TIMEOUT 120 LABELS architecture)
# Every path the README and docs/ name exists in the repository; none points outside it.
add_test(NAME doc_paths COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_doc_paths.py ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_paths PROPERTIES TIMEOUT 60 LABELS architecture)

if(SNAKE_DC_BUILD_SIM)
  snake_dc_add_test(test_simulator SOURCES sim/test_snake_simulator.cpp sim/test_module_imu.cpp sim/test_sea_snake_robot.cpp sim/test_scene_messages.cpp sim/test_world_config.cpp sim/test_contact_geometry.cpp
    sim/test_simulator_component.cpp sim/test_loop_latency_meter.cpp
    LIBS snake_dc::sim snake_dc::controller_core snake_dc::robot_model LABELS sim TIMEOUT 300)
endif()

snake_dc_add_test(test_controller_loop SOURCES controller/test_controller_loop.cpp LIBS snake_dc::controller
  LABELS controller)
snake_dc_add_test(test_controller_component SOURCES controller/test_controller_component.cpp
  controller/test_gait_library_file.cpp controller/test_joy_mapping_file.cpp controller/test_odometry_publisher.cpp
  controller/test_traverse_server.cpp
  LIBS snake_dc::controller LABELS controller)
if(SNAKE_DC_BUILD_SIM)
  snake_dc_add_test(test_hal_with_simulator SOURCES hal/test_hal_with_simulator.cpp hal/test_dds_module_bus.cpp
    LIBS snake_dc::hal snake_dc::sim LABELS hal TIMEOUT 180)
  snake_dc_add_test(test_e2e SOURCES e2e/test_bringup.cpp e2e/test_command_lines.cpp e2e/test_run_recording.cpp
    e2e/test_teleop.cpp e2e/test_traverse.cpp
    architecture/test_component_headers.cpp
    LIBS snake_dc::runtime snake_dc::geometry nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 400)
  add_dependencies(test_e2e snake_launch snake_sim snake_hal snake_controller snake_experiment snakectl
    snake_foxglove_bridge)
  if(SNAKE_DC_BUILD_BENCHMARKS)
    add_dependencies(test_e2e sim_rtf control_step)
  endif()
  snake_dc_add_test(test_faults SOURCES faults/test_process_lifetimes.cpp faults/test_component_faults.cpp
    faults/test_hostile_input.cpp
    LIBS snake_dc::sim snake_dc::hal snake_dc::controller snake_dc::launch nlohmann_json::nlohmann_json LABELS faults
    TIMEOUT 200)
  add_dependencies(test_faults snake_launch snake_sim snake_hal snake_controller)
  snake_dc_add_test(test_launch SOURCES launch/test_launch_spec.cpp launch/test_run_summary.cpp
    launch/test_run_recorder.cpp launch/test_node_supervisor.cpp launch/test_node_state_monitor.cpp
    launch/test_launch_session.cpp launch/test_start_stop_stress.cpp launch/test_lifecycle_driver.cpp
    launch/test_participant_ids.cpp
    LIBS snake_dc::launch snake_dc::sim snake_dc_test_probe nlohmann_json::nlohmann_json LABELS launch)
  add_dependencies(test_launch snake_sim snake_hal snake_controller lifecycle_probe snake_launch snake_lifecycle_stress
    snake_foxglove_bridge)
endif()

# The installed CMake package works from another project (find_package(snake_dc)).
add_test(NAME installed_package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/check.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer)
set_tests_properties(installed_package_consumer PROPERTIES TIMEOUT 300 LABELS package)
snake_dc_add_test(test_hal_component SOURCES hal/test_hal_component.cpp LIBS snake_dc::hal LABELS hal)

if(SNAKE_DC_BUILD_SIM)
  snake_dc_add_test(test_experiment SOURCES experiment/test_experiment.cpp experiment/test_snake_experiment.cpp experiment/test_study_folder.cpp
    experiment/test_study_options.cpp
    LIBS snake_dc::experiment snake_dc::runtime nlohmann_json::nlohmann_json LABELS experiment TIMEOUT 300)
  add_dependencies(test_experiment snake_experiment snake_launch snake_sim snake_hal snake_controller)
  # The gait library's signature motions on open 3D ground.
  snake_dc_add_test(test_gait_signatures SOURCES experiment/test_gait_signatures.cpp LIBS snake_dc::runtime
    LABELS experiment TIMEOUT 300)
  add_dependencies(test_gait_signatures snake_experiment snake_launch snake_sim snake_hal snake_controller)
  # The 3D contact model's outcome against the LCP model it replaced (40 rock-pile trials).
  snake_dc_add_test(test_rock_pile_outcome SOURCES experiment/test_rock_pile_outcome.cpp LIBS snake_dc::runtime LABELS experiment
    TIMEOUT 900 RUN_SERIAL)
  add_dependencies(test_rock_pile_outcome snake_experiment snake_launch snake_sim snake_hal snake_controller)
  # tools/slurm on a single-node Slurm the test starts (root; skipped otherwise).
  snake_dc_add_test(test_slurm_study SOURCES slurm/test_slurm_study.cpp LIBS snake_dc::runtime LABELS slurm TIMEOUT 600
    RUN_SERIAL)
  add_dependencies(test_slurm_study snake_experiment snake_launch snake_sim snake_hal snake_controller)
  # Two network namespaces as two hosts (root and iproute2; skipped otherwise).
  snake_dc_add_test(test_multi_host SOURCES dds/test_multi_host.cpp LIBS snake_dc::runtime LABELS dds TIMEOUT 120)
  add_dependencies(test_multi_host snake_sim snakectl)
  snake_dc_add_test(test_foxglove_protocol SOURCES foxglove_bridge/test_foxglove_protocol.cpp
    LIBS snake_dc::foxglove_bridge LABELS foxglove_bridge)
  # The Foxglove bridge read by npm's @foxglove/ws-protocol client (tests/foxglove_bridge/package-lock.json).
  snake_dc_add_test(test_foxglove_bridge SOURCES foxglove_bridge/test_foxglove_bridge.cpp
    LIBS snake_dc::runtime snake_dc::interfaces nlohmann_json::nlohmann_json LABELS e2e foxglove_bridge TIMEOUT 540)
  add_dependencies(test_foxglove_bridge snake_launch snake_sim snake_hal snake_controller snake_foxglove_bridge)
  # SROS2 policies -> DDS permissions, without DDS.
  snake_dc_add_test(test_security_policy SOURCES security/test_security_policy.cpp LIBS snake_dc::security
    LABELS security)
  # DDS Security with a keystore made by snakectl (openssl).
  snake_dc_add_test(test_dds_security SOURCES security/test_dds_security.cpp LIBS snake_dc::runtime snake_dc::security nlohmann_json::nlohmann_json
    LABELS security TIMEOUT 200)
  add_dependencies(test_dds_security snake_launch snake_sim snake_hal snake_controller snakectl snake_foxglove_bridge)
  # The same two hosts over a bad link: link_impairment (an NFQUEUE stand-in for tc netem) needs
  # libnetfilter-queue; without it the test skips, naming the package.
  find_path(NETFILTER_QUEUE_INCLUDE_DIR libnetfilter_queue/libnetfilter_queue.h)
  find_library(NETFILTER_QUEUE_LIBRARY netfilter_queue)
  find_library(NFNETLINK_LIBRARY nfnetlink)
  if(NETFILTER_QUEUE_INCLUDE_DIR AND NETFILTER_QUEUE_LIBRARY AND NFNETLINK_LIBRARY)
    add_executable(link_impairment helpers/link_impairment.cpp)
    target_include_directories(link_impairment PRIVATE ${NETFILTER_QUEUE_INCLUDE_DIR})
    target_link_libraries(link_impairment PRIVATE ${NETFILTER_QUEUE_LIBRARY} ${NFNETLINK_LIBRARY} CLI11::CLI11)
  endif()
  snake_dc_add_test(test_network_faults SOURCES faults/test_network_faults.cpp
    LIBS snake_dc::runtime nlohmann_json::nlohmann_json LABELS faults TIMEOUT 300)
  add_dependencies(test_network_faults snake_launch snake_sim snake_hal snake_controller)
  if(TARGET link_impairment)
    add_dependencies(test_network_faults link_impairment)
  endif()
endif()

# Every colcon option and event handler that ./run's build line passes is known to the installed
# colcon (a missing extension package fails here by name, not as colcon's usage dump).
add_test(NAME setup_colcon_options COMMAND ${PROJECT_SOURCE_DIR}/run check-colcon)
set_tests_properties(setup_colcon_options PROPERTIES TIMEOUT 60 LABELS setup)

# ROS 2 interoperability, read by an independent DDS stack: a Cyclone DDS client (Debian
# cyclonedds-dev, idlc from cyclonedds-tools) with its own IDL of the ROS 2 wire types.
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET ros2_wire_cyclonedds_sources FILES interop/ros2_wire_cyclonedds.idl
              DEFAULT_EXTENSIBILITY final)
add_library(ros2_wire_cyclonedds STATIC)  # generated C, compiled without the project's warnings
target_link_libraries(ros2_wire_cyclonedds PUBLIC ros2_wire_cyclonedds_sources CycloneDDS::ddsc)
snake_dc_add_test(test_interop_cyclonedds SOURCES interop/test_cyclonedds_client.cpp
  LIBS snake_dc::runtime snake_dc::geometry ros2_wire_cyclonedds LABELS interop TIMEOUT 120)
add_dependencies(test_interop_cyclonedds snake_controller snake_launch snake_sim snake_hal)
snake_dc_add_test(test_interop_fastrtps SOURCES interop/test_fastrtps_client.cpp
  LIBS snake_dc::runtime LABELS interop TIMEOUT 120)
add_dependencies(test_interop_fastrtps snake_controller snake_hal snake_sim)

# Recordings: the MCAP writer against the specification, its own reader and npm's @mcap/core.
snake_dc_add_test(test_bag SOURCES bag/test_mcap_writer.cpp
  LIBS snake_dc::bag snake_dc::runtime nlohmann_json::nlohmann_json LABELS bag)
if(SNAKE_DC_BUILD_SIM)  # the recorder is snake_launch's
  snake_dc_add_test(test_bag_play SOURCES bag/test_bag_play.cpp LIBS snake_dc::launch snake_dc::bag LABELS bag)
  add_dependencies(test_bag_play snakectl)
endif()

# run.mp4: frames, size and content checked with ffmpeg's own ffprobe and decoder.
snake_dc_add_test(test_video SOURCES video/test_run_video.cpp LIBS snake_dc::video snake_dc::runtime LABELS video)

# The HAL's HEBI bus through HEBI's C API (its imitation group; lookups only in network namespaces
# the tests make): built and run where the build has the HEBI bus (CI: ../shared/vendor/hebi).
if(SNAKE_DC_HAVE_HEBI)
  snake_dc_add_test(test_hal_hebi SOURCES hal/hebi/test_hebi_module_bus.cpp hal/hebi/test_hal_on_hebi_imitation.cpp
    hal/hebi/test_hebi_lookup.cpp ${PROJECT_SOURCE_DIR}/hal/component/src/hebi_bus_factory.cpp
    LIBS snake_dc::hal_hebi snake_dc::hal snake_dc::controller HEBI::hebi LABELS hebi)
  add_dependencies(test_hal_hebi snake_hal snakectl)
endif()
# The 3D run video (snake_launch --video-3d): frames per sim time, the body where the ground truth is.
add_test(NAME run_video_3d COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/check_run_video_3d.py
         $<TARGET_FILE_DIR:snake_launch> ${PROJECT_SOURCE_DIR})
set_tests_properties(run_video_3d PROPERTIES LABELS "video;e2e" TIMEOUT 900)
# The Python module (import snake_dc): pytest from Debian, on the package as built.
if(TARGET _snake_dc)
  add_test(NAME python_module COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES LABELS "python;experiment" TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SNAKE_DC_BIN=$<TARGET_FILE_DIR:snake_experiment>")
endif()
# `source install/setup.bash` is all a new shell needs for `import snake_dc` (skipped without a
# colcon install beside the build).
if(TARGET _snake_dc)
  add_test(NAME python_from_setup_bash COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/import_after_setup_bash.sh
                                               ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_from_setup_bash PROPERTIES LABELS python SKIP_RETURN_CODE 77)
endif()
