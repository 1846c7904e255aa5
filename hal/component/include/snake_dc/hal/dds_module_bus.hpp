#pragma once
/// Module bus over DDS: feedback from <ns>/module_feedback, commands to <ns>/module_commands
/// (snake_msgs ModuleFeedbackArray / ModuleCommandArray, best effort, keep last 1). The simulator
/// speaks this; so would a bridge to real modules.

#include <memory>
#include <mutex>

#include "snake_dc/hal/module_bus.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::hal {

class DdsModuleBus : public ModuleBus {
 public:
  /// `feedback_topic` / `command_topic` are resolved ROS names ("/snake/module_feedback").
  DdsModuleBus(runtime::DdsParticipant& participant, std::string feedback_topic, std::string command_topic);
  ~DdsModuleBus() override;
  bool open(FeedbackHandler handler, std::string& error) override;
  void close() override;
  bool write(const modules::CommandFrame& frame) override;

 private:
  struct Endpoints;
  runtime::DdsParticipant& participant_;
  std::string feedback_topic_, command_topic_;
  std::mutex mutex_;
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace snake_dc::hal
