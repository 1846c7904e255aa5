// Deserialization of every message type a snake_dc process reads off the wire (subscriptions,
// service requests, snakectl's replies), as Fast DDS hands a sample to the type: the first input
// byte picks the type, the rest is the serialized payload (CDR encapsulation first). What decodes
// then goes through the checks its reader applies (module frames into the HAL, module commands
// into the simulator's validity rule).
#include <exception>
#include <memory>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableStatesPubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/modules/module_messages.hpp"
#include "snake_dc/sim/snake_simulator.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"
#include "snake_msgs/srv/ResetSimulationPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace hal = snake_dc::hal;
namespace modules = snake_dc::modules;

/// Deserializes `payload` as `PST`'s type; the sample, or null when the type refuses it.
template <typename PST>
std::unique_ptr<typename PST::type> decode(SerializedPayload_t& payload) {
  PST type;
  auto sample = std::make_unique<typename PST::type>();
  try {
    if (!type.deserialize(&payload, sample.get())) return nullptr;
  } catch (const std::exception&) {  // Fast CDR throws on a short buffer
    return nullptr;
  }
  return sample;
}

hal::HalCore& active_hal() {
  static hal::HalCore core = [] {
    hal::HalCore c(hal::default_calibration(16), hal::HalParams{});
    c.set_active(true, 0.0);
    return c;
  }();
  return core;
}

void check_feedback(const snake_msgs::msg::ModuleFeedbackArray& m) {
  modules::FeedbackFrame frame;
  frame.sequence = m.sequence_number();
  for (const auto& f : m.modules()) frame.modules.push_back(modules::from_message(f));
  hal::JointStates states;
  std::string error;
  std::optional<modules::CommandFrame> immediate;
  active_hal().on_feedback(frame, 0.0, states, error, immediate);
}

void check_joint_command(const snake_msgs::msg::JointCommand& m) {
  modules::CommandFrame out;
  active_hal().on_command(static_cast<std::int64_t>(m.header().stamp().sec()) * 1000000000, m.position(), m.velocity(),
                          0.0, out);
}

void check_module_commands(const snake_msgs::msg::ModuleCommandArray& m) {
  for (const auto& c : m.modules()) snake_dc::sim::valid_module_command(modules::from_message(c), 16);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  SerializedPayload_t payload(static_cast<std::uint32_t>(size - 1));
  if (size > 1) std::copy(data + 1, data + size, payload.data);
  payload.length = static_cast<std::uint32_t>(size - 1);
  switch (data[0] % 17) {
    case 0:
      decode<sensor_msgs::msg::JointStatePubSubType>(payload);
      break;
    case 1:
      if (auto m = decode<snake_msgs::msg::JointCommandPubSubType>(payload)) check_joint_command(*m);
      break;
    case 2:
      if (auto m = decode<snake_msgs::msg::ModuleFeedbackArrayPubSubType>(payload)) check_feedback(*m);
      break;
    case 3:
      if (auto m = decode<snake_msgs::msg::ModuleCommandArrayPubSubType>(payload)) check_module_commands(*m);
      break;
    case 4:
      decode<snake_msgs::msg::GaitCommandPubSubType>(payload);
      break;
    case 5:
      decode<rosgraph_msgs::msg::ClockPubSubType>(payload);
      break;
    case 6:
      decode<lifecycle_msgs::msg::TransitionEventPubSubType>(payload);
      break;
    case 7:
      decode<lifecycle_msgs::srv::ChangeState_RequestPubSubType>(payload);
      break;
    case 8:
      decode<lifecycle_msgs::srv::GetState_RequestPubSubType>(payload);
      break;
    case 9:
      decode<lifecycle_msgs::srv::GetAvailableStates_RequestPubSubType>(payload);
      break;
    case 10:
      decode<lifecycle_msgs::srv::GetAvailableTransitions_RequestPubSubType>(payload);
      break;
    case 11:
      decode<snake_msgs::srv::ResetSimulation_RequestPubSubType>(payload);
      break;
    case 12:
      decode<lifecycle_msgs::srv::ChangeState_ResponsePubSubType>(payload);
      break;
    case 13:
      decode<lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>(payload);
      break;
    case 14:
      decode<snake_msgs::msg::BodyStatePubSubType>(payload);
      break;
    case 15:
      decode<snake_msgs::msg::ControllerStatePubSubType>(payload);
      break;
    case 16:
      decode<snake_msgs::msg::HalDiagnosticsPubSubType>(payload);
      break;
  }
  return 0;
}
