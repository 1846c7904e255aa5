#pragma once
// `snakectl security`: an SROS2-layout keystore made with openssl (no shell: argument vectors).
//   <keystore>/public/{ca,identity_ca,permissions_ca}.cert.pem   one ECDSA P-256 CA for both roles
//   <keystore>/private/{ca,identity_ca,permissions_ca}.key.pem   (as `ros2 security create_keystore`)
//   <keystore>/enclaves/governance.{xml,p7s}                     signed by the permissions CA
//   <keystore>/enclaves/<enclave>/  cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem
//                                   governance.p7s permissions.{xml,p7s}
// Governance (SROS2's default): no unauthenticated participants, join access control, discovery
// and liveliness encrypted, RTPS signed, every topic's data encrypted with read and write access
// control. An enclave may publish and subscribe every topic, or (read_only) only subscribe.

#include <string>

namespace snake_dc::snakectl {

/// Creates the keystore at `dir` (refused if `dir`/enclaves exists). Empty on success, else why.
std::string create_keystore(const std::string& dir);

/// Creates enclave `enclave` (absolute name, e.g. /snake/controller) in keystore `dir`: an
/// identity certificate with subject CN=<enclave> and its permissions. Empty on success, else why.
std::string create_enclave(const std::string& dir, const std::string& enclave, bool read_only);

/// `snakectl security <command>`: runs create_keystore or create_enclave, prints what was
/// created or "snakectl: <why>"; the exit code (0, or 1 on failure).
int run_security_command(const std::string& command, const std::string& dir, const std::string& enclave,
                         bool read_only);

}  // namespace snake_dc::snakectl
