#pragma once
#include <atomic>
#include <memory>
#include <thread>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/lifecycle_node.hpp"
#include "snake_dc/runtime/publisher.hpp"

namespace snake_dc::test {

/// Test double of a component (see lifecycle_probe.cpp for its parameters).
class LifecycleProbe : public runtime::LifecycleNode {
 public:
  explicit LifecycleProbe(Options options);
  ~LifecycleProbe() override;
  static runtime::ParameterDeclarations declare();
  std::atomic<int> configured_count{0};

 protected:
  runtime::CallbackReturn on_configure(const runtime::Parameters& p) override;
  runtime::CallbackReturn on_activate() override;
  runtime::CallbackReturn on_deactivate() override;
  runtime::CallbackReturn on_cleanup() override;
  runtime::CallbackReturn on_shutdown(runtime::State previous) override;

 private:
  static runtime::CallbackReturn result(const std::string& what);
  std::string activate_result_ = "success";
  double deactivate_delay_ = 0.0;  // s
  std::unique_ptr<runtime::Publisher<sensor_msgs::msg::JointStatePubSubType>> heartbeat_;
  std::atomic<bool> beating_{false};
  std::thread beat_thread_;
};

}  // namespace snake_dc::test
