#include "snake_dc/hal/dds_module_bus.hpp"

#include "snake_dc/modules/module_messages.hpp"

#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

namespace snake_dc::hal {

using namespace snake_dc::runtime;

struct DdsModuleBus::Endpoints {
  Endpoints(DdsParticipant& p, const std::string& feedback, const std::string& command, FeedbackHandler handler)
      : on_feedback(std::move(handler)),
        commands(p, topic_to_dds(command), QosProfile::sensor_data()),
        feedback_sub(p, topic_to_dds(feedback), QosProfile::sensor_data(),
                     [this](const snake_msgs::msg::ModuleFeedbackArray& m, const auto&) {
                       frame.sequence = m.sequence_number();
                       frame.stamp_ns = to_ns(m.header().stamp());
                       frame.modules.resize(m.modules().size());
                       for (std::size_t i = 0; i < m.modules().size(); ++i)
                         frame.modules[i] = modules::from_message(m.modules()[i]);
                       on_feedback(frame);
                     }) {}
  FeedbackHandler on_feedback;
  modules::FeedbackFrame frame;  // reused: no allocation per sample once sized
  snake_msgs::msg::ModuleCommandArray message;
  Publisher<snake_msgs::msg::ModuleCommandArrayPubSubType> commands;
  Subscription<snake_msgs::msg::ModuleFeedbackArrayPubSubType> feedback_sub;
};

DdsModuleBus::DdsModuleBus(DdsParticipant& participant, std::string feedback_topic, std::string command_topic)
    : participant_(participant), feedback_topic_(std::move(feedback_topic)), command_topic_(std::move(command_topic)) {}

DdsModuleBus::~DdsModuleBus() { close(); }

bool DdsModuleBus::open(FeedbackHandler handler, std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    endpoints_ = std::make_unique<Endpoints>(participant_, feedback_topic_, command_topic_, std::move(handler));
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

void DdsModuleBus::close() {
  std::unique_ptr<Endpoints> closing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing = std::move(endpoints_);
  }
  // Deleted outside the lock: deleting the feedback reader waits for a callback in progress,
  // which may be in write() waiting for the lock (the HAL answers feedback with commands). Under
  // it, the HAL's shutdown deadlocked (docs/reliability.md, session 28).
}

bool DdsModuleBus::write(const modules::CommandFrame& frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!endpoints_) return false;
  auto& m = endpoints_->message;
  m.header().stamp(from_ns(frame.stamp_ns));
  m.feedback_sequence_number(frame.feedback_sequence);
  m.modules().resize(frame.modules.size());
  for (std::size_t i = 0; i < frame.modules.size(); ++i) modules::to_message(frame.modules[i], m.modules()[i]);
  return endpoints_->commands.publish(m);
}

}  // namespace snake_dc::hal
