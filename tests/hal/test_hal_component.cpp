// The HAL component's lifecycle semantics per state, on the module-bus test double.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "../helpers/fake_module_bus.hpp"
#include "../helpers/test_support.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::FakeModuleBus;
using snake_dc::test::fresh;
using snake_dc::test::inject;
using snake_dc::test::wait_until;

namespace {

modules::FeedbackFrame frame(std::uint64_t seq, int modules = 16) {
  modules::FeedbackFrame f;
  f.sequence = seq;
  f.stamp_ns = static_cast<std::int64_t>(seq) * 5000000;
  for (int i = 0; i < modules; ++i) {
    modules::RawFeedback r;
    r.id = static_cast<std::uint16_t>(i + 1);
    r.output_angle = 0.01 * i;
    f.modules.push_back(r);
  }
  return f;
}

struct Rig {
  std::shared_ptr<FakeModuleBus::Wire> wire = std::make_shared<FakeModuleBus::Wire>();
  std::string ns = "/" + fresh("hal_fake");
  std::unique_ptr<hal::HalComponent> hal;
  std::atomic<bool> feeding{false};
  std::thread feeder;
  std::atomic<std::uint64_t> seq{0};

  explicit Rig(std::vector<std::string> overrides = {}) {
    overrides.push_back("configure_timeout:=2.0");
    hal = std::make_unique<hal::HalComponent>(
        LifecycleNode::Options{"hal", ns, {}, overrides},
        [this](hal::HalComponent&) { return std::make_unique<FakeModuleBus>(wire); });
  }
  ~Rig() { stop_feeding(); }
  void feed(int modules = 16) {  // modules answering at 200 Hz (wall)
    feeding = true;
    feeder = std::thread([this, modules] {
      while (feeding) {
        inject(*wire, frame(++seq, modules));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  void stop_feeding() {
    feeding = false;
    if (feeder.joinable()) feeder.join();
  }
  std::vector<modules::CommandFrame> written() {
    std::lock_guard<std::mutex> lock(wire->mutex);
    return wire->written;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(wire->mutex);
    wire->written.clear();
  }
};

}  // namespace

TEST(HalComponent, InactiveAnswersEveryFeedbackWithSafeModeAndActiveForwards) {
  Rig rig({"safe_mode:=limp"});
  rig.feed();
  ASSERT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess)
      << rig.hal->last_error();
  ASSERT_TRUE(wait_until([&] { return rig.written().size() > 5; }));
  for (const auto& f : rig.written())
    for (const auto& m : f.modules) ASSERT_EQ(m.mode, modules::ModuleMode::kLimp);  // inactive: limp
  // Active: joint commands reach the bus, limited.
  DdsParticipant peer(fresh("hal_fake_peer"));
  Publisher<snake_msgs::msg::JointCommandPubSubType> commands(peer, topic_to_dds(rig.ns + "/joint_commands"),
                                                              QosProfile::sensor_data());
  ASSERT_EQ(rig.hal->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return commands.matched() > 0; }));
  rig.clear();
  snake_msgs::msg::JointCommand c;
  std::vector<double> q(16, 0.0);
  q[0] = 0.05;
  c.position(q);
  // Published every cycle, as a controller does (best effort: the first may precede the match).
  ASSERT_TRUE(wait_until([&] {
    c.header().stamp(from_ns(static_cast<std::int64_t>(rig.seq.load()) * 5000000));
    commands.publish(c);
    for (const auto& f : rig.written())
      if (!f.modules.empty() && f.modules[0].mode == modules::ModuleMode::kPosition) return true;
    return false;
  }));
  // Deactivate: the modules get the safe mode again.
  ASSERT_EQ(rig.hal->trigger(Transition::kDeactivate).callback_return, CallbackReturn::kSuccess);
  rig.clear();
  ASSERT_TRUE(wait_until([&] { return !rig.written().empty(); }));
  EXPECT_EQ(rig.written().back().modules[3].mode, modules::ModuleMode::kLimp);
}

TEST(HalComponent, ActiveWithoutCommandsHoldsEachFeedbackAfterTheLifetime) {
  Rig rig;
  rig.feed();
  ASSERT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.hal->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return rig.hal->counters().stale_holds > 0; }));
  EXPECT_EQ(rig.written().back().modules[0].mode, modules::ModuleMode::kHold);
  EXPECT_EQ(rig.hal->status(), "holding: stale commands");
}

TEST(HalComponent, ModuleTimeoutGoesThroughErrorProcessingToUnconfigured) {
  Rig rig({"module_timeout:=0.1"});
  rig.feed();
  ASSERT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.hal->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  rig.stop_feeding();  // the modules stop answering
  ASSERT_TRUE(wait_until([&] { return rig.hal->state() == State::kUnconfigured; }));
  EXPECT_NE(rig.hal->last_error().find("module fault: no module feedback for"), std::string::npos)
      << rig.hal->last_error();
  // on_error left the modules safe once more before closing the bus.
  EXPECT_EQ(rig.written().back().modules[0].mode, modules::ModuleMode::kHold);
}

TEST(HalComponent, ConfigureFailures) {
  {
    Rig rig;
    rig.feed(15);  // module 16 missing
    EXPECT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
    EXPECT_EQ(rig.hal->last_error(), "modules do not match the calibration: missing module ids: 16");
    EXPECT_EQ(rig.hal->state(), State::kUnconfigured);
  }
  {
    Rig rig;
    rig.wire->fail_open = true;
    EXPECT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
    EXPECT_EQ(rig.hal->last_error(), "cannot open the module bus: fake bus refused to open");
  }
  {
    Rig rig({"calibration_file:=/nonexistent/cal.yaml"});
    EXPECT_EQ(rig.hal->trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
    EXPECT_EQ(rig.hal->last_error(), "/nonexistent/cal.yaml: cannot open calibration file");
  }
}
