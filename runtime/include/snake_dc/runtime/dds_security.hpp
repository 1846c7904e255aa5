#pragma once
/// DDS Security the SROS2 way: Fast DDS's built-in plugins (PKI-DH authentication,
/// Access-Permissions, AES-GCM-GMAC) configured from a keystore made by `snakectl security`.
///
/// Environment (as ROS 2): ROS_SECURITY_ENABLE=true turns it on; ROS_SECURITY_KEYSTORE is the
/// keystore; the enclave is ROS_SECURITY_ENCLAVE_OVERRIDE when set, else the participant's name
/// (the node's fully qualified name, e.g. /snake/controller: one identity per component;
/// rcl's default would be "/"; a relative name such as snakectl's becomes /snakectl). ROS_SECURITY_STRATEGY=Enforce
/// (the default here) refuses to start without the enclave's files; Permissive starts unsecured with a warning. Enclave
/// files (SROS2 names): identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem, governance.p7s,
/// permissions.p7s in <keystore>/enclaves/<enclave>/.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <optional>
#include <string>

namespace snake_dc::runtime {

/// The enclave folder a participant named `participant_name` must use, or nullopt when security
/// is off (or Permissive and the enclave is incomplete: warned). Throws std::runtime_error
/// naming the variable or the missing file in Enforce mode.
std::optional<std::string> security_enclave_from_environment(const std::string& participant_name);

/// Sets the dds.sec.* properties of `qos` for the enclave in `enclave_dir`.
void apply_dds_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& enclave_dir);

/// The files an enclave folder must hold (SROS2 names).
inline constexpr const char* kEnclaveFiles[] = {"identity_ca.cert.pem",    "cert.pem",       "key.pem",
                                                "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};

}  // namespace snake_dc::runtime
