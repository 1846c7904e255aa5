<?xml version="1.0" encoding="UTF-8"?>
<!-- snake_dc's default SROS2 access-control policy (format 0.2.0, ros2/sros2 policy.xsd), for the
     namespace /snake (snakectl's global namespace option reads it for another one).
     `snakectl security create_enclave` takes an enclave's permissions from here.
     The four component enclaves are exactly what `snakectl security generate_policy` writes for
     the running demo (./run demo: with the live view) (each may use only the topics and services it was seen using; the test
     SecuredSystem.ShippedPolicyIsWhatTheRunningGraphUses regenerates and compares their DDS
     grants; the controller's Traverse action is written as SROS2's <actions execute>, which grants
     the same action services and topics generate_policy lists one by one). A launch file's
     `traverse:` goal is sent by snake_launch: under security give its enclave
     <actions call="ALLOW"><action>traverse</action></actions>.
     The tool enclaves below them are written by hand. -->
<policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <enclaves>
    <enclave path="/snake/controller">
      <profiles>
        <profile ns="/snake" node="controller">
          <services reply="ALLOW">
            <service>~/change_state</service>
            <service>~/describe_parameters</service>
            <service>~/get_available_states</service>
            <service>~/get_available_transitions</service>
            <service>~/get_parameter_types</service>
            <service>~/get_parameters</service>
            <service>~/get_state</service>
            <service>~/list_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
          </services>
          <topics publish="ALLOW">
            <topic>/diagnostics</topic>
            <topic>/parameter_events</topic>
            <topic>/tf</topic>
            <topic>controller_state</topic>
            <topic>joint_commands</topic>
            <topic>odom</topic>
            <topic>~/transition_event</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>cmd_vel</topic>
            <topic>external_pose</topic>
            <topic>gait</topic>
            <topic>goal_pose</topic>
            <topic>imu</topic>
            <topic>joint_states</topic>
            <topic>joy</topic>
            <topic>robot_description</topic>
          </topics>
          <actions execute="ALLOW">
            <action>traverse</action>
          </actions>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/snake/hal">
      <profiles>
        <profile ns="/snake" node="hal">
          <services reply="ALLOW">
            <service>~/change_state</service>
            <service>~/describe_parameters</service>
            <service>~/get_available_states</service>
            <service>~/get_available_transitions</service>
            <service>~/get_parameter_types</service>
            <service>~/get_parameters</service>
            <service>~/get_state</service>
            <service>~/list_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
          </services>
          <topics publish="ALLOW">
            <topic>/diagnostics</topic>
            <topic>/parameter_events</topic>
            <topic>hal_diagnostics</topic>
            <topic>imu</topic>
            <topic>joint_states</topic>
            <topic>module_commands</topic>
            <topic>~/transition_event</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>joint_commands</topic>
            <topic>module_feedback</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/snake/sim">
      <profiles>
        <profile ns="/snake" node="sim">
          <services reply="ALLOW">
            <service>~/change_state</service>
            <service>~/describe_parameters</service>
            <service>~/get_available_states</service>
            <service>~/get_available_transitions</service>
            <service>~/get_parameter_types</service>
            <service>~/get_parameters</service>
            <service>~/get_state</service>
            <service>~/list_parameters</service>
            <service>~/reset</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
          </services>
          <topics publish="ALLOW">
            <topic>/clock</topic>
            <topic>/diagnostics</topic>
            <topic>/parameter_events</topic>
            <topic>/tf</topic>
            <topic>ground_truth</topic>
            <topic>module_feedback</topic>
            <topic>obstacles</topic>
            <topic>robot_description</topic>
            <topic>~/transition_event</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>module_commands</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/snake/snake_launch">
      <profiles>
        <profile ns="/snake" node="snake_launch">
          <services request="ALLOW">
            <service>controller/change_state</service>
            <service>controller/get_state</service>
            <service>foxglove_bridge/change_state</service>
            <service>foxglove_bridge/get_state</service>
            <service>hal/change_state</service>
            <service>hal/get_state</service>
            <service>sim/change_state</service>
            <service>sim/get_state</service>
          </services>
          <topics subscribe="ALLOW">
            <topic>/clock</topic>
            <topic>/diagnostics</topic>
            <topic>/parameter_events</topic>
            <topic>/tf</topic>
            <topic>controller/transition_event</topic>
            <topic>controller_state</topic>
            <topic>foxglove_bridge/transition_event</topic>
            <topic>ground_truth</topic>
            <topic>hal/transition_event</topic>
            <topic>hal_diagnostics</topic>
            <topic>imu</topic>
            <topic>joint_commands</topic>
            <topic>joint_states</topic>
            <topic>module_commands</topic>
            <topic>module_feedback</topic>
            <topic>obstacles</topic>
            <topic>odom</topic>
            <topic>robot_description</topic>
            <topic>sim/transition_event</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- Tools, written by hand. snakectl's graph, lifecycle and parameter verbs: call every
         service of the system and read every topic, write none (no joint or module commands). -->
    <enclave path="/snakectl">
      <profiles>
        <profile ns="/snake" node="snakectl">
          <services request="ALLOW">
            <service>*</service>
          </services>
          <topics subscribe="ALLOW">
            <topic>/*</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- The Foxglove bridge (snake_launch's viewer option), by hand: it subscribes whatever its clients
         watch (every topic), publishes only the teleop inputs, calls the nodes' parameter
         services, and answers its own lifecycle and parameter services. -->
    <enclave path="/snake/foxglove_bridge">
      <profiles>
        <profile ns="/snake" node="foxglove_bridge">
          <services reply="ALLOW">
            <service>~/*</service>
          </services>
          <services request="ALLOW">
            <service>*/get_parameters</service>
            <service>*/list_parameters</service>
            <service>*/set_parameters</service>
          </services>
          <topics publish="ALLOW">
            <topic>/diagnostics</topic>
            <topic>/parameter_events</topic>
            <topic>~/transition_event</topic>
            <topic>cmd_vel</topic>
            <topic>gait</topic>
            <topic>joy</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/*</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- snakectl teleop: drive the snake (cmd_vel) and nothing else. -->
    <enclave path="/snakectl_teleop">
      <profiles>
        <profile ns="/snake" node="snakectl_teleop">
          <topics publish="ALLOW">
            <topic>cmd_vel</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- A monitoring station: read every topic, write none, call nothing. -->
    <enclave path="/snake/viewer">
      <profiles>
        <profile ns="/snake" node="viewer">
          <topics subscribe="ALLOW">
            <topic>/*</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
