// The opt-in multi-host profile (config/dds/multi_host.xml) between two "hosts": two network
// namespaces joined by a veth pair (10.200.0.1 <-> 10.200.0.2, the addresses the profile lists).
// The simulator runs in one, snakectl in the other: with the profile the module feedback crosses,
// with the default loopback profile it must not. Needs root and iproute2; skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "../helpers/test_support.hpp"

using namespace snake_dc::test;

namespace {

/// Runs `ip` with `args`; true on exit code 0.
bool ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/sbin/ip"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string output;
  return run_command(argv, output, std::chrono::seconds(10)) == 0;
}

/// Two namespaces and the link between them, removed again on destruction.
struct TwoHosts {
  std::string a = "sdc" + std::to_string(::getpid()) + "a", b = "sdc" + std::to_string(::getpid()) + "b";
  bool up = false;
  TwoHosts() {
    const std::string va = "v" + a, vb = "v" + b;  // <= 15 characters
    up = ip({"netns", "add", a}) && ip({"netns", "add", b}) &&
         ip({"link", "add", va, "type", "veth", "peer", "name", vb}) && ip({"link", "set", va, "netns", a}) &&
         ip({"link", "set", vb, "netns", b}) && ip({"-n", a, "addr", "add", "10.200.0.1/24", "dev", va}) &&
         ip({"-n", b, "addr", "add", "10.200.0.2/24", "dev", vb}) && ip({"-n", a, "link", "set", va, "up"}) &&
         ip({"-n", b, "link", "set", vb, "up"}) && ip({"-n", a, "link", "set", "lo", "up"}) &&
         ip({"-n", b, "link", "set", "lo", "up"});
  }
  ~TwoHosts() {
    ip({"netns", "del", a});  // deletes the veth pair with it
    ip({"netns", "del", b});
  }
  /// argv running `program` inside namespace `ns`, with the multi-host profile when `profile`.
  static std::vector<std::string> in(const std::string& ns, bool profile, std::vector<std::string> program) {
    std::vector<std::string> argv = {"/usr/sbin/ip", "netns", "exec", ns, "/usr/bin/env"};
    if (profile) {
      argv.push_back("SNAKE_DC_DDS_PROFILES_FILE=" + source("config/dds/multi_host.xml"));
      argv.push_back("SNAKE_DC_DDS_PROFILE=snake_dc_multi_host");
    } else {
      argv.push_back("-u");
      argv.push_back("SNAKE_DC_DDS_PROFILES_FILE");
    }
    argv.insert(argv.end(), program.begin(), program.end());
    return argv;
  }
};

bool can_make_namespaces() {
  if (::geteuid() != 0 || ::access("/usr/sbin/ip", X_OK) != 0) return false;
  const std::string probe = "sdc" + std::to_string(::getpid()) + "p";
  const bool ok = ip({"netns", "add", probe});
  if (ok) ip({"netns", "del", probe});
  return ok;
}

/// Module feedback of a simulator in host a, as snakectl in host b sees it (exit code, output).
std::pair<int, std::string> feedback_across(const TwoHosts& hosts, bool profile, const std::string& ns) {
  ChildProcess sim(TwoHosts::in(hosts.a, profile,
                                {built("sim/component/snake_sim"), "--namespace", ns, "--autostart"}));
  EXPECT_TRUE(sim.started());
  std::string output;
  const int code = run_command(TwoHosts::in(hosts.b, profile,
                                            {built("tools/snakectl"), "topic", "echo", ns + "/module_feedback",
                                             "--once", "--timeout", "8"}),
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
