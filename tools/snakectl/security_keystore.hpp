#pragma once
// `snakectl security`: an SROS2-layout keystore made with openssl (no shell: argument vectors).
//   <keystore>/public/{ca,identity_ca,permissions_ca}.cert.pem   one ECDSA P-256 CA for both roles
//   <keystore>/private/{ca,identity_ca,permissions_ca}.key.pem   (as `ros2 security create_keystore`)
//   <keystore>/enclaves/governance.{xml,p7s}                     signed by the permissions CA
//   <keystore>/enclaves/<enclave>/  cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem
//                                   governance.p7s permissions.{xml,p7s}
// Governance (SROS2's default): no unauthenticated participants, join access control, discovery
// and liveliness encrypted, RTPS signed, every topic's data encrypted with read and write access
// control. Permissions come from an SROS2 policy (security/security_policy.hpp): by default the
// shipped config/security/snake_dc_policy.xml, in which each component may use exactly the
// topics and services the running graph showed it using; --read-only and --allow-all are the two
// policy-free grants (subscribe to everything; SROS2's default policy, everything). `revoke` puts
// an identity on the keystore's CRL, which every enclave's identity CA file then carries.

#include <string>
#include <vector>

#include "snake_dc/security/security_policy.hpp"

namespace CLI {
class App;
}

namespace snake_dc::snakectl {

/// Where an enclave's permissions come from.
struct PermissionSource {
  std::string policy_file;       ///< "" = the installed security/snake_dc_policy.xml
  std::string policy_namespace;  ///< the policy's /snake is read as this namespace ("" or /snake: as written)
  bool read_only = false;        ///< subscribe to every topic, publish none (a monitoring station)
  bool allow_all = false;        ///< publish and subscribe every topic (SROS2's default policy)
  security::Validity validity;
};

/// Creates the keystore at `dir` (refused if `dir`/enclaves exists), its governance encrypting
/// every topic's data except those matching `sign_only` (ROS names, fnmatch wildcards), which are
/// signed only. Empty on success, else why.
std::string create_keystore(const std::string& dir, const std::vector<std::string>& sign_only = {});

/// Creates enclave `enclave` (absolute name, e.g. /snake/controller) in keystore `dir`: an
/// identity certificate with subject CN=<enclave> and its signed permissions. Empty or why.
std::string create_enclave(const std::string& dir, const std::string& enclave, const PermissionSource& source);

/// Re-writes and re-signs the permissions of existing enclave `enclave` (`ros2 security
/// create_permission`). Empty on success, else why.
std::string create_permission(const std::string& dir, const std::string& enclave, const PermissionSource& source);

/// Revokes enclave `enclave`'s identity certificate: adds it to the keystore's CRL
/// (public/crl.pem, signed by the identity CA) and puts the CRL into every enclave's
/// identity_ca.cert.pem, so peers refuse its handshake and it cannot start. `report` says what was
/// done. Empty on success, else why.
std::string revoke(const std::string& dir, const std::string& enclave, std::string& report);

/// Adds `snakectl security create_keystore | create_enclave | create_permission` to `app`; each
/// runs from its own callback and sets `exit_code` (0, or 1 with "snakectl: <why>" on stderr).
/// `ns` is the global --namespace (the namespace the shipped policy is read for).
void add_security_commands(CLI::App& security, const std::string& ns, int& exit_code);

}  // namespace snake_dc::snakectl
