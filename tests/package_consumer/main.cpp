#include <iostream>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/runtime/ros_names.hpp"

int main() {
  sensor_msgs::msg::JointStatePubSubType type;
  snake_dc::controller::DirectionalComplianceController controller{snake_dc::controller::ControllerParams{}};
  std::cout << type.getName() << " " << snake_dc::runtime::topic_to_dds("/snake/joint_states") << " "
            << controller.setpoints().size() << "\n";
  return type.getName() == std::string("sensor_msgs::msg::dds_::JointState_") ? 0 : 1;
}
