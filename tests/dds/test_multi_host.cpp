// The opt-in multi-host profile (config/dds/multi_host.xml) between two "hosts": two network
// namespaces joined by a veth pair (10.200.0.1 <-> 10.200.0.2, the addresses the profile lists).
// The simulator runs in one, snakectl in the other: with the profile the module feedback crosses,
// with the default loopback profile it must not. Needs root and iproute2; skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "../helpers/two_hosts.hpp"

using namespace snake_dc::test;

namespace {

/// Module feedback of a simulator in host a, as snakectl in host b sees it (exit code, output).
std::pair<int, std::string> feedback_across(const TwoHosts& hosts, bool profile, const std::string& ns) {
  ChildProcess sim(TwoHosts::in(hosts.a, profile, {built("snake_sim"), "--namespace", ns, "--autostart"}));
  EXPECT_TRUE(sim.started());
  std::string output;
  const int code = run_command(
      TwoHosts::in(hosts.b, profile,
                   {built("snakectl"), "topic", "echo", ns + "/module_feedback", "--once", "--timeout", "8"}),
      output, std::chrono::seconds(20));
  return {code, output + "\n--- simulator:\n" + sim.output()};
}

}  // namespace

TEST(MultiHostProfile, FeedbackCrossesTwoNetworkNamespacesOnlyWithTheProfile) {
  if (!can_make_namespaces()) GTEST_SKIP() << "needs root and iproute2 to create network namespaces";
  TwoHosts hosts;
  ASSERT_TRUE(hosts.up) << "could not set up the namespaces and the veth link";
  const auto [code, output] = feedback_across(hosts, true, "/" + fresh("multi_host"));
  EXPECT_EQ(code, 0) << output;
  EXPECT_NE(output.find("sequence_number"), std::string::npos) << output;
  // The default profile stays on each host's loopback: nothing crosses.
  const auto [local_code, local_output] = feedback_across(hosts, false, "/" + fresh("multi_host"));
  EXPECT_NE(local_code, 0) << local_output;
  EXPECT_NE(local_output.find("within"), std::string::npos) << local_output;
}
