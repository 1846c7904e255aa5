// DDS Security end to end: a keystore made by `snakectl security`, the three components and
// snake_launch secured (one enclave each), and three outsiders: a participant without
// credentials (sees no topic, reads nothing, its commands never reach the HAL), and one with a
// read-only enclave (reads joint states, may not create a writer for joint commands).
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../helpers/test_support.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/dds_security.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/qos.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

namespace fs = std::filesystem;
using namespace snake_dc::test;
using namespace snake_dc::runtime;
using std::chrono::milliseconds;

namespace {

std::string snakectl() { return built("tools/snakectl"); }

/// Runs snakectl with `args` (and `env` as VAR=value words first); exit code, output in `out`.
int snakectl_run(const std::vector<std::string>& env, const std::vector<std::string>& args, std::string& out,
                 milliseconds timeout = milliseconds(30000)) {
  std::vector<std::string> argv = {"/usr/bin/env"};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.push_back(snakectl());
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, out, timeout);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A keystore with enclaves for `enclaves`, in a fresh temporary folder.
fs::path keystore_with(const std::vector<std::string>& enclaves, const std::vector<std::string>& read_only = {}) {
  const fs::path dir = fs::path(::testing::TempDir()) / fresh("keystore");
  std::string out;
  EXPECT_EQ(snakectl_run({}, {"security", "create_keystore", dir.string()}, out), 0) << out;
  for (const auto& e : enclaves)
    EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", dir.string(), e}, out), 0) << out;
  for (const auto& e : read_only)
    EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", dir.string(), e, "--read-only"}, out), 0) << out;
  return dir;
}

/// Sets the process's security environment for participants created while it lives.
struct SecurityEnvironment {
  SecurityEnvironment(const fs::path& keystore, const std::string& enclave, const char* strategy = "Enforce") {
    ::setenv("ROS_SECURITY_ENABLE", "true", 1);
    ::setenv("ROS_SECURITY_KEYSTORE", keystore.c_str(), 1);
    ::setenv("ROS_SECURITY_STRATEGY", strategy, 1);
    if (enclave.empty())
      ::unsetenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
    else
      ::setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", enclave.c_str(), 1);
  }
  ~SecurityEnvironment() {
    for (const char* v :
         {"ROS_SECURITY_ENABLE", "ROS_SECURITY_KEYSTORE", "ROS_SECURITY_STRATEGY", "ROS_SECURITY_ENCLAVE_OVERRIDE"})
      ::unsetenv(v);
  }
};

}  // namespace

TEST(SecurityKeystore, EnclavesHaveTheSros2FilesTheirSubjectAndSignedPermissions) {
  const fs::path ks = keystore_with({"/snake/hal"}, {"/snake/reader"});
  for (const char* f : {"public/ca.cert.pem", "public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
                        "private/ca.key.pem", "enclaves/governance.xml", "enclaves/governance.p7s"})
    EXPECT_TRUE(fs::exists(ks / f)) << f;
  const fs::path hal = ks / "enclaves" / "snake" / "hal";
  for (const char* f : kEnclaveFiles) EXPECT_TRUE(fs::exists(hal / f)) << f;
  std::string out;
  ASSERT_EQ(run_command({"/usr/bin/openssl", "x509", "-in", (hal / "cert.pem").string(), "-noout", "-subject"}, out),
            0);
  EXPECT_NE(out.find("CN = /snake/hal"), std::string::npos) << out;
  // The permissions CA's signature verifies, and the signed text is the grant for this subject.
  ASSERT_EQ(run_command({"/usr/bin/openssl", "smime", "-verify", "-in", (hal / "permissions.p7s").string(), "-CAfile",
                         (hal / "permissions_ca.cert.pem").string()},
                        out),
            0)
      << out;
  EXPECT_NE(out.find("<subject_name>CN=/snake/hal</subject_name>"), std::string::npos) << out;
  EXPECT_NE(out.find("<publish>"), std::string::npos);
  EXPECT_EQ(read_text(ks / "enclaves" / "snake" / "reader" / "permissions.xml").find("<publish>"), std::string::npos);
  // Refusals name what is wrong.
  EXPECT_EQ(snakectl_run({}, {"security", "create_keystore", ks.string()}, out), 1);
  EXPECT_NE(out.find("already holds a keystore"), std::string::npos) << out;
  EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", ks.string(), "snake/relative"}, out), 1);
  EXPECT_NE(out.find("expected an absolute name like /snake/controller, got 'snake/relative'"), std::string::npos)
      << out;
}

