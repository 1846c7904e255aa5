// The launch's ear on its nodes' lifecycles: every transition event in transitions.csv, and a
// node that raises an error while active reported once as a fault.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../helpers/lifecycle_probe.hpp"
#include "../helpers/test_support.hpp"
#include "snake_dc/launch/node_state_monitor.hpp"

using namespace snake_dc;
using runtime::State;
using runtime::Transition;
using std::chrono::milliseconds;

namespace {

/// A probe whose error the test raises, as a component's watchdog does.
struct FaultingProbe : test::LifecycleProbe {
  using runtime::LifecycleNode::raise_error;
  using test::LifecycleProbe::LifecycleProbe;
};

}  // namespace

TEST(NodeStateMonitor, RecordsEveryTransitionAndReportsAnErrorWhileActiveOnce) {
  runtime::LifecycleNode::Options o;
  o.name = test::unique("monitored");
  o.ns = "/snake";
  std::vector<launch::RunningNode> nodes(1);
  nodes[0].spec.name = o.name;
  const auto csv = std::filesystem::temp_directory_path() / (test::unique("transitions") + ".csv");
  runtime::DdsParticipant participant("/snake/" + test::unique("monitor"));
  launch::NodeStateMonitor monitor(participant, o.ns, nodes, csv.string());
  FaultingProbe node(o);
  // Configured at once, before the monitor can have matched the node's writer: transition events
  // are transient local, so the monitor hears them when it matches (discovery on a loaded
  // machine can take seconds: a minute's deadline).
  ASSERT_EQ(node.trigger(Transition::kConfigure).callback_return, runtime::CallbackReturn::kSuccess);
  ASSERT_TRUE(test::wait_until([&] { return monitor.events_from(0) >= 2; }, milliseconds(60000)));
  ASSERT_EQ(node.state(), State::kInactive);
  EXPECT_FALSE(monitor.active_after(0, 0));  // inactive is not active
  ASSERT_EQ(node.trigger(Transition::kActivate).callback_return, runtime::CallbackReturn::kSuccess);
  ASSERT_TRUE(test::wait_until([&] { return monitor.events_from(0) >= 4; }, milliseconds(5000)));
  EXPECT_TRUE(monitor.active_after(0, 2));  // active was its fourth event
  EXPECT_TRUE(monitor.active_after(0, 3));
  EXPECT_FALSE(monitor.active_after(0, 4));        // nothing since
  EXPECT_FALSE(monitor.next_fault().has_value());  // configure and activate are not faults
  node.raise_error("modules went quiet");
  ASSERT_TRUE(test::wait_until([&] { return node.state() == State::kUnconfigured; }, milliseconds(5000)));
  std::optional<std::size_t> fault;
  ASSERT_TRUE(test::wait_until([&] { return (fault = monitor.next_fault()).has_value(); }, milliseconds(5000)));
  EXPECT_EQ(*fault, 0u);
  EXPECT_FALSE(monitor.next_fault().has_value());  // once
  // The file: header, then every edge in order, configure's two included even when they were
  // made before the monitor matched (the writer's transient-local history), each sent before it
  // was heard.
  ASSERT_TRUE(test::wait_until([&] { return monitor.events_from(0) >= 7; }, milliseconds(5000)));
  std::ifstream in(csv);
  std::string header, line, text;
  std::getline(in, header);
  EXPECT_EQ(header, "unix_time_s,node,transition,start,goal,sent_unix_time_s");
  while (std::getline(in, line)) {
    const auto first = line.find(','), last = line.rfind(',');
    text += line.substr(first + 1, last - first - 1) + "\n";
    EXPECT_LE(std::stod(line.substr(last + 1)), std::stod(line.substr(0, first)) + 1e-3) << line;
  }
  const std::string all =
      o.name + ",configure,unconfigured,configuring\n" + o.name + ",transition_success,configuring,inactive\n" +
      o.name + ",activate,inactive,activating\n" + o.name + ",transition_success,activating,active\n" + o.name +
      ",deactivate,active,deactivating\n" + o.name + ",transition_error,deactivating,errorprocessing\n" + o.name +
      ",transition_success,errorprocessing,unconfigured\n";
  EXPECT_EQ(text, all);
}
