#pragma once
// Test double of the module bus (the hardware edge, the only place tests use a double):
// feedback is injected by the test and delivered synchronously, like a bus thread would;
// every written command frame is recorded.

#include <mutex>
#include <string>
#include <vector>

#include "snake_dc/hal/module_bus.hpp"

namespace snake_dc::test {

class FakeModuleBus : public hal::ModuleBus {
 public:
  /// Shared state, so the test keeps access after the HAL takes ownership of the bus.
  struct Wire {
    std::mutex mutex;
    FeedbackHandler handler;
    std::vector<modules::CommandFrame> written;
    bool open = false;
    bool fail_open = false;
  };
  explicit FakeModuleBus(std::shared_ptr<Wire> wire) : wire_(std::move(wire)) {}
  bool open(FeedbackHandler handler, std::string& error) override {
    std::lock_guard<std::mutex> lock(wire_->mutex);
    if (wire_->fail_open) {
      error = "fake bus refused to open";
      return false;
    }
    wire_->handler = std::move(handler);
    wire_->open = true;
    return true;
  }
  void close() override {
    std::lock_guard<std::mutex> lock(wire_->mutex);
    wire_->open = false;
    wire_->handler = nullptr;
  }
  bool write(const modules::CommandFrame& frame) override {
    std::lock_guard<std::mutex> lock(wire_->mutex);
    if (!wire_->open) return false;
    wire_->written.push_back(frame);
    return true;
  }

 private:
  std::shared_ptr<Wire> wire_;
};

/// Delivers one feedback frame through the bus (no-op when closed).
inline void inject(FakeModuleBus::Wire& wire, const modules::FeedbackFrame& frame) {
  FakeModuleBus::FeedbackHandler handler;
  {
    std::lock_guard<std::mutex> lock(wire.mutex);
    if (!wire.open) return;
    handler = wire.handler;
  }
  handler(frame);
}

}  // namespace snake_dc::test
