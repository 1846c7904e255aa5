#pragma once
/// SROS2 access-control policies (policy format 0.2.0, ros2/sros2 `policy.xsd`): read a policy
/// file, turn one enclave's profiles into the DDS permissions grant SROS2's `permissions.xsl`
/// makes, and write a policy from an observed graph (`ros2 security generate_policy`). Pure: no
/// DDS, no openssl; the keystore (snakectl) signs what this writes.
///
/// Names as SROS2 resolves them: "/abs" as is, "~/x" under the profile's node, "x" under its ns;
/// topics map to DDS "rt<name>", services to "rq<name>Request" / "rr<name>Reply", actions to
/// their three services and two topics under "<name>/_action/". Wildcards (fnmatch, as Fast DDS
/// matches them) pass through.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake_dc::security {

/// A policy file that cannot be used: "<file>:<line>: <what>, expected <what>".
struct PolicyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One `<topics|services|actions VERB="ALLOW|DENY">` list of a profile, names fully qualified.
struct PolicyRule {
  std::string kind;  ///< "topics", "services" or "actions"
  std::string verb;  ///< publish/subscribe, request/reply, call/execute
  bool allow = true;
  std::vector<std::string> names;
};

/// A node's profile: its namespace, name and rules.
struct PolicyProfile {
  std::string ns, node;
  std::vector<PolicyRule> rules;
};

/// An enclave (one DDS identity, CN=<path>) and the profiles of the nodes it runs.
struct PolicyEnclave {
  std::string path;
  std::vector<PolicyProfile> profiles;
};

struct Policy {
  std::vector<PolicyEnclave> enclaves;
  /// The enclave with this path, or nullptr.
  const PolicyEnclave* find(const std::string& path) const;
};

/// Reads a policy file (XInclude of `href` with `xpointer(/ROOT/*)` or of a whole file is
/// resolved relative to the including file, as SROS2's common/*.xml are).
Policy read_policy_file(const std::string& path);

/// The same policy with namespace `from` (e.g. "/snake") replaced by `to` in every enclave path,
/// profile ns and absolute name under it: the shipped policy for a system launched elsewhere.
Policy rebase(const Policy& policy, const std::string& from, const std::string& to);

/// The DDS topics one enclave may (allow) or may not (deny) publish and subscribe.
struct DdsGrant {
  std::vector<std::string> allow_publish, allow_subscribe, deny_publish, deny_subscribe;  ///< sorted, unique
};
DdsGrant dds_grant(const PolicyEnclave& enclave);

/// The grant's validity (UTC, "YYYY-MM-DDThh:mm:ss").
struct Validity {
  std::string not_before = "2020-01-01T00:00:00", not_after = "2035-01-01T00:00:00";
};

/// The DDS permissions document of `enclave` (one grant, CN=<path>, domains 0..232, deny rule
/// first, then the allow rule, ros_discovery_info allowed as rmw needs it, default DENY).
std::string permissions_xml(const PolicyEnclave& enclave, const Validity& validity);

/// What a node was seen to use: DDS topics of its readers and writers.
struct ObservedNode {
  std::string fqn;  ///< /ns/name
  std::vector<std::string> reader_topics, writer_topics;
};

/// A policy from an observed graph: enclave -> the nodes it runs; each DDS endpoint becomes the
/// rule that allows exactly it (names relative to the profile's ns, "~/" for the node's own).
std::string policy_xml(const std::map<std::string, std::vector<ObservedNode>>& graph);

}  // namespace snake_dc::security
