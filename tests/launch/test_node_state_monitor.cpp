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
  // Transition events are reliable but volatile: configure (cleaning up first) every 100 ms until
  // the monitor has heard the node, then configure for good. Discovery on a loaded machine can
  // take seconds: a minute's deadline.
  auto next_try = std::chrono::steady_clock::now();
  ASSERT_TRUE(test::wait_until(
      [&] {
        if (monitor.events_from(0) > 0) return true;
        if (std::chrono::steady_clock::now() >= next_try) {
          if (node.state() == State::kInactive) node.trigger(Transition::kCleanup);
          node.trigger(Transition::kConfigure);
          next_try += milliseconds(100);
        }
        return false;
      },
      milliseconds(60000)));
  if (node.state() == State::kUnconfigured) node.trigger(Transition::kConfigure);
  ASSERT_EQ(node.state(), State::kInactive);
  ASSERT_EQ(node.trigger(Transition::kActivate).callback_return, runtime::CallbackReturn::kSuccess);
  EXPECT_FALSE(monitor.next_fault().has_value());  // configure and activate are not faults
  node.raise_error("modules went quiet");
  ASSERT_TRUE(test::wait_until([&] { return node.state() == State::kUnconfigured; }, milliseconds(5000)));
  std::optional<std::size_t> fault;
  ASSERT_TRUE(test::wait_until([&] { return (fault = monitor.next_fault()).has_value(); }, milliseconds(5000)));
  EXPECT_EQ(*fault, 0u);
  EXPECT_FALSE(monitor.next_fault().has_value());  // once
  // The file: header, then the edges in order (configure's two may be before the monitor matched).
  ASSERT_TRUE(test::wait_until([&] { return monitor.events_from(0) >= 6; }, milliseconds(5000)));
  std::ifstream in(csv);
  std::string header, line, text;
  std::getline(in, header);
  EXPECT_EQ(header, "unix_time_s,node,transition,start,goal");
  while (std::getline(in, line)) text += line.substr(line.find(',') + 1) + "\n";
  const std::string tail = o.name + ",activate,inactive,activating\n" + o.name +
                           ",transition_success,activating,active\n" + o.name + ",deactivate,active,deactivating\n" +
                           o.name + ",transition_error,deactivating,errorprocessing\n" + o.name +
                           ",transition_success,errorprocessing,unconfigured\n";
  ASSERT_GE(text.size(), tail.size()) << text;
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail) << text;
}
