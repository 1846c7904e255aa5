#include "snake_dc/runtime/dds_security.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "snake_dc/runtime/logging.hpp"

namespace snake_dc::runtime {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

std::optional<std::string> security_enclave_from_environment(const std::string& participant_name) {
  if (env("ROS_SECURITY_ENABLE") != "true") return std::nullopt;
  const std::string strategy = env("ROS_SECURITY_STRATEGY").empty() ? "Enforce" : env("ROS_SECURITY_STRATEGY");
  if (strategy != "Enforce" && strategy != "Permissive")
    throw std::runtime_error("ROS_SECURITY_STRATEGY: expected Enforce or Permissive, got '" + strategy + "'");
  const bool enforce = strategy == "Enforce";
  auto refuse = [&](const std::string& why) -> std::optional<std::string> {
    if (enforce) throw std::runtime_error("DDS Security (ROS_SECURITY_STRATEGY=Enforce): " + why);
    log(LogLevel::kWarn, participant_name, "DDS Security off (Permissive): " + why);
    return std::nullopt;
  };
  const std::string keystore = env("ROS_SECURITY_KEYSTORE");
  if (keystore.empty()) return refuse("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set");
  std::string enclave = env("ROS_SECURITY_ENCLAVE_OVERRIDE");
  if (enclave.empty())
    enclave = participant_name.empty() || participant_name.front() != '/' ? "/" + participant_name : participant_name;
  if (enclave.empty() || enclave.front() != '/') return refuse("enclave '" + enclave + "' is not an absolute name");
  const std::filesystem::path dir = std::filesystem::path(keystore) / "enclaves" / enclave.substr(1);
  for (const char* file : kEnclaveFiles)
    if (!std::filesystem::exists(dir / file))
      return refuse("enclave " + enclave + ": no " + (dir / file).string() + " (snakectl security create_enclave " +
                    keystore + " " + enclave + ")");
  return dir.string();
}

void apply_dds_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& enclave_dir) {
  auto& p = qos.properties().properties();
  // Fast DDS takes file:// URIs of absolute paths ("file:///keystore/...").
  const std::string f = "file://" + std::filesystem::absolute(enclave_dir).string() + "/";
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", f + "identity_ca.cert.pem");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", f + "cert.pem");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", f + "key.pem");
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", f + "permissions_ca.cert.pem");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", f + "governance.p7s");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", f + "permissions.p7s");
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace snake_dc::runtime
