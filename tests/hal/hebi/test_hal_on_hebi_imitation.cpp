// The HAL on HEBI's imitation group, with the controller, over DDS: what the controller commands
// comes back from HEBI's library as the joint states, in module order.
#include <gtest/gtest.h>

#include <hebi.h>

#include <map>
#include <mutex>

#include "../../helpers/test_support.hpp"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/hal/hebi_module_bus.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::source;
using snake_dc::test::wait_until;

namespace {

LifecycleNode::Options hal_options(const std::string& ns, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"bus:=hebi", "hebi.imitation:=true"});
  return {"hal", ns, {source("config/params/hal.yaml")}, overrides};
}

/// What crossed the topics: joint states by stamp (in arrival order) and joint commands.
struct Topics {
  std::mutex mutex;
  std::vector<std::pair<std::int64_t, std::vector<double>>> states;    // stamp, positions
  std::vector<std::pair<std::int64_t, std::vector<double>>> commands;  // answered stamp, positions
  Subscription<sensor_msgs::msg::JointStatePubSubType> state_sub;
  Subscription<snake_msgs::msg::JointCommandPubSubType> command_sub;
  Topics(DdsParticipant& p, const std::string& ns)
      : state_sub(p, topic_to_dds(ns + "/joint_states"), QosProfile::sensor_data(),
                  [this](const sensor_msgs::msg::JointState& m, const auto&) {
                    std::lock_guard<std::mutex> lock(mutex);
                    states.emplace_back(to_ns(m.header().stamp()), m.position());
                  }),
        command_sub(p, topic_to_dds(ns + "/joint_commands"), QosProfile::sensor_data(),
                    [this](const snake_msgs::msg::JointCommand& m, const auto&) {
                      std::lock_guard<std::mutex> lock(mutex);
                      commands.emplace_back(to_ns(m.header().stamp()), m.position());
                    }) {}
};

}  // namespace

TEST(HalOnHebiImitation, TheControllersSetPointsComeBackAsJointStatesWithinAFeedbackPeriod) {
  const std::string ns = "/" + fresh("hebi_loop");
  DdsParticipant observer(fresh("hebi_loop_observer"));
  Topics topics(observer, ns);
  hal::HalComponent hal(hal_options(ns));
  controller::ControllerComponent controller(
      LifecycleNode::Options{"controller", ns, {source("config/params/controller.yaml")}, {}});
  ASSERT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  ASSERT_EQ(controller.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess)
      << controller.last_error();
  ASSERT_EQ(hal.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  ASSERT_EQ(controller.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(topics.mutex);
        return topics.commands.size() > 400;  // 2 s of the gait at 200 Hz
      },
      std::chrono::seconds(20)));
  controller.trigger(Transition::kDeactivate);
  hal.trigger(Transition::kDeactivate);
  std::lock_guard<std::mutex> lock(topics.mutex);
  std::map<std::int64_t, std::size_t> index_of_stamp;
  for (std::size_t i = 0; i < topics.states.size(); ++i) index_of_stamp[topics.states[i].first] = i;
  // Each command answers the joint state of its stamp; HEBI echoes it in the next feedback it sends,
  // one period later, or two when the command came after that feedback had gone.
  std::size_t checked = 0, next_period = 0, moving = 0;
  for (std::size_t c = 100; c < topics.commands.size(); ++c) {  // after the gait's blend-in and the HAL's slew
    const auto& [stamp, q] = topics.commands[c];
    const auto it = index_of_stamp.find(stamp);
    if (it == index_of_stamp.end() || it->second + 2 >= topics.states.size()) continue;
    ASSERT_EQ(q.size(), 16u);
    auto equal = [&](std::size_t k) {
      for (std::size_t j = 0; j < 16; ++j)
        if (std::abs(topics.states[k].second[j] - q[j]) > 1e-5) return false;  // HEBI's float offset
      return true;
    };
    const bool next = equal(it->second + 1);
    EXPECT_TRUE(next || equal(it->second + 2)) << "command " << c << " not echoed within two feedback periods";
    next_period += next;
    for (std::size_t j = 0; j < 16; ++j) moving += std::abs(q[j]) > 0.05;
    ++checked;
  }
  EXPECT_GT(checked, 200u);
  EXPECT_GT(moving, checked);  // the gait moves the joints: the echo is not of zeros
  EXPECT_GT(static_cast<double>(next_period), 0.5 * static_cast<double>(checked))
      << next_period << " of " << checked << " in the next feedback";
}

namespace {

/// Every frame the HAL wrote, kept apart from the bus: the HAL destroys its bus when it faults.
struct WrittenFrames {
  std::mutex mutex;
  std::vector<modules::CommandFrame> frames;
  std::vector<modules::CommandFrame> copy() {
    std::lock_guard<std::mutex> lock(mutex);
    return frames;
  }
};

/// The HEBI bus with every frame the HAL writes recorded (a decorator: HEBI's library still runs it).
class RecordingBus : public hal::ModuleBus {
 public:
  RecordingBus(std::unique_ptr<hal::HebiModuleBus> bus, std::shared_ptr<WrittenFrames> written)
      : bus_(std::move(bus)), written_(std::move(written)) {}
  bool open(FeedbackHandler handler, std::string& error) override { return bus_->open(std::move(handler), error); }
  void close() override { bus_->close(); }
  bool write(const modules::CommandFrame& frame) override {
    {
      std::lock_guard<std::mutex> lock(written_->mutex);
      written_->frames.push_back(frame);
    }
    return bus_->write(frame);
  }
  hal::HebiModuleBus& hebi() { return *bus_; }

