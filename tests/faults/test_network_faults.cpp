// The multi-host profile over a bad link: the controller in one network namespace, simulator and
// HAL (under snake_launch, which records) in the other, joined by a veth pair. Every UDP packet
// leaving either namespace through the veth goes through link_impairment (an NFQUEUE test double
// for tc netem, which this CI kernel lacks): 10 % loss, 20 ms +- 10 ms delay (so reordering),
// 1 % corruption. The same run over the clean link is the reference. Needs root, iproute2,
// iptables and the kernel's NFQUEUE; skipped with the reason otherwise.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "../helpers/two_hosts.hpp"

namespace fs = std::filesystem;
using namespace snake_dc::test;
using std::chrono::milliseconds;

namespace {

constexpr double kDuration = 20.0;  // s of sim time per run (realtime)
constexpr const char* kIptables = "/usr/sbin/iptables";

/// What one run over the link gave.
struct LinkRun {
  nlohmann::json summary;
  fs::path run_dir;
  std::string launch_output, controller_output;
  std::vector<std::string> impairment;  // link_impairment's last line, per namespace
};

/// Runs `argv` inside namespace `ns`; true on exit code 0.
bool in_namespace(const std::string& ns, std::vector<std::string> argv) {
  std::string output;
  return run_command(TwoHosts::in(ns, false, std::move(argv)), output, std::chrono::seconds(10)) == 0;
}

/// Why the test cannot run here, or empty.
std::string missing_prerequisite() {
  if (!can_make_namespaces()) return "needs root and iproute2 to create network namespaces";
  if (::access(kIptables, X_OK) != 0) return "needs iptables (Debian package iptables)";
  if (::access(built("link_impairment").c_str(), X_OK) != 0)
    return "link_impairment was not built (Debian package libnetfilter-queue-dev)";
  const std::string probe = "sdc" + std::to_string(::getpid()) + "q";
  if (!ip({"netns", "add", probe})) return "cannot create a probe namespace";
  const bool queue = in_namespace(probe, {kIptables, "-A", "OUTPUT", "-p", "udp", "-j", "NFQUEUE", "--queue-num", "1"});
  ip({"netns", "del", probe});
  return queue ? "" : "the kernel has no NFQUEUE target for iptables";
}

/// One realtime run of kDuration s: controller in host a, simulator + HAL in host b; with
/// `impaired`, both directions of the veth go through link_impairment first.
LinkRun run_across(const TwoHosts& hosts, bool impaired) {
  LinkRun result;
  const std::string ns = "/" + fresh("network_faults");
  std::vector<std::unique_ptr<ChildProcess>> impairers;
  if (impaired) {
    std::uint64_t seed = 1;
    for (const auto& [host, veth] : {std::pair{hosts.a, hosts.veth_a}, std::pair{hosts.b, hosts.veth_b}}) {
      EXPECT_TRUE(in_namespace(
          host, {kIptables, "-A", "OUTPUT", "-o", veth, "-p", "udp", "-j", "NFQUEUE", "--queue-num", "1"}));
      impairers.push_back(std::make_unique<ChildProcess>(
          TwoHosts::in(host, false,
                       {built("link_impairment"), "--queue", "1", "--loss", "0.10", "--delay", "0.020", "--jitter",
                        "0.010", "--corrupt", "0.01", "--seed", std::to_string(seed++)})));
      EXPECT_TRUE(
          wait_until([&] { return impairers.back()->output().find("ready") != std::string::npos; }, milliseconds(5000)))
          << impairers.back()->output();
    }
  }
  const std::string p = source("config/params/");
  ChildProcess controller(TwoHosts::in(hosts.a, true,
                                       {built("snake_controller"), "--namespace", ns, "--name", "controller",
                                        "--params-file", p + "controller.yaml", "--autostart"}));
  const fs::path file = fs::path(::testing::TempDir()) / (fresh("network_faults_launch") + ".yaml");
  const fs::path out = fresh_dir("network_faults_runs");
  std::ofstream(file) << "launch:\n  name: network_faults\n  namespace: " << ns << "\n  duration: " << kDuration
                      << "\n  plots: false\n  nodes:\n"
                      << "    - {name: sim, executable: snake_sim, params: [" << p << "sim_realtime.yaml, " << p
                      << "sim_sea_snake_actuator.yaml]}\n"
                      << "    - {name: hal, executable: snake_hal, params: [" << p << "hal.yaml]}\n";
  ChildProcess launch(TwoHosts::in(hosts.b, true, {built("snake_launch"), file.string(), "--output", out.string()}));
  const int code = launch.wait(milliseconds(static_cast<int>(kDuration * 1000) + 90000));
  result.launch_output = launch.output();
  EXPECT_EQ(code, 0) << result.launch_output;
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(milliseconds(20000)), 0) << controller.output();  // it never faulted or crashed
  result.controller_output = controller.output();
  for (auto& impairer : impairers) {
    impairer->signal(SIGTERM);
    impairer->wait(milliseconds(10000));
    const std::string text = impairer->output();
    std::string line = text.substr(std::min(text.size(), text.rfind("passed")));
    line.erase(line.find_last_not_of("\n") + 1);
    result.impairment.push_back(line);
  }
  for (const auto& [host, veth] : {std::pair{hosts.a, hosts.veth_a}, std::pair{hosts.b, hosts.veth_b}})
    if (impaired) in_namespace(host, {kIptables, "-F", "OUTPUT"});
  if (code == 0) {
    result.run_dir = fs::directory_iterator(out)->path();
    std::ifstream in(result.run_dir / "summary.json");
    result.summary = nlohmann::json::parse(in);
  }
  return result;
}

