#pragma once
/// QoS presets named after rclcpp's (SensorDataQoS, reliable default, transient local).

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace snake_dc::runtime {

struct QosProfile {
  bool reliable = true;
  bool transient_local = false;
  int depth = 10;  ///< keep-last depth

  /// Best effort, volatile, keep last 1: joint states, feedback, commands, /clock.
  static QosProfile sensor_data() { return {false, false, 1}; }
  /// Reliable, volatile, keep last 10.
  static QosProfile reliable_default() { return {true, false, 10}; }
  /// Reliable, transient local, keep last 1: latched settings such as /snake/gait.
  static QosProfile latched() { return {true, true, 1}; }
  /// Reliable, volatile, keep last 100: service requests and replies (as rmw's services default).
  static QosProfile services() { return {true, false, 100}; }
};

eprosima::fastdds::dds::DataWriterQos writer_qos(const QosProfile& profile);
eprosima::fastdds::dds::DataReaderQos reader_qos(const QosProfile& profile);

}  // namespace snake_dc::runtime