 private:
  std::unique_ptr<hal::HebiModuleBus> bus_;
  std::shared_ptr<WrittenFrames> written_;
};

}  // namespace

TEST(HalOnHebiImitation, FeedbackThatStopsFaultsTheHalWhichHoldsTheModules) {
  const std::string ns = "/" + fresh("hebi_stop");
  auto written = std::make_shared<WrittenFrames>();  // outlives the bus, which the fault releases
  RecordingBus* bus = nullptr;                       // valid until the fault
  hal::HalComponent hal(hal_options(ns, {"module_timeout:=0.2"}), [&](hal::HalComponent&) {
    std::vector<std::uint16_t> ids;
    for (std::uint16_t id = 1; id <= 16; ++id) ids.push_back(id);
    hal::HebiBusSettings settings;
    settings.imitation = true;
    auto b = std::make_unique<RecordingBus>(std::make_unique<hal::HebiModuleBus>(settings, ids), written);
    bus = b.get();
    return b;
  });
  ASSERT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  ASSERT_EQ(hal.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  ASSERT_TRUE(wait_until([&] { return hal.counters().feedback_frames > 100; }));
  const auto written_before = written->copy().size();
  // The group stops sending feedback (its rate set to 0 through HEBI's own call).
  const auto stopped = std::chrono::steady_clock::now();
  ASSERT_EQ(hebiGroupSetFeedbackFrequencyHz(bus->hebi().group(), 0.0f), HebiStatusSuccess);
  ASSERT_TRUE(wait_until([&] { return hal.state() == State::kUnconfigured; }, std::chrono::seconds(5)));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  EXPECT_LT(seconds, 0.2 + 0.3) << "the fault came " << seconds << " s after the feedback stopped";
  EXPECT_NE(hal.last_error().find("module fault: no module feedback for"), std::string::npos) << hal.last_error();
  // The HAL's last word to the modules, after the feedback stopped: hold, every module.
  const auto frames = written->copy();
  ASSERT_GT(frames.size(), written_before);
  ASSERT_EQ(frames.back().modules.size(), 16u);
  for (const auto& m : frames.back().modules) EXPECT_EQ(m.mode, modules::ModuleMode::kHold);
}

TEST(HalOnHebiImitation, MalformedHebiParametersAreRefusedNamingTheKey) {
  auto refused = [](const std::string& override_text) {
    hal::HalComponent hal(hal_options("/" + fresh("hebi_bad"), {override_text}));
    if (hal.trigger(Transition::kConfigure).callback_return == CallbackReturn::kSuccess) return std::string("accepted");
    return hal.last_error();
  };
  EXPECT_NE(refused("hebi.feedback_frequency:=0")
                .find("parameter 'hebi.feedback_frequency': expected a double in [1.0, 1000.0], got '0'"),
            std::string::npos)
      << refused("hebi.feedback_frequency:=0");
  EXPECT_NE(refused("hebi.command_lifetime:=-0.25")
                .find("parameter 'hebi.command_lifetime': expected a double in [0.001, 60.0], got '-0.25'"),
            std::string::npos)
      << refused("hebi.command_lifetime:=-0.25");
  EXPECT_NE(refused("bus:=can").find("parameter 'bus': expected a string in {dds, hebi}, got 'can'"), std::string::npos)
      << refused("bus:=can");
}

TEST(HalOnHebiImitation, TheDiagnosticsNameTheBusAndTheLibrary) {
  const std::string ns = "/" + fresh("hebi_diag");
  hal::HalComponent hal(hal_options(ns));
  ASSERT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  std::mutex mutex;
  std::map<std::string, std::string> values;
  Subscription<diagnostic_msgs::msg::DiagnosticArrayPubSubType> sub(
      hal.participant(), topic_to_dds("/diagnostics"), QosProfile::sensor_data(),
      [&](const diagnostic_msgs::msg::DiagnosticArray& m, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& status : m.status())
          if (status.name() == hal.fqn())
            for (const auto& kv : status.values()) values[kv.key()] = kv.value();
      });
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return values.count("hebi_library") > 0;
      },
      std::chrono::seconds(10)));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(values["bus"], "hebi");
  EXPECT_EQ(values["hebi_library"], hal::hebi_library_version());
  EXPECT_EQ(values["hebi_group"], "imitation of 16 modules");
  EXPECT_EQ(std::stod(values["hebi_feedback_frequency"]), 200.0);
  EXPECT_EQ(std::stod(values["hebi_command_lifetime"]), 0.25);
}
