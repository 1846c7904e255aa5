#pragma once
/// The module bus: how the HAL reads module feedback and writes module commands. Implementations:
/// DdsModuleBus (/snake/module_feedback, /snake/module_commands: what the simulator and a module
/// bridge speak) and, in tests, a documented test double. See docs/adding_a_module_bus.md.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "snake_dc/hal/sea_module_model.hpp"

namespace snake_dc::hal {

/// One sample of every module that answered.
struct FeedbackFrame {
  std::uint64_t sequence = 0;  ///< increments per sample
  std::int64_t stamp_ns = 0;   ///< sample time, ns (sim time under the simulator)
  std::vector<RawFeedback> modules;
};

/// Commands for every module, answering feedback `feedback_sequence`.
struct CommandFrame {
  std::uint64_t feedback_sequence = 0;
  std::int64_t stamp_ns = 0;
  std::vector<RawCommand> modules;
};

class ModuleBus {
 public:
  using FeedbackHandler = std::function<void(const FeedbackFrame&)>;
  virtual ~ModuleBus() = default;
  /// Starts delivering feedback to `handler` (from the bus's own thread). False + error if the
  /// bus cannot be opened.
  virtual bool open(FeedbackHandler handler, std::string& error) = 0;
  /// Stops delivering feedback; no command is written after close().
  virtual void close() = 0;
  /// Sends one command frame; false if the bus refused it.
  virtual bool write(const CommandFrame& frame) = 0;
};

}  // namespace snake_dc::hal
