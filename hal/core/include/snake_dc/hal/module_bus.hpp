#pragma once
/// The module bus: how the HAL reads module feedback and writes module commands. Implementations:
/// DdsModuleBus (/snake/module_feedback, /snake/module_commands: what the simulator and a module
/// bridge speak), HebiModuleBus (real HEBI modules, hal/hebi) and, in tests, a documented test double. See
/// docs/adding_a_module_bus.md.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "snake_dc/modules/module_frames.hpp"

namespace snake_dc::hal {

class ModuleBus {
 public:
  using FeedbackHandler = std::function<void(const modules::FeedbackFrame&)>;
  virtual ~ModuleBus() = default;
  /// Starts delivering feedback to `handler` (from the bus's own thread). False + error if the
  /// bus cannot be opened.
  virtual bool open(FeedbackHandler handler, std::string& error) = 0;
  /// Stops delivering feedback; no command is written after close(). It waits for a handler in
  /// progress, which may call write(): hold nothing write() needs while waiting.
  virtual void close() = 0;
  /// Sends one command frame; false if the bus refused it.
  virtual bool write(const modules::CommandFrame& frame) = 0;
  /// What the bus is and how it runs (name, value), for the HAL's /diagnostics.
  virtual std::vector<std::pair<std::string, std::string>> describe() const { return {}; }
};

}  // namespace snake_dc::hal
