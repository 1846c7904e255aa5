// DDS Security end to end: a keystore made by `snakectl security` under the shipped
// least-privilege policy, the three components and snake_launch secured (one enclave each), and
// outsiders: a participant without credentials (sees no topic, reads nothing, its commands never
// reach the HAL), the policy's read-only viewer (reads joint states, refused every writer), and
// the components' own identities refused the writers the graph does not give them. Expired
// permissions and certificates are refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "../helpers/test_support.hpp"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/dds_security.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/qos.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/security/security_policy.hpp"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

namespace fs = std::filesystem;
using namespace snake_dc::test;
using namespace snake_dc::runtime;
using std::chrono::milliseconds;

namespace {

std::string snakectl() { return built("snakectl"); }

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

/// A keystore with enclaves for `enclaves` from the shipped policy read for namespace `ns`, and
/// `read_only` ones without a policy, in a fresh temporary folder.
fs::path keystore_with(const std::vector<std::string>& enclaves, const std::vector<std::string>& read_only = {},
                       const std::string& ns = "/snake") {
  const fs::path dir = fresh_dir("keystore");
  std::string out;
  EXPECT_EQ(snakectl_run({}, {"security", "create_keystore", dir.string()}, out), 0) << out;
  for (const auto& e : enclaves)
    EXPECT_EQ(snakectl_run({}, {"--namespace", ns, "security", "create_enclave", dir.string(), e}, out), 0) << out;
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
  // The HAL's grant is the shipped policy's: it writes module commands, never joint commands.
  EXPECT_NE(out.find("<topic>rt/snake/module_commands</topic>"), std::string::npos) << out;
  EXPECT_EQ(out.find("rt/snake/joint_commands</topic>\n          </topics>\n        </publish>"), std::string::npos);
  // --read-only: one publish, rmw's ros_discovery_info.
  const std::string reader = read_text(ks / "enclaves" / "snake" / "reader" / "permissions.xml");
  EXPECT_EQ(reader.find("<publish>"), reader.rfind("<publish>"));
  EXPECT_NE(reader.find("<publish>\n          <topics>\n            <topic>ros_discovery_info"), std::string::npos);
  // Refusals name what is wrong.
  EXPECT_EQ(snakectl_run({}, {"security", "create_keystore", ks.string()}, out), 1);
  EXPECT_NE(out.find("already holds a keystore"), std::string::npos) << out;
  EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", ks.string(), "snake/relative"}, out), 1);
  EXPECT_NE(out.find("expected an absolute name like /snake/controller, got 'snake/relative'"), std::string::npos)
      << out;
  // An enclave the policy does not name gets nothing unless asked for explicitly; none is made.
  EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", ks.string(), "/intruder"}, out), 1);
  EXPECT_NE(out.find("enclave /intruder is not in policy "), std::string::npos) << out;
  EXPECT_NE(out.find("give --policy FILE, --read-only or --allow-all"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(ks / "enclaves" / "intruder"));
  EXPECT_EQ(snakectl_run({}, {"security", "create_enclave", ks.string(), "/e", "--not-after", "2030"}, out), 2) << out;
  EXPECT_NE(out.find("expected YYYY-MM-DDThh:mm:ss, got '2030'"), std::string::npos) << out;
  // create_permission re-signs an existing enclave from another policy.
  const fs::path policy = fs::path(::testing::TempDir()) / fresh("policy.xml");
  std::ofstream(policy) << "<policy version=\"0.2.0\"><enclaves><enclave path=\"/snake/hal\"><profiles>"
                           "<profile ns=\"/snake\" node=\"hal\"><topics publish=\"ALLOW\"><topic>only_this</topic>"
                           "</topics></profile></profiles></enclave></enclaves></policy>";
  ASSERT_EQ(snakectl_run({}, {"security", "create_permission", ks.string(), "/snake/hal", policy.string()}, out), 0)
      << out;
  ASSERT_EQ(run_command({"/usr/bin/openssl", "smime", "-verify", "-in", (hal / "permissions.p7s").string(), "-CAfile",
                         (hal / "permissions_ca.cert.pem").string()},
                        out),
            0);
  EXPECT_NE(out.find("<topic>rt/snake/only_this</topic>"), std::string::npos) << out;
  EXPECT_EQ(out.find("module_commands"), std::string::npos) << out;
  EXPECT_EQ(snakectl_run({}, {"security", "create_permission", ks.string(), "/snake/none", policy.string()}, out), 1);
  EXPECT_NE(out.find("no enclave /snake/none in keystore"), std::string::npos) << out;
}

// Fast DDS 2.9 checks both validity periods when a participant starts: the permissions grant's
// <validity> and the identity certificate's notBefore/notAfter.
TEST(SecurityEnvironment, ExpiredPermissionsAndExpiredCertificatesAreRefused) {
  const fs::path ks = keystore_with({"/snake/hal"});
  std::string out;
  ASSERT_EQ(
      snakectl_run({}, {"security", "create_enclave", ks.string(), "/snake/sim", "--not-after", "2021-01-01T00:00:00"},
                   out),
      0)
      << out;
  {
    SecurityEnvironment env(ks, "/snake/hal");
    EXPECT_NO_THROW(DdsParticipant("valid"));  // the control: same keystore, valid dates
  }
  {
    SecurityEnvironment env(ks, "/snake/sim");
    EXPECT_THROW(DdsParticipant("expired_permissions"), std::runtime_error);
  }
  // An identity certificate that expired in 2021, signed by the keystore's CA (openssl ca sets
  // both dates; x509 -req cannot make one in the past).
  const fs::path ca = fresh_dir("ca");
  std::ofstream(ca / "index.txt");
  std::ofstream(ca / "serial") << "1000\n";
  std::ofstream(ca / "ca.cnf")
      << "[ca]\ndefault_ca = d\n[d]\ndatabase = " << (ca / "index.txt").string() << "\nnew_certs_dir = " << ca.string()
      << "\nserial = " << (ca / "serial").string()
      << "\ndefault_md = sha256\npolicy = p\nunique_subject = no\n[p]\ncommonName = supplied\n";
  const fs::path hal = ks / "enclaves" / "snake" / "hal";
  ASSERT_EQ(run_command({"/usr/bin/openssl", "req", "-new", "-sha256", "-key", (hal / "key.pem").string(), "-out",
                         (ca / "request.pem").string(), "-subj", "/CN=\\/snake\\/hal"},
                        out),
            0)
      << out;
  ASSERT_EQ(run_command({"/usr/bin/openssl", "ca", "-batch", "-config", (ca / "ca.cnf").string(), "-cert",
                         (ks / "public" / "identity_ca.cert.pem").string(), "-keyfile",
                         (ks / "private" / "identity_ca.key.pem").string(), "-in", (ca / "request.pem").string(),
                         "-out", (hal / "cert.pem").string(), "-startdate", "20200101000000Z", "-enddate",
                         "20210101000000Z", "-notext"},
                        out),
            0)
      << out;
  SecurityEnvironment env(ks, "/snake/hal");
  EXPECT_THROW(DdsParticipant("expired_certificate"), std::runtime_error);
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

// `snakectl security revoke`: the identity goes on the keystore's CRL, which every enclave's
// identity CA then carries. The revoked enclave cannot start, and a thief who kept its files from
// before cannot talk to the others (they refuse its handshake); the rest still talk.
TEST(SecurityEnvironment, ARevokedIdentityCannotStartAndItsPeersRefuseIt) {
  const fs::path ks = keystore_with({"/snake/hal", "/snake/viewer", "/snake/controller"});
  const fs::path stolen = fresh_dir("stolen_keystore");
  fs::copy(ks, stolen, fs::copy_options::recursive);
  // Whether `reader` (from `reader_keystore`) hears the HAL's joint states within 8 s.
  auto hears = [&](const fs::path& reader_keystore, const std::string& reader) {
    std::unique_ptr<DdsParticipant> hal, listener;
    {
      SecurityEnvironment env(ks, "/snake/hal");
      hal = std::make_unique<DdsParticipant>("hal");
    }
    {
      SecurityEnvironment env(reader_keystore, reader);
      listener = std::make_unique<DdsParticipant>("listener");
    }
    Publisher<sensor_msgs::msg::JointStatePubSubType> states(*hal, topic_to_dds("/snake/joint_states"),
                                                             QosProfile::sensor_data());
    std::atomic<int> heard{0};
    Subscription<sensor_msgs::msg::JointStatePubSubType> sub(*listener, topic_to_dds("/snake/joint_states"),
                                                             QosProfile::sensor_data(),
                                                             [&](const auto&, const auto&) { ++heard; });
    return wait_until(
        [&] {
          states.publish(sensor_msgs::msg::JointState{});
          return heard > 0;
        },
        milliseconds(8000));
  };
  ASSERT_TRUE(hears(ks, "/snake/viewer"));  // before: the viewer reads joint states
  std::string out;
  ASSERT_EQ(snakectl_run({}, {"security", "revoke", ks.string(), "/snake/viewer"}, out), 0) << out;
  EXPECT_NE(out.find("revoked /snake/viewer (serial "), std::string::npos) << out;
  EXPECT_NE(out.find("the revocation list is in the identity CA of 3 enclaves"), std::string::npos) << out;
  {
    SecurityEnvironment env(ks, "/snake/viewer");
    EXPECT_THROW(DdsParticipant("revoked"), std::runtime_error);
  }
  EXPECT_FALSE(hears(stolen, "/snake/viewer"));  // its old files: the HAL refuses the handshake
  EXPECT_TRUE(hears(ks, "/snake/controller"));   // everyone else still talks
}

TEST(SecuredSystem, RunsEndToEndAndOnlyCredentialedParticipantsReadOrWrite) {
  const std::string ns = "/" + fresh("secured");
  const int port = free_port();  // the live view too, as ./run demo runs it
  // Every enclave from the shipped policy read for this namespace: the components', the live
  // view's, the operator's (/snakectl) and the read-only viewer's.
  const fs::path ks = keystore_with({ns + "/sim", ns + "/hal", ns + "/controller", ns + "/snake_launch",
                                     ns + "/foxglove_bridge", ns + "/viewer", "/snakectl"},
                                    {}, ns);
  const std::vector<std::string> secured = {"ROS_SECURITY_ENABLE=true", "ROS_SECURITY_KEYSTORE=" + ks.string(),
                                            "ROS_SECURITY_STRATEGY=Enforce"};
  const fs::path out = fresh_dir("secured_runs");
  std::vector<std::string> argv = {"/usr/bin/env"};
  argv.insert(argv.end(), secured.begin(), secured.end());
  argv.insert(argv.end(), {built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--namespace", ns,
                           "--duration", "0", "--no-plots", "--output", out.string(), "--viewer", std::to_string(port),
                           "-p", "sim:mode:=realtime"});  // realtime, until stopped: it lasts while the outsiders try
  ChildProcess launch(argv);
  ASSERT_TRUE(wait_until([&] { return launch.output().find("all active") != std::string::npos; }, milliseconds(60000)))
      << launch.output();

  // Without credentials: no topic of the system is even discovered, nothing is read.
  std::string text;
  EXPECT_EQ(snakectl_run({}, {"topic", "list"}, text), 0);
  EXPECT_EQ(text.find(ns + "/"), std::string::npos) << text;
  EXPECT_NE(snakectl_run({}, {"topic", "echo", ns + "/joint_states", "--once", "--timeout", "4"}, text), 0) << text;
  // With the policy's read-only viewer: joint states are read.
  std::vector<std::string> reader = secured;
  reader.push_back("ROS_SECURITY_ENCLAVE_OVERRIDE=" + ns + "/viewer");
  EXPECT_EQ(snakectl_run(reader, {"topic", "echo", ns + "/joint_states", "--once", "--timeout", "15"}, text), 0)
      << text;
  EXPECT_NE(text.find("position"), std::string::npos) << text;

  // An outsider without credentials floods joint_commands with NaN: nothing reaches the HAL.
  DdsParticipant outsider("outsider");
  Publisher<snake_msgs::msg::JointCommandPubSubType> flood(outsider, topic_to_dds(ns + "/joint_commands"),
                                                           QosProfile::sensor_data());
  // Least privilege: each identity is refused the writers the graph does not give it.
  auto refused = [&](const std::string& enclave, auto type_tag, const std::string& name) {
    SecurityEnvironment env(ks, enclave);
    DdsParticipant p("probe");
    try {
      Publisher<decltype(type_tag)> w(p, topic_to_dds(ns + "/" + name), QosProfile::sensor_data());
      return false;
    } catch (const std::runtime_error&) {
      return true;
    }
  };
  using JointCommands = snake_msgs::msg::JointCommandPubSubType;
  using ModuleCommands = snake_msgs::msg::ModuleCommandArrayPubSubType;
  using ModuleFeedback = snake_msgs::msg::ModuleFeedbackArrayPubSubType;
  using Twist = geometry_msgs::msg::TwistPubSubType;
  EXPECT_TRUE(refused(ns + "/sim", JointCommands{}, "joint_commands"));
  EXPECT_TRUE(refused(ns + "/sim", ModuleCommands{}, "module_commands"));
  EXPECT_FALSE(refused(ns + "/sim", ModuleFeedback{}, "module_feedback"));  // its own, for contrast
  EXPECT_TRUE(refused(ns + "/controller", ModuleCommands{}, "module_commands"));
  EXPECT_TRUE(refused(ns + "/controller", ModuleFeedback{}, "module_feedback"));
  EXPECT_TRUE(refused(ns + "/hal", JointCommands{}, "joint_commands"));
  for (const char* topic : {"joint_commands", "module_commands"})
    EXPECT_TRUE(refused("/snakectl", JointCommands{}, topic)) << topic;
  EXPECT_TRUE(refused(ns + "/viewer", JointCommands{}, "joint_commands"));
  EXPECT_TRUE(refused(ns + "/viewer", ModuleCommands{}, "module_commands"));
  EXPECT_TRUE(refused(ns + "/viewer", ModuleFeedback{}, "module_feedback"));
  EXPECT_TRUE(refused(ns + "/viewer", Twist{}, "cmd_vel"));

  // The shipped policy is what the running graph uses: snakectl (the operator's enclave) regenerates
  // it from discovery, and each component's grant is the same as the shipped one read for `ns`.
  const fs::path generated = fs::path(::testing::TempDir()) / fresh("generated_policy.xml");
  std::vector<std::string> operator_env = secured;
  operator_env.push_back("ROS_SECURITY_ENCLAVE_OVERRIDE=/snakectl");
  ASSERT_EQ(snakectl_run(operator_env, {"security", "generate_policy", generated.string()}, text, milliseconds(60000)),
            0)
      << text;
  const auto shipped = snake_dc::security::rebase(
      snake_dc::security::read_policy_file(source("config/security/snake_dc_policy.xml")), "/snake", ns);
  const auto seen = snake_dc::security::read_policy_file(generated.string());
  for (const char* component : {"/sim", "/hal", "/controller", "/snake_launch"}) {
    const auto* a = shipped.find(ns + component);
    const auto* b = seen.find(ns + component);
    ASSERT_TRUE(a && b) << component << "\n" << read_text(generated);
    const auto ga = snake_dc::security::dds_grant(*a), gb = snake_dc::security::dds_grant(*b);
    EXPECT_EQ(ga.allow_publish, gb.allow_publish) << component;
    EXPECT_EQ(ga.allow_subscribe, gb.allow_subscribe) << component;
  }

  // The live view works under its grant: a WebSocket client reads joint states through the bridge
  // (60 s: beside a loaded host's demo, the bridge's new reader is matched through the secure
  // discovery of a system that has just authenticated a dozen short-lived participants above).
  ASSERT_EQ(run_command({"/usr/bin/env", "node", source("tests/foxglove_bridge/foxglove_client.mjs"),
                         "ws://127.0.0.1:" + std::to_string(port), "--topic", ns + "/joint_states", "--count", "3",
                         "--timeout", "60"},
                        text, milliseconds(90000)),
            0)
      << text;
  EXPECT_NE(text.find("\"position\""), std::string::npos);

  {
    SecurityEnvironment env(ks, ns + "/viewer");
    DdsParticipant read_only("read_only");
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
  // The launch's grant covers what it records: /diagnostics of the three components is in run.mcap.
  fs::path run;
  for (const auto& e : fs::directory_iterator(out)) run = e.path();
  const auto summary = nlohmann::json::parse(std::ifstream(run / "summary.json"));
  EXPECT_GE(summary["files"]["run.mcap"]["/diagnostics"]["messages"].get<int>(), 3) << summary.dump(1);
  EXPECT_EQ(summary["files"]["run.mcap"]["/diagnostics"]["type"], "diagnostic_msgs/msg/DiagnosticArray");
}
