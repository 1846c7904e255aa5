// SROS2 policies without DDS: reading (names resolved as SROS2 resolves them, XInclude, errors
// naming file, line and what was expected), the DDS permissions one enclave gets (the closed form
// SROS2's permissions.xsl gives), and policies generated from an observed graph (round trip).
#include "snake_dc/security/security_policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace snake_dc::security;

namespace {

fs::path folder() {
  static int n = 0;
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("policy_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const fs::path& file) {
  try {
    read_policy_file(file.string());
  } catch (const PolicyError& e) {
    return e.what();
  }
  return "no error";
}

const char* kPolicy = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <enclaves>
    <enclave path="/robot/driver">
      <profiles>
        <profile ns="/robot" node="driver">
          <xi:include href="common/node.xml" xpointer="xpointer(/profile/*)"/>
          <topics publish="ALLOW" subscribe="DENY">
            <topic>cmd</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/tf</topic>
            <topic>~/status</topic>
          </topics>
          <services request="ALLOW">
            <service>arm/home</service>
          </services>
          <actions call="ALLOW">
            <action>navigate</action>
          </actions>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/robot/other">
      <profiles><profile ns="/" node="other"/></profiles>
    </enclave>
  </enclaves>
</policy>
)xml";

const char* kNodeCommon = R"(<profile ns="" node="">
  <services reply="ALLOW">
    <service>~/get_parameters</service>
  </services>
</profile>
)";

}  // namespace

TEST(SecurityPolicy, ReadsProfilesWithNamesResolvedAsSros2AndIncludesResolved) {
  const fs::path dir = folder();
  fs::create_directories(dir / "common");
  write(dir / "common" / "node.xml", kNodeCommon);
  const Policy policy = read_policy_file(write(dir / "policy.xml", kPolicy).string());
  ASSERT_EQ(policy.enclaves.size(), 2u);
  const PolicyEnclave* driver = policy.find("/robot/driver");
  ASSERT_NE(driver, nullptr);
  EXPECT_EQ(policy.find("/robot"), nullptr);
  ASSERT_EQ(driver->profiles.size(), 1u);
  const auto& rules = driver->profiles[0].rules;
  ASSERT_EQ(rules.size(), 6u);
  EXPECT_EQ(rules[0].kind, "services");  // from the include, under this profile's node
  EXPECT_EQ(rules[0].names, std::vector<std::string>{"/robot/driver/get_parameters"});
  EXPECT_EQ(rules[1].verb, "publish");
  EXPECT_TRUE(rules[1].allow);
  EXPECT_EQ(rules[2].verb, "subscribe");
  EXPECT_FALSE(rules[2].allow);
  EXPECT_EQ(rules[2].names, std::vector<std::string>{"/robot/cmd"});
  EXPECT_EQ(rules[3].names, (std::vector<std::string>{"/tf", "/robot/driver/status"}));
  EXPECT_EQ(rules[4].names, std::vector<std::string>{"/robot/arm/home"});
  EXPECT_EQ(rules[5].kind, "actions");
}

