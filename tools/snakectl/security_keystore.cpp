#include "security_keystore.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "snake_dc/runtime/child_process.hpp"

namespace snake_dc::snakectl {
namespace fs = std::filesystem;
namespace {

constexpr int kValidityDays = 3650;

/// Runs openssl with `args`, its output in `log`; empty on success.
std::string openssl(std::vector<std::string> args, const fs::path& log) {
  args.insert(args.begin(), "/usr/bin/openssl");
  const pid_t pid = runtime::spawn_process(args, log.string());
  if (pid < 0) return "cannot run openssl (Debian package openssl)";
  if (runtime::wait_process(pid) != 0) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return "openssl " + args.at(1) + " failed: " + text;
  }
  return {};
}

/// Signs `xml` as S/MIME with the permissions CA of keystore `dir` into `p7s`.
std::string sign(const fs::path& dir, const fs::path& xml, const fs::path& p7s) {
  return openssl({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer",
                  (dir / "public" / "permissions_ca.cert.pem").string(), "-inkey",
                  (dir / "private" / "permissions_ca.key.pem").string()},
                 dir / "private" / "openssl.log");
}

/// An X.509 subject with `cn` as its common name, escaped for openssl -subj ('/' separates RDNs).
std::string subject(const std::string& cn) {
  std::string out = "/CN=";
  for (char c : cn) {
    if (c == '/' || c == '\\' || c == '+' || c == ',' || c == '=') out += '\\';
    out += c;
  }
  return out;
}

bool write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

const char* kGovernance = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";

std::string permissions(const std::string& enclave, bool read_only) {
  std::string rules = "        <subscribe><topics><topic>*</topic></topics></subscribe>\n";
  if (!read_only) rules = "        <publish><topics><topic>*</topic></topics></publish>\n" + rules;
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" +
         enclave + R"(">
      <subject_name>CN=)" +
         enclave + R"(</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
)" + rules +
         R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace

std::string create_keystore(const std::string& dir_text) {
  const fs::path dir(dir_text);
  if (fs::exists(dir / "enclaves")) return "'" + dir_text + "' already holds a keystore";
  std::error_code ec;
  for (const char* sub : {"public", "private", "enclaves"}) fs::create_directories(dir / sub, ec);
  if (ec) return "cannot create '" + dir_text + "': " + ec.message();
  const fs::path log = dir / "private" / "openssl.log";
  const fs::path key = dir / "private" / "ca.key.pem", cert = dir / "public" / "ca.cert.pem";
  if (auto e = openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key.string()}, log); !e.empty())
    return e;
  if (auto e = openssl({"req", "-x509", "-new", "-sha256", "-key", key.string(), "-out", cert.string(), "-days",
                        std::to_string(kValidityDays), "-subj", subject("snake_dc keystore CA")},
                       log);
      !e.empty())
    return e;
  // One CA in both roles, under both names (as ros2 security create_keystore).
  for (const char* role : {"identity_ca", "permissions_ca"}) {
    fs::copy_file(cert, dir / "public" / (std::string(role) + ".cert.pem"), fs::copy_options::overwrite_existing, ec);
    fs::copy_file(key, dir / "private" / (std::string(role) + ".key.pem"), fs::copy_options::overwrite_existing, ec);
  }
  if (ec) return "cannot copy the CA: " + ec.message();
  const fs::path governance = dir / "enclaves" / "governance.xml";
  if (!write(governance, kGovernance)) return "cannot write " + governance.string();
  return sign(dir, governance, dir / "enclaves" / "governance.p7s");
}

std::string create_enclave(const std::string& dir_text, const std::string& enclave, bool read_only) {
  const fs::path dir(dir_text);
  if (!fs::exists(dir / "enclaves" / "governance.p7s"))
    return "'" + dir_text + "' is not a keystore (snakectl security create_keystore " + dir_text + ")";
  if (enclave.size() < 2 || enclave.front() != '/' || enclave.back() == '/' || enclave.find("//") != std::string::npos)
    return "enclave: expected an absolute name like /snake/controller, got '" + enclave + "'";
  const fs::path e = dir / "enclaves" / enclave.substr(1);
  std::error_code ec;
  fs::create_directories(e, ec);
  if (ec) return "cannot create " + e.string() + ": " + ec.message();
  const fs::path log = dir / "private" / "openssl.log";
  const fs::path key = e / "key.pem", request = e / "request.pem";
  if (auto r = openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key.string()}, log); !r.empty())
    return r;
  if (auto r = openssl(
          {"req", "-new", "-sha256", "-key", key.string(), "-out", request.string(), "-subj", subject(enclave)}, log);
      !r.empty())
    return r;
  if (auto r = openssl({"x509", "-req", "-sha256", "-in", request.string(), "-CA",
                        (dir / "public" / "identity_ca.cert.pem").string(), "-CAkey",
                        (dir / "private" / "identity_ca.key.pem").string(), "-CAcreateserial", "-CAserial",
                        (dir / "private" / "ca.srl").string(), "-out", (e / "cert.pem").string(), "-days",
                        std::to_string(kValidityDays)},
                       log);
      !r.empty())
    return r;
  fs::remove(request, ec);
  for (const char* role : {"identity_ca", "permissions_ca"})
    fs::copy_file(dir / "public" / (std::string(role) + ".cert.pem"), e / (std::string(role) + ".cert.pem"),
                  fs::copy_options::overwrite_existing, ec);
  fs::copy_file(dir / "enclaves" / "governance.p7s", e / "governance.p7s", fs::copy_options::overwrite_existing, ec);
  if (ec) return "cannot copy into " + e.string() + ": " + ec.message();
  if (!write(e / "permissions.xml", permissions(enclave, read_only))) return "cannot write permissions.xml";
  return sign(dir, e / "permissions.xml", e / "permissions.p7s");
}

int run_security_command(const std::string& command, const std::string& dir, const std::string& enclave,
                         bool read_only) {
  const bool keystore = command == "create_keystore";
  const std::string error = keystore ? create_keystore(dir) : create_enclave(dir, enclave, read_only);
  if (!error.empty()) {
    std::cerr << "snakectl: " << error << "\n";
    return 1;
  }
  std::cout << (keystore ? "keystore " + dir : "enclave " + enclave) << " created\n";
  return 0;
}

}  // namespace snake_dc::snakectl
