<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>snake_dc</name>
  <version>0.1.0</version>
  <description>
    Directional-compliance locomotion controller for a 16-module series-elastic snake robot:
    control core, ROS 2 wire-compatible DDS interfaces, lifecycle components, HAL and a DART simulator.
  </description>
  <maintainer email="snake_dc@localhost">snake_dc developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>fastddsgen</buildtool_depend>

  <depend>fastrtps</depend>
  <depend>fastcdr</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>cli11</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <depend>dartsim</depend>
  <depend>libzstd-dev</depend>
  <depend>zlib</depend>

  <exec_depend>openssl</exec_depend>
  <exec_depend>ffmpeg</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
  <test_depend>iproute2</test_depend>
  <test_depend>iptables</test_depend>
  <test_depend>libnetfilter-queue-dev</test_depend>
  <test_depend>cyclonedds</test_depend>
  <test_depend>nodejs</test_depend>
  <test_depend>npm</test_depend>
  <test_depend>mujoco</test_depend>
  <test_depend>slurm-wlm</test_depend>
  <test_depend>munge</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