TEST(SecurityPolicy, PermissionsAreTheGrantSros2Writes) {
  const fs::path dir = folder();
  fs::create_directories(dir / "common");
  write(dir / "common" / "node.xml", kNodeCommon);
  const Policy policy = read_policy_file(write(dir / "policy.xml", kPolicy).string());
  const DdsGrant g = dds_grant(*policy.find("/robot/driver"));
  EXPECT_EQ(g.allow_publish,
            (std::vector<std::string>{"rq/robot/arm/homeRequest", "rq/robot/navigate/_action/cancel_goalRequest",
                                      "rq/robot/navigate/_action/get_resultRequest",
                                      "rq/robot/navigate/_action/send_goalRequest",
                                      "rr/robot/driver/get_parametersReply", "rt/robot/cmd"}));
  EXPECT_EQ(g.allow_subscribe,
            (std::vector<std::string>{
                "rq/robot/driver/get_parametersRequest", "rr/robot/arm/homeReply",
                "rr/robot/navigate/_action/cancel_goalReply", "rr/robot/navigate/_action/get_resultReply",
                "rr/robot/navigate/_action/send_goalReply", "rt/robot/driver/status",
                "rt/robot/navigate/_action/feedback", "rt/robot/navigate/_action/status", "rt/tf"}));
  EXPECT_TRUE(g.deny_publish.empty());
  EXPECT_EQ(g.deny_subscribe, std::vector<std::string>{"rt/robot/cmd"});

  // The document: deny before allow (the first matching rule decides), ros_discovery_info, DENY.
  PolicyEnclave small{"/a/b",
                      {{"/a", "b", {{"topics", "publish", true, {"/a/x"}}, {"topics", "subscribe", false, {"/a/y"}}}}}};
  EXPECT_EQ(permissions_xml(small, {"2026-01-01T00:00:00", "2027-01-01T00:00:00"}),
            R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/a/b">
      <subject_name>CN=/a/b</subject_name>
      <validity><not_before>2026-01-01T00:00:00</not_before><not_after>2027-01-01T00:00:00</not_after></validity>
      <deny_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <subscribe>
          <topics>
            <topic>rt/a/y</topic>
          </topics>
        </subscribe>
      </deny_rule>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
            <topic>rt/a/x</topic>
          </topics>
        </publish>
      </allow_rule>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
            <topic>ros_discovery_info</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>ros_discovery_info</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)");
}

TEST(SecurityPolicy, BadPoliciesAreRefusedNamingFileLineAndWhatWasExpected) {
  const fs::path dir = folder();
  auto policy_with = [&](const std::string& name, const std::string& profile_body) {
    return write(dir / name,
                 "<policy version=\"0.2.0\">\n<enclaves>\n<enclave path=\"/e\">\n<profiles>\n"
                 "<profile ns=\"/\" node=\"n\">\n" +
                     profile_body + "\n</profile>\n</profiles>\n</enclave>\n</enclaves>\n</policy>\n");
  };
  const fs::path qualifier = policy_with("q.xml", "<topics publish=\"MAYBE\"><topic>x</topic></topics>");
  EXPECT_EQ(error_of(qualifier), qualifier.string() + ":6: <topics> publish=\"MAYBE\": expected ALLOW or DENY");
  const fs::path verb = policy_with("v.xml", "<services publish=\"ALLOW\"><service>x</service></services>");
  EXPECT_EQ(error_of(verb), verb.string() + ":6: <services> attribute publish: expected reply or request");
  const fs::path none = policy_with("n.xml", "<topics><topic>x</topic></topics>");
  EXPECT_EQ(error_of(none),
            none.string() + ":6: <topics>: no publish or subscribe attribute, expected one (ALLOW or DENY)");
  const fs::path item = policy_with("i.xml", "<topics publish=\"ALLOW\"><service>x</service></topics>");
  EXPECT_EQ(error_of(item), item.string() + ":6: <service> in <topics>: expected <topic>");
  const fs::path list = policy_with("l.xml", "<params publish=\"ALLOW\"/>");
  EXPECT_EQ(error_of(list), list.string() + ":6: <params> in a profile: expected topics, services or actions");
  const fs::path include = policy_with("x.xml", "<xi:include href=\"missing.xml\"/>");
  EXPECT_EQ(error_of(include), (dir / "missing.xml").string() + ": no such file");
  const fs::path pointer = policy_with("p.xml", "<xi:include href=\"q.xml\" xpointer=\"xpointer(//topics)\"/>");
  EXPECT_EQ(error_of(pointer), pointer.string() +
                                   ":6: xi:include xpointer 'xpointer(//topics)': expected 'xpointer(/policy/*)' "
                                   "(the children of the included file's root) or none");
  const fs::path path = write(dir / "r.xml",
                              "<policy version=\"0.2.0\"><enclaves>\n<enclave path=\"e\"/>"
                              "</enclaves></policy>");
  EXPECT_EQ(error_of(path), path.string() + ":2: path 'e': expected an absolute enclave name");
  const fs::path twice = write(dir / "t.xml",
                               "<policy version=\"0.2.0\"><enclaves>\n<enclave path=\"/e\"/>\n"
                               "<enclave path=\"/e\"/></enclaves></policy>");
  EXPECT_EQ(error_of(twice), twice.string() + ":3: enclave /e appears twice");
  const fs::path version = write(dir / "w.xml", "<policy><enclaves/></policy>");
  EXPECT_EQ(error_of(version),
            version.string() + ":1: <policy>: no attribute version, expected the policy format's version (0.2.0)");
  const fs::path broken = write(dir / "b.xml", "<policy version=\"0.2.0\">\n<enclaves>\n</policy>");
  // tinyxml2's own words, at the line of the element left open.
  EXPECT_EQ(error_of(broken).rfind(broken.string() + ":2: Error=XML_ERROR_MISMATCHED_ELEMENT", 0), 0u)
      << error_of(broken);
  EXPECT_EQ(error_of(dir / "absent.xml"), (dir / "absent.xml").string() + ": no such file");
}