TEST(SecurityEnvironment, EnforceRefusesAMissingEnclaveNamingTheFileAndPermissiveRunsOpen) {
  const fs::path ks = keystore_with({});
  {
    SecurityEnvironment env(ks, "");
    try {
      security_enclave_from_environment("/snake/hal");
      FAIL() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "DDS Security (ROS_SECURITY_STRATEGY=Enforce): enclave /snake/hal: no " +
                                           (ks / "enclaves/snake/hal/identity_ca.cert.pem").string() +
                                           " (snakectl security create_enclave " + ks.string() + " /snake/hal)");
    }
  }
  {
    SecurityEnvironment env(ks, "", "Permissive");
    EXPECT_FALSE(security_enclave_from_environment("/snake/hal").has_value());
  }
  {
    SecurityEnvironment env(ks, "", "Sometimes");
    EXPECT_THROW(security_enclave_from_environment("/snake/hal"), std::runtime_error);
  }
  EXPECT_FALSE(security_enclave_from_environment("/snake/hal").has_value());  // ROS_SECURITY_ENABLE unset
}

TEST(SecuredSystem, RunsEndToEndAndOnlyCredentialedParticipantsReadOrWrite) {
  const std::string ns = "/" + fresh("secured");
  const fs::path ks =
      keystore_with({ns + "/sim", ns + "/hal", ns + "/controller", ns + "/snake_launch"}, {ns + "/reader"});
  const std::vector<std::string> secured = {"ROS_SECURITY_ENABLE=true", "ROS_SECURITY_KEYSTORE=" + ks.string(),
                                            "ROS_SECURITY_STRATEGY=Enforce"};
  const fs::path out = fs::path(::testing::TempDir()) / fresh("secured_runs");
  std::vector<std::string> argv = {"/usr/bin/env"};
  argv.insert(argv.end(), secured.begin(), secured.end());
  argv.insert(argv.end(), {built("tools/snake_launch"), source("config/launch/peg_array_demo.yaml"), "--namespace", ns,
                           "--duration", "60", "--no-plots", "--output", out.string(), "-p",
                           "sim:mode:=realtime"});  // realtime: the run lasts while the outsiders try
  ChildProcess launch(argv);
  ASSERT_TRUE(wait_until([&] { return launch.output().find("all active") != std::string::npos; }, milliseconds(60000)))
      << launch.output();

  // Without credentials: no topic of the system is even discovered, nothing is read.
  std::string text;
  EXPECT_EQ(snakectl_run({}, {"topic", "list"}, text), 0);
  EXPECT_EQ(text.find(ns + "/"), std::string::npos) << text;
  EXPECT_NE(snakectl_run({}, {"topic", "echo", ns + "/joint_states", "--once", "--timeout", "4"}, text), 0) << text;
  // With the read-only enclave: joint states are read.
  std::vector<std::string> reader = secured;
  reader.push_back("ROS_SECURITY_ENCLAVE_OVERRIDE=" + ns + "/reader");
  EXPECT_EQ(snakectl_run(reader, {"topic", "echo", ns + "/joint_states", "--once", "--timeout", "15"}, text), 0)
      << text;
  EXPECT_NE(text.find("position"), std::string::npos) << text;

  // An outsider without credentials floods joint_commands with NaN: nothing reaches the HAL.
  DdsParticipant outsider("outsider");
  Publisher<snake_msgs::msg::JointCommandPubSubType> flood(outsider, topic_to_dds(ns + "/joint_commands"),
                                                           QosProfile::sensor_data());
  {
    SecurityEnvironment env(ks, ns + "/reader");
    // The read-only enclave may not write joint commands: Fast DDS's access control refuses the writer.
    DdsParticipant read_only("read_only");
    EXPECT_THROW((Publisher<snake_msgs::msg::JointCommandPubSubType>(read_only, topic_to_dds(ns + "/joint_commands"),
                                                                     QosProfile::sensor_data())),
                 std::runtime_error);
    // It reads the HAL's diagnostics while the outsider floods.
    std::atomic<std::uint64_t> forwarded_before{0}, forwarded_after{0}, non_finite{0};
    std::atomic<int> samples{0};
    Subscription<snake_msgs::msg::HalDiagnosticsPubSubType> diagnostics(
        read_only, topic_to_dds(ns + "/hal_diagnostics"), QosProfile::sensor_data(),
        [&](const snake_msgs::msg::HalDiagnostics& d, const auto&) {
          if (samples++ == 0) forwarded_before = d.commands_forwarded();
          forwarded_after = d.commands_forwarded();
          non_finite = d.rejected_non_finite();
        });
    ASSERT_TRUE(wait_until([&] { return samples > 0; }, milliseconds(15000)));
    snake_msgs::msg::JointCommand bad;
    bad.position(std::vector<double>(16, std::nan("")));
    const auto until = std::chrono::steady_clock::now() + milliseconds(1000);
    while (std::chrono::steady_clock::now() < until) {
      flood.publish(bad);
      std::this_thread::sleep_for(milliseconds(1));
    }
    EXPECT_EQ(flood.matched(), 0) << "an unauthenticated writer matched the HAL";
    EXPECT_EQ(non_finite.load(), 0u) << "the HAL received the outsider's commands";
    EXPECT_GT(forwarded_after.load(), forwarded_before.load());  // the controller's commands go on
  }

  launch.signal(SIGTERM);
  ASSERT_EQ(launch.wait(milliseconds(60000)), 0) << launch.output();
  EXPECT_NE(launch.output().find("snake_launch: displacement"), std::string::npos) << launch.output();
}