/// "passed P dropped D corrupted C reordered R" -> the number after `word`.
long count_in(const std::string& line, const std::string& word) {
  const auto at = line.find(word + " ");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + word.size() + 1));
}

}  // namespace

TEST(NetworkFaults, TheGaitGoesOnOverALossyDelayedReorderingCorruptingLink) {
  if (const std::string why = missing_prerequisite(); !why.empty()) GTEST_SKIP() << why;
  TwoHosts hosts;
  ASSERT_TRUE(hosts.up) << "could not set up the namespaces and the veth link";
  const LinkRun clean = run_across(hosts, false);
  const LinkRun bad = run_across(hosts, true);
  ASSERT_FALSE(clean.summary.is_null()) << clean.launch_output;
  ASSERT_FALSE(bad.summary.is_null()) << bad.launch_output;
  // The link really was bad, both ways.
  ASSERT_EQ(bad.impairment.size(), 2u);
  for (const auto& line : bad.impairment) {
    EXPECT_GT(count_in(line, "dropped"), 0) << line;
    EXPECT_GT(count_in(line, "reordered"), 0) << line;
    EXPECT_GT(count_in(line, "corrupted"), 0) << line;
  }
  const double clean_m = clean.summary["displacement_m"].get<double>();
  const double bad_m = bad.summary["displacement_m"].get<double>();
  const auto& rejected = bad.summary["rejected"];
  std::printf(
      "clean link: %.3f m; bad link: %.3f m (%.0f %%); HAL stale holds %g, out-of-order commands "
      "refused %g; controller refused joint states %g; link a->b %s, b->a %s\n",
      clean_m, bad_m, 100.0 * bad_m / clean_m, rejected["hal_stale_holds"].get<double>(),
      rejected["hal_out_of_order"].get<double>(), rejected["controller_joint_states"].get<double>(),
      bad.impairment[0].c_str(), bad.impairment[1].c_str());
  EXPECT_GT(clean_m, 0.3) << clean.launch_output;
  // The gait keeps going: at least half the clean run's displacement (92 % and 99 % on an idle
  // machine; 63 % beside the demo with a core busy, where the impairment's own user-space
  // process is starved too and the HAL held 342 times). A stalled or faulted chain makes ~0.
  EXPECT_GT(bad_m, 0.5 * clean_m) << bad.launch_output;
  // Thousands of packets were reordered, yet no sample arrived older than one before it: a DDS
  // best-effort reader never presents an older sample of a writer after a newer one (DDS 1.4,
  // 2.2.3.14 RELIABILITY), so the controller refused no joint state as out of order and the HAL no
  // command; the HAL's own rule (Fixture.ACommandOlderThanTheLastForwardedIsRefused...) stands
  // behind it for writers DDS does not order between (a second publisher). The recorder, behind
  // the same link as the HAL, saw the commands in order:
  std::ifstream commands(bad.run_dir / "joint_commands.csv");
  std::string row;
  std::getline(commands, row);  // header
  double previous = -1.0;
  std::size_t rows = 0, backwards = 0;
  while (std::getline(commands, row)) {
    const double stamp = std::stod(row.substr(0, row.find(',')));
    if (stamp < previous) ++backwards;
    previous = std::max(previous, stamp);
    ++rows;
  }
  EXPECT_GT(rows, 1000u);
  EXPECT_EQ(backwards, 0u);
  // Nobody faulted.
  EXPECT_EQ(bad.summary["nodes"]["hal"]["faults"], 0);
  EXPECT_EQ(bad.summary["nodes"]["sim"]["faults"], 0);
}
