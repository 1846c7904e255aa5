// The launch's node supervisor and lifecycle driver with the test probe, as processes and in-process.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../helpers/lifecycle_probe.hpp"
#include "../helpers/test_support.hpp"
#include "snake_dc/launch/lifecycle_driver.hpp"
#include "snake_dc/launch/node_supervisor.hpp"

using namespace snake_dc;
using launch::LaunchSpec;
using launch::LifecycleDriver;
using launch::NodeSupervisor;
using runtime::Transition;
using snake_dc::test::unique;

namespace {

LaunchSpec probes(bool single_process, std::vector<std::string> overrides_of_second = {}) {
  LaunchSpec spec;
  spec.ns = "/snake";
  spec.single_process = single_process;
  for (const char* name : {"first", "second"}) {
    launch::NodeSpec n;
    n.name = unique(std::string("sup_") + name + (single_process ? "_local" : "_proc"));
    n.executable = "lifecycle_probe";
    spec.nodes.push_back(n);
  }
  spec.nodes[1].overrides = std::move(overrides_of_second);
  return spec;
}

std::string log_dir() {
  const auto dir = std::filesystem::temp_directory_path() / unique("supervisor_logs");
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::unique_ptr<runtime::LifecycleNode> probe_factory(const launch::NodeSpec&, runtime::LifecycleNode::Options o) {
  return std::make_unique<test::LifecycleProbe>(std::move(o));
}

}  // namespace

TEST(NodeSupervisor, ProcessesAreBroughtUpInOrderAndStopped) {
  const LaunchSpec spec = probes(false);
  NodeSupervisor supervisor(spec, log_dir(), nullptr);
  ASSERT_EQ(supervisor.nodes().size(), 2u);
  EXPECT_GT(supervisor.nodes()[0].pid, 0);
  runtime::DdsParticipant participant("/snake/test_supervisor");
  LifecycleDriver driver(participant, spec.ns, supervisor.nodes());
  std::size_t failed = 99;
  std::string what;
  ASSERT_TRUE(driver.bring_up(failed, what)) << what;
  EXPECT_EQ(supervisor.exited(), nullptr);
  EXPECT_FALSE(driver.transition(0, Transition::kActivate));  // already active: refused
  EXPECT_TRUE(driver.transition(0, Transition::kDeactivate));
  supervisor.stop_all();
  EXPECT_EQ(supervisor.nodes()[0].pid, -1);
  supervisor.stop_all();  // idempotent
}

TEST(NodeSupervisor, AFailedConfigureNamesTheNodeAndItsError) {
  const LaunchSpec spec = probes(false, {"configure_result:=throw"});
  NodeSupervisor supervisor(spec, log_dir(), nullptr);
  runtime::DdsParticipant participant("/snake/test_supervisor_fail");
  LifecycleDriver driver(participant, spec.ns, supervisor.nodes());
  std::size_t failed = 99;
  std::string what;
  ASSERT_FALSE(driver.bring_up(failed, what));
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(what, "failed to configure");
  EXPECT_EQ(NodeSupervisor::errors_of(supervisor.nodes()[1]), "transition configure threw: probe callback threw\n");
}

TEST(NodeSupervisor, AProcessThatDiesIsReportedOnce) {
  const LaunchSpec spec = probes(false);
  NodeSupervisor supervisor(spec, log_dir(), nullptr);
  const pid_t pid = supervisor.nodes()[1].pid;
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const launch::RunningNode* gone = nullptr;
  ASSERT_TRUE(test::wait_until([&] { return (gone = supervisor.exited()) != nullptr; }, std::chrono::seconds(10)));
  EXPECT_EQ(gone->spec.name, spec.nodes[1].name);
  EXPECT_EQ(supervisor.exited(), nullptr);
}

// A process started after a crash must not take the crashed one's participant id: Fast DDS 2.9
// would hand it the lowest free one, the dead one's, and recreate its shared-memory port while
// the driver's participant keeps writing into the deleted one (participant_ids.hpp). Measured
// on the old ids: each restart's first get_state went unanswered (3 to 4 s to configure, each
// time), or, rarely, every request for good (the stress tool's hang).
TEST(NodeSupervisor, AProcessStartedAfterACrashIsHeardAtOnce) {
  LaunchSpec spec = probes(false);
  spec.nodes.pop_back();
  runtime::DdsParticipant participant("/snake/test_supervisor_crashes");
  // One pool beside one live driver, as in the stress tool.
  const auto ids = std::make_shared<launch::ParticipantIds>(runtime::kParticipantIdsPerProcess);
  std::set<int> taken;
  for (int round = 0; round < 4; ++round) {
    NodeSupervisor supervisor(spec, log_dir(), nullptr, ids);
    const int id = supervisor.nodes()[0].participant_id;
    EXPECT_TRUE(taken.insert(id).second) << "id " << id << " again, round " << round;
    LifecycleDriver driver(participant, spec.ns, supervisor.nodes());
    testing::internal::CaptureStderr();
    const bool configured = driver.transition(0, Transition::kConfigure);
    const std::string warnings = testing::internal::GetCapturedStderr();
    ASSERT_TRUE(configured) << driver.problem();
    EXPECT_EQ(warnings.find("no answer to get_state"), std::string::npos) << "round " << round << ": " << warnings;
    supervisor.kill_node(0);  // a crash: its id is retired
  }
  EXPECT_EQ(*taken.begin(), 8);
}

namespace {
/// The Fast DDS segments (/dev/shm/fastrtps_<id>) whose lock files process `pid` holds: the
/// inodes of its flock() locks in /proc/locks ("1: FLOCK ADVISORY WRITE <pid> <maj>:<min>:<inode> 0 EOF").
std::set<std::string> segments_held_by(pid_t pid) {
  std::set<ino_t> inodes;
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    std::istringstream fields(line);
    std::string id, type, mode, access, owner, device;
    if (fields >> id >> type >> mode >> access >> owner >> device && type == "FLOCK" && owner == std::to_string(pid))
      inodes.insert(std::stoul(device.substr(device.rfind(':') + 1)));
  }
  std::set<std::string> segments;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    struct stat file {};
    if (name.rfind("fastrtps_", 0) == 0 && name.size() > 3 && name.compare(name.size() - 3, 3, "_el") == 0 &&
        name.find("port") == std::string::npos && ::stat(entry.path().c_str(), &file) == 0 && inodes.count(file.st_ino))
      segments.insert(name.substr(0, name.size() - 3));
  }
  return segments;
}
}  // namespace

