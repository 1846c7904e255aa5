// The DDS type names fastddsgen -typeros2 gives must be the ones rmw_fastrtps uses.
#include <gtest/gtest.h>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "geometry_msgs/msg/PosePubSubTypes.h"
#include "geometry_msgs/msg/Vector3PubSubTypes.h"
#include "lifecycle_msgs/msg/TransitionDescriptionPubSubTypes.h"
#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableStatesPubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"
#include "std_msgs/msg/HeaderPubSubTypes.h"

template <class T>
std::string name_of() {
  T t;
  return t.getName();
}

TEST(TypeNames, MatchRos2) {
  EXPECT_EQ(name_of<builtin_interfaces::msg::TimePubSubType>(), "builtin_interfaces::msg::dds_::Time_");
  EXPECT_EQ(name_of<std_msgs::msg::HeaderPubSubType>(), "std_msgs::msg::dds_::Header_");
  EXPECT_EQ(name_of<sensor_msgs::msg::JointStatePubSubType>(), "sensor_msgs::msg::dds_::JointState_");
  EXPECT_EQ(name_of<rosgraph_msgs::msg::ClockPubSubType>(), "rosgraph_msgs::msg::dds_::Clock_");
  EXPECT_EQ(name_of<geometry_msgs::msg::PosePubSubType>(), "geometry_msgs::msg::dds_::Pose_");
  EXPECT_EQ(name_of<geometry_msgs::msg::Vector3PubSubType>(), "geometry_msgs::msg::dds_::Vector3_");
  EXPECT_EQ(name_of<lifecycle_msgs::msg::TransitionEventPubSubType>(), "lifecycle_msgs::msg::dds_::TransitionEvent_");
  EXPECT_EQ(name_of<lifecycle_msgs::msg::TransitionDescriptionPubSubType>(),
            "lifecycle_msgs::msg::dds_::TransitionDescription_");
  EXPECT_EQ(name_of<lifecycle_msgs::srv::ChangeState_RequestPubSubType>(),
            "lifecycle_msgs::srv::dds_::ChangeState_Request_");
  EXPECT_EQ(name_of<lifecycle_msgs::srv::ChangeState_ResponsePubSubType>(),
            "lifecycle_msgs::srv::dds_::ChangeState_Response_");
  EXPECT_EQ(name_of<lifecycle_msgs::srv::GetState_RequestPubSubType>(), "lifecycle_msgs::srv::dds_::GetState_Request_");
  EXPECT_EQ(name_of<lifecycle_msgs::srv::GetAvailableStates_ResponsePubSubType>(),
            "lifecycle_msgs::srv::dds_::GetAvailableStates_Response_");
  EXPECT_EQ(name_of<lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>(),
            "lifecycle_msgs::srv::dds_::GetAvailableTransitions_Response_");
  EXPECT_EQ(name_of<snake_msgs::msg::JointCommandPubSubType>(), "snake_msgs::msg::dds_::JointCommand_");
  EXPECT_EQ(name_of<snake_msgs::msg::GaitCommandPubSubType>(), "snake_msgs::msg::dds_::GaitCommand_");
  EXPECT_EQ(name_of<snake_msgs::msg::ControllerStatePubSubType>(), "snake_msgs::msg::dds_::ControllerState_");
  EXPECT_EQ(name_of<snake_msgs::msg::ModuleFeedbackArrayPubSubType>(), "snake_msgs::msg::dds_::ModuleFeedbackArray_");
  EXPECT_EQ(name_of<snake_msgs::msg::ModuleCommandArrayPubSubType>(), "snake_msgs::msg::dds_::ModuleCommandArray_");
  EXPECT_EQ(name_of<snake_msgs::msg::BodyStatePubSubType>(), "snake_msgs::msg::dds_::BodyState_");
}

TEST(TypeNames, ConstantsAsInRos2) {
  EXPECT_EQ(lifecycle_msgs::msg::State_Constants::PRIMARY_STATE_ACTIVE, 3);
  EXPECT_EQ(lifecycle_msgs::msg::State_Constants::TRANSITION_STATE_ERRORPROCESSING, 15);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_ACTIVE_SHUTDOWN, 7);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_ON_ERROR_ERROR, 62);
}
