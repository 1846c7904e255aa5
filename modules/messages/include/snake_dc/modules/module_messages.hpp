#pragma once
/// The module bus contract on the wire: raw module feedback/commands <-> their snake_msgs messages
/// (one place for the HAL's DDS bus, its diagnostics, and the simulator, which speaks the same bus).

#include "snake_dc/modules/module_frames.hpp"
#include "snake_msgs/msg/ModuleCommand.h"
#include "snake_msgs/msg/ModuleFeedback.h"

namespace snake_dc::modules {

/// Fills a feedback message from a module's feedback.
void to_message(const RawFeedback& f, snake_msgs::msg::ModuleFeedback& m);
/// A module's feedback from its message.
RawFeedback from_message(const snake_msgs::msg::ModuleFeedback& m);
/// Fills a command message from a module's command.
void to_message(const RawCommand& c, snake_msgs::msg::ModuleCommand& m);
/// A module's command from its message (the mode byte unchecked: receivers check it).
RawCommand from_message(const snake_msgs::msg::ModuleCommand& m);

}  // namespace snake_dc::modules
