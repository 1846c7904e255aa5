// HEBI's lookup, only ever inside network namespaces these tests make (its broadcasts reach no
// network beyond them): a host with no interface but loopback, and two hosts joined by a veth pair
// with no HEBI module on either.
#include <gtest/gtest.h>

#include <chrono>

#include "../../helpers/test_support.hpp"
#include "../../helpers/two_hosts.hpp"

using namespace snake_dc::test;

namespace {

/// The HAL on the HEBI bus looking up two named modules, configured at start (--autostart).
std::vector<std::string> hal_lookup(const std::string& family, double timeout_s) {
  return {built("snake_hal"),
          "--autostart",
          "--ros-args",
          "-p",
          "bus:=hebi",
          "-p",
          "module_count:=2",
          "-p",
          "hebi.family:=" + family,
          "-p",
          "hebi.names:=[SA022, SA043]",
          "-p",
          "hebi.lookup_timeout:=" + std::to_string(timeout_s)};
}

std::vector<std::string> in_namespace(const std::string& ns, std::vector<std::string> program) {
  std::vector<std::string> argv = {"/usr/sbin/ip", "netns", "exec", ns};
  argv.insert(argv.end(), program.begin(), program.end());
  return argv;
}

}  // namespace

TEST(HebiLookup, AHostWithOnlyLoopbackFailsConfigureClearlyInsteadOfCrashingInLibhebi) {
  if (!can_make_namespaces()) GTEST_SKIP() << "needs root and iproute2 (network namespaces)";
  const std::string ns = "sdc" + std::to_string(::getpid()) + "l";
  ASSERT_TRUE(ip({"netns", "add", ns}));
  ip({"-n", ns, "link", "set", "lo", "up"});  // loopback only: libhebi 2.0.0 segfaults in its lookup here
  std::string out;
  const int code = run_command(in_namespace(ns, hal_lookup("SEA-Snake", 0.5)), out, std::chrono::seconds(30));
  EXPECT_EQ(code, 1) << out;  // a clean failure, not 128 + SIGSEGV
  EXPECT_NE(out.find("configure failed: cannot open the module bus: cannot look up HEBI modules: no network interface "
                     "besides loopback is up "
                     "with an IPv4 address"),
            std::string::npos)
      << out;
  const int lookup_code = run_command(in_namespace(ns, {built("snakectl"), "hebi", "lookup", "--timeout", "0.5"}), out);
  EXPECT_EQ(lookup_code, 1) << out;
  EXPECT_NE(out.find("snakectl: no network interface besides loopback is up with an IPv4 address"), std::string::npos)
      << out;
  ip({"netns", "del", ns});
}

TEST(HebiLookup, AFamilyThatIsNotThereFailsConfigureWithinItsTimeoutNamingIt) {
  if (!can_make_namespaces()) GTEST_SKIP() << "needs root and iproute2 (network namespaces)";
  TwoHosts hosts;
  ASSERT_TRUE(hosts.up);
  const double timeout_s = 1.0;
  std::string out;
  const int code =
      run_command(in_namespace(hosts.a, hal_lookup("NoSuchFamily", timeout_s)), out, std::chrono::seconds(30));
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("configure failed: cannot open the module bus: no HEBI modules of family 'NoSuchFamily' answered "
                     "to every name within "
                     "1.000000 s (hebi.lookup_timeout); not found: SA022, SA043"),
            std::string::npos)
      << out;
  // From the node's start (its log's first stamp) to the failure (the error's): within the timeout + 1 s.
  auto stamp_of = [&](const std::string& marker) {
    const auto at = out.find(marker);
    const auto open = out.rfind("] [", at);
    const auto begin = out.rfind('[', open - 1);
    return at == std::string::npos ? 0.0 : std::stod(out.substr(begin + 1, open - begin - 1));
  };
  const double took = stamp_of("cannot open the module bus") - stamp_of("started, state unconfigured");
  EXPECT_GT(took, timeout_s - 0.05) << out;
  EXPECT_LT(took, timeout_s + 1.0) << out;
  // snakectl finds nothing there either, and says so.
  const int lookup_code =
      run_command(in_namespace(hosts.a, {built("snakectl"), "hebi", "lookup", "--timeout", "0.5"}), out);
  EXPECT_EQ(lookup_code, 1) << out;
  EXPECT_NE(out.find("snakectl: no HEBI module answered within 0.5 s (HEBI C API 2."), std::string::npos) << out;
}