TEST(SecurityPolicy, GeneratedFromAGraphItAllowsExactlyWhatEachNodeUsed) {
  const ObservedNode controller{"/snake/controller",
                                {"rt/snake/joint_states", "rq/snake/controller/get_stateRequest",
                                 "rr/snake/planner/planReply", "ros_discovery_info"},
                                {"rt/snake/joint_commands", "rt/diagnostics", "rr/snake/controller/get_stateReply",
                                 "rq/snake/planner/planRequest", "rt/snake/controller/transition_event"}};
  const ObservedNode launcher{"/snake_launch", {"rt/snake/joint_states"}, {"rq/snake/controller/get_stateRequest"}};
  const std::string xml = policy_xml({{"/snake/controller", {controller}}, {"/snake_launch", {launcher, launcher}}});
  EXPECT_NE(xml.find("<profile ns=\"/snake\" node=\"controller\">\n          <services reply=\"ALLOW\">\n"
                     "            <service>~/get_state</service>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<topic>~/transition_event</topic>"), std::string::npos);
  EXPECT_NE(xml.find("<topic>/diagnostics</topic>"), std::string::npos);
  EXPECT_NE(xml.find("<profile ns=\"/\" node=\"snake_launch\">"), std::string::npos);
  const fs::path file = write(folder() / "generated.xml", xml);
  const Policy policy = read_policy_file(file.string());
  ASSERT_EQ(policy.enclaves.size(), 2u);
  ASSERT_EQ(policy.find("/snake_launch")->profiles.size(), 1u);  // the two sightings merged
  const DdsGrant g = dds_grant(*policy.find("/snake/controller"));
  // Writers are publications; a server also reads requests and a client replies, so each
  // service adds its other half (what rmw creates for it).
  EXPECT_EQ(g.allow_publish, (std::vector<std::string>{
                                 "rq/snake/planner/planRequest", "rr/snake/controller/get_stateReply", "rt/diagnostics",
                                 "rt/snake/controller/transition_event", "rt/snake/joint_commands"}));
  EXPECT_EQ(g.allow_subscribe, (std::vector<std::string>{"rq/snake/controller/get_stateRequest",
                                                         "rr/snake/planner/planReply", "rt/snake/joint_states"}));
  const DdsGrant l = dds_grant(*policy.find("/snake_launch"));
  EXPECT_EQ(l.allow_publish, std::vector<std::string>{"rq/snake/controller/get_stateRequest"});
  EXPECT_EQ(l.allow_subscribe,
            (std::vector<std::string>{"rr/snake/controller/get_stateReply", "rt/snake/joint_states"}));
}

TEST(SecurityPolicy, RebaseMovesOneNamespaceAndLeavesOthers) {
  const Policy p{{{"/snake/hal", {{"/snake", "hal", {{"topics", "publish", true, {"/snake/x", "/tf", "/snakes/y"}}}}}},
                  {"/snakectl", {{"/snake", "snakectl", {}}}}}};
  const Policy r = rebase(p, "/snake", "/robot2");
  EXPECT_EQ(r.enclaves[0].path, "/robot2/hal");
  EXPECT_EQ(r.enclaves[0].profiles[0].ns, "/robot2");
  EXPECT_EQ(r.enclaves[0].profiles[0].rules[0].names, (std::vector<std::string>{"/robot2/x", "/tf", "/snakes/y"}));
  EXPECT_EQ(r.enclaves[1].path, "/snakectl");
  EXPECT_EQ(r.enclaves[1].profiles[0].ns, "/robot2");
}