// Fast DDS removes a participant's segments (0.5 MB each) when it is destroyed, not when its
// process is killed: without the supervisor's clean-up every crash left them in /dev/shm for good.
TEST(NodeSupervisor, ACrashedProcesssSharedMemoryIsRemovedAndALiveOnesIsNot) {
  LaunchSpec spec = probes(false);
  spec.nodes.pop_back();
  runtime::DdsParticipant participant("/snake/test_supervisor_leftovers");  // live, beside
  NodeSupervisor supervisor(spec, log_dir(), nullptr);
  const pid_t pid = supervisor.nodes()[0].pid;
  std::set<std::string> probe_segments;
  ASSERT_TRUE(
      test::wait_until([&] { return !(probe_segments = segments_held_by(pid)).empty(); }, std::chrono::seconds(10)));
  const std::set<std::string> ours = segments_held_by(::getpid());
  ASSERT_FALSE(ours.empty());
  supervisor.kill_node(0);
  for (const auto& segment : probe_segments) {
    EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + segment)) << segment;
    EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + segment + "_el")) << segment;
  }
  for (const auto& segment : ours) EXPECT_TRUE(std::filesystem::exists("/dev/shm/" + segment)) << segment;
  EXPECT_EQ(segments_held_by(::getpid()), ours);
}

namespace {
/// Field 19 of /proc/PID/stat (the niceness) and its command name, once `pid` runs the probe.
std::pair<int, std::string> nice_and_name(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = stat.find('('), close = stat.rfind(')');
  if (open == std::string::npos || close == std::string::npos) return {-100, ""};
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 19 && rest >> field; ++i) {
  }
  return {std::stoi(field), stat.substr(open + 1, close - open - 1)};
}
}  // namespace

TEST(NodeSupervisor, ANiceNodeRunsAtItsNicenessUnderItsOwnPid) {
  LaunchSpec spec = probes(false);
  spec.nodes[1].nice = 7;
  NodeSupervisor supervisor(spec, log_dir(), nullptr);
  // The pid is the component's (nice execs it), at niceness 7; the other node stays at ours.
  std::pair<int, std::string> second;
  ASSERT_TRUE(
      test::wait_until([&] { return (second = nice_and_name(supervisor.nodes()[1].pid)).second == "lifecycle_probe"; },
                       std::chrono::seconds(10)))
      << second.second;
  EXPECT_EQ(second.first, 7);
  EXPECT_EQ(nice_and_name(supervisor.nodes()[0].pid).first, nice_and_name(getpid()).first);
}

TEST(NodeSupervisor, InProcessNodesComeFromTheFactory) {
  const LaunchSpec spec = probes(true, {"activate_result:=failure"});
  NodeSupervisor supervisor(spec, log_dir(), probe_factory);
  ASSERT_NE(supervisor.nodes()[0].local, nullptr);
  runtime::DdsParticipant participant("/snake/test_supervisor_local");
  LifecycleDriver driver(participant, spec.ns, supervisor.nodes());
  std::size_t failed = 99;
  std::string what;
  ASSERT_FALSE(driver.bring_up(failed, what));
  EXPECT_EQ(failed, 1u);  // activated in reverse: the second node first
  EXPECT_EQ(what, "failed to activate");
  EXPECT_EQ(supervisor.nodes()[0].local->state(), runtime::State::kInactive);
  EXPECT_THROW(NodeSupervisor(spec, log_dir(), nullptr), std::runtime_error);  // no factory
}

TEST(NodeSupervisor, AnUnknownExecutableIsNamed) {
  LaunchSpec spec = probes(false);
  spec.nodes[1].executable = "no_such_component";
  try {
    NodeSupervisor supervisor(spec, log_dir(), nullptr);
    FAIL() << "started a node without an executable";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "node '" + spec.nodes[1].name + "': executable 'no_such_component' not found");
  }
}
