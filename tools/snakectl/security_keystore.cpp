#include "security_keystore.hpp"

#include <cctype>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>
#include <memory>

#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/config_files.hpp"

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

bool write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

/// Runs openssl with `args` and returns what it printed in `out`; empty on success.
std::string openssl_output(const std::vector<std::string>& args, const fs::path& dir, std::string& out) {
  const fs::path log = dir / "private" / "openssl_output.log";
  if (auto e = openssl(args, log); !e.empty()) return e;
  std::ifstream in(log);
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return {};
}

/// The identity CA as enclaves hold it: the CA certificate, then the keystore's CRL if any (Fast
/// DDS 2.9 reads revocation lists only from the CA file itself; it has no CRL property).
std::string install_identity_ca(const fs::path& dir, const fs::path& enclave_dir) {
  std::ifstream ca(dir / "public" / "identity_ca.cert.pem"), crl(dir / "public" / "crl.pem");
  std::string text((std::istreambuf_iterator<char>(ca)), std::istreambuf_iterator<char>());
  if (crl) text.append(std::istreambuf_iterator<char>(crl), std::istreambuf_iterator<char>());
  return write(enclave_dir / "identity_ca.cert.pem", text) ? "" : "cannot write " + enclave_dir.string();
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

/// One topic rule: the data of topics matching `expression` encrypted, or only signed.
std::string topic_rule(const std::string& expression, bool encrypt) {
  const char* kind = encrypt ? "ENCRYPT" : "SIGN";
  return std::string("        <topic_rule>\n          <topic_expression>") + expression +
         "</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>" +
         kind + "</metadata_protection_kind>\n          <data_protection_kind>" + kind +
         "</data_protection_kind>\n        </topic_rule>\n";
}

/// SROS2's default governance, with the topics of `sign_only` (DDS names) signed rather than
/// encrypted: their rules come first, as the first matching rule applies.
std::string governance(const std::vector<std::string>& sign_only) {
  std::string rules;
  for (const auto& t : sign_only) rules += topic_rule(t, false);
  rules += topic_rule("*", true);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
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
)" + rules +
         R"(      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

/// The enclave's grant: from the policy, or one of the two policy-free grants.
std::string permissions(const std::string& enclave, const PermissionSource& source, std::string& error) {
  security::PolicyEnclave grant{enclave, {}};
  if (source.read_only || source.allow_all) {
    security::PolicyProfile everything{"/", "*", {{"topics", "subscribe", true, {"/*"}}}};
    if (source.allow_all)  // as SROS2's default policy: every topic and service
      for (const char* verb : {"publish", "request", "reply"})
        everything.rules.push_back({verb == std::string("publish") ? "topics" : "services", verb, true, {"/*"}});
    grant.profiles.push_back(everything);
    return security::permissions_xml(grant, source.validity);
  }
  const std::string file =
      source.policy_file.empty() ? runtime::find_config_file("security/snake_dc_policy.xml") : source.policy_file;
  if (file.empty()) {
    error = "no security/snake_dc_policy.xml installed or in the source tree: give --policy FILE";
    return {};
  }
  try {
    security::Policy policy = security::read_policy_file(file);
    if (!source.policy_namespace.empty() && source.policy_namespace != "/snake")
      policy = security::rebase(policy, "/snake", source.policy_namespace);
    const security::PolicyEnclave* found = policy.find(enclave);
    if (!found) {
      std::string known;
      for (const auto& e : policy.enclaves) known += (known.empty() ? "" : ", ") + e.path;
      error = "enclave " + enclave + " is not in policy " + file + " (it has " + known +
              "): give --policy FILE, --read-only or --allow-all";
      return {};
    }
    return security::permissions_xml(*found, source.validity);
  } catch (const security::PolicyError& e) {
    error = e.what();
    return {};
  }
}

/// Writes and signs the enclave's permissions.xml/p7s.
std::string write_permissions(const fs::path& dir, const fs::path& e, const std::string& enclave,
                              const PermissionSource& source) {
  std::string error;
  const std::string xml = permissions(enclave, source, error);
  if (!error.empty()) return error;
  if (!write(e / "permissions.xml", xml)) return "cannot write " + (e / "permissions.xml").string();
  return sign(dir, e / "permissions.xml", e / "permissions.p7s");
}

std::string check_enclave_name(const std::string& enclave) {
  if (enclave.size() < 2 || enclave.front() != '/' || enclave.back() == '/' || enclave.find("//") != std::string::npos)
    return "enclave: expected an absolute name like /snake/controller, got '" + enclave + "'";
  return {};
}

}  // namespace

std::string create_keystore(const std::string& dir_text, const std::vector<std::string>& sign_only) {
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
  const fs::path governance_file = dir / "enclaves" / "governance.xml";
  std::vector<std::string> dds_topics;
  for (const auto& t : sign_only) dds_topics.push_back("rt" + (t.front() == '/' ? t : "/" + t));
  if (!write(governance_file, governance(dds_topics))) return "cannot write " + governance_file.string();
  return sign(dir, governance_file, dir / "enclaves" / "governance.p7s");
}

std::string create_enclave(const std::string& dir_text, const std::string& enclave, const PermissionSource& source) {
  const fs::path dir(dir_text);
  if (!fs::exists(dir / "enclaves" / "governance.p7s"))
    return "'" + dir_text + "' is not a keystore (snakectl security create_keystore " + dir_text + ")";
  if (auto bad = check_enclave_name(enclave); !bad.empty()) return bad;
  {  // the permissions first: a policy that refuses leaves no half-made enclave behind
    std::string error;
    permissions(enclave, source, error);
    if (!error.empty()) return error;
  }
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
  fs::copy_file(dir / "public" / "permissions_ca.cert.pem", e / "permissions_ca.cert.pem",
                fs::copy_options::overwrite_existing, ec);
  if (auto r = install_identity_ca(dir, e); !r.empty()) return r;
  fs::copy_file(dir / "enclaves" / "governance.p7s", e / "governance.p7s", fs::copy_options::overwrite_existing, ec);
  if (ec) return "cannot copy into " + e.string() + ": " + ec.message();
  return write_permissions(dir, e, enclave, source);
}

std::string create_permission(const std::string& dir_text, const std::string& enclave, const PermissionSource& source) {
  if (auto bad = check_enclave_name(enclave); !bad.empty()) return bad;
  const fs::path dir(dir_text), e = fs::path(dir_text) / "enclaves" / enclave.substr(1);
  if (!fs::exists(e / "cert.pem"))
    return "no enclave " + enclave + " in keystore " + dir_text + " (snakectl security create_enclave " + dir_text +
           " " + enclave + ")";
  return write_permissions(dir, e, enclave, source);
}

std::string revoke(const std::string& dir_text, const std::string& enclave, std::string& report) {
  if (auto bad = check_enclave_name(enclave); !bad.empty()) return bad;
  const fs::path dir(dir_text), cert = dir / "enclaves" / enclave.substr(1) / "cert.pem";
  if (!fs::exists(cert)) return "no enclave " + enclave + " in keystore " + dir_text;
  std::string text;
  if (auto e = openssl_output({"x509", "-in", cert.string(), "-noout", "-serial", "-enddate", "-dateopt", "iso_8601"},
                              dir, text);
      !e.empty())
    return e;
  // "serial=HEX\nnotAfter=2036-12-14 15:59:53Z" -> the CA database's fields
  const auto serial_at = text.find("serial="), end_at = text.find("notAfter=");
  if (serial_at == std::string::npos || end_at == std::string::npos)
    return "cannot read " + cert.string() + ": " + text;
  const std::string serial = text.substr(serial_at + 7, text.find('\n', serial_at) - serial_at - 7);
  std::string end;  // YYMMDDHHMMSSZ
  for (char c : text.substr(end_at + 11, 17))
    if (std::isdigit(static_cast<unsigned char>(c))) end += c;
  const std::time_t now = std::time(nullptr);
  char revoked[16];
  std::strftime(revoked, sizeof revoked, "%y%m%d%H%M%SZ", std::gmtime(&now));
  {
    std::ofstream index(dir / "private" / "revoked.txt", std::ios::app);
    index << "R\t" << end << "Z\t" << revoked << "\t" << serial << "\tunknown\t/CN=" << enclave << "\n";
    std::ofstream cnf(dir / "private" / "crl.cnf");
    cnf << "[ca]\ndefault_ca = keystore\n[keystore]\ndatabase = " << (dir / "private" / "revoked.txt").string()
        << "\ndefault_md = sha256\ndefault_crl_days = " << kValidityDays << "\n";
    if (!index || !cnf) return "cannot write " + (dir / "private").string();
  }
  if (auto e =
          openssl({"ca", "-gencrl", "-config", (dir / "private" / "crl.cnf").string(), "-cert",
                   (dir / "public" / "identity_ca.cert.pem").string(), "-keyfile",
                   (dir / "private" / "identity_ca.key.pem").string(), "-out", (dir / "public" / "crl.pem").string()},
                  dir / "private" / "openssl.log");
      !e.empty())
    return e;
  int enclaves = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "enclaves"))
    if (entry.path().filename() == "cert.pem") {
      if (auto e = install_identity_ca(dir, entry.path().parent_path()); !e.empty()) return e;
      ++enclaves;
    }
  report = "revoked " + enclave + " (serial " + serial + "); the revocation list is in the identity CA of " +
           std::to_string(enclaves) + " enclaves";
  return {};
}

void add_security_commands(CLI::App& security, const std::string& ns, int& exit_code) {
  // Owned by the callbacks: the options live as long as the command line.
  struct Arguments {
    std::string keystore, enclave;
    std::vector<std::string> sign_only;
    PermissionSource source;
  };
  auto args = std::make_shared<Arguments>();
  auto report = [&exit_code](const std::string& error, const std::string& done) {
    if (!error.empty())
      std::cerr << "snakectl: " << error << "\n";
    else
      std::cout << done << "\n";
    exit_code = error.empty() ? 0 : 1;
  };
  CLI::App* keystore = security.add_subcommand("create_keystore", "Create a keystore: CA, signed governance");
  keystore->add_option("keystore", args->keystore, "Keystore folder (ROS_SECURITY_KEYSTORE)")->required();
  keystore->add_option("--sign-only", args->sign_only,
                       "Topics (ROS names, wildcards) whose data is signed, not encrypted: e.g. '*/joint_states'");
  keystore->callback([args, report] {
    report(create_keystore(args->keystore, args->sign_only), "keystore " + args->keystore + " created");
  });

  auto permission_options = [&](CLI::App* sub) {
    sub->add_option("keystore", args->keystore, "Keystore folder")->required();
    sub->add_option("enclave", args->enclave, "Enclave name, e.g. /snake/controller")->required();
    sub->add_option("--not-after", args->source.validity.not_after,
                    "Last moment the permissions are valid (UTC, YYYY-MM-DDThh:mm:ss)")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& v) {
              const bool shape =
                  v.size() == 19 && v[4] == '-' && v[7] == '-' && v[10] == 'T' && v[13] == ':' && v[16] == ':';
              return shape ? std::string() : "expected YYYY-MM-DDThh:mm:ss, got '" + v + "'";
            },
            "DATE"));
  };
  CLI::App* enclave = security.add_subcommand(
      "create_enclave", "Create an enclave: identity, and permissions from the policy (default: the shipped one)");
  permission_options(enclave);
  enclave->add_option("--policy", args->source.policy_file, "SROS2 policy file (default: security/snake_dc_policy.xml)")
      ->check(CLI::ExistingFile);
  auto* read_only =
      enclave->add_flag("--read-only", args->source.read_only, "No policy: may subscribe to every topic, publish none");
  enclave->add_flag("--allow-all", args->source.allow_all, "No policy: may publish and subscribe every topic")
      ->excludes(read_only);
  enclave->callback([args, report, &ns] {
    args->source.policy_namespace = ns;
    report(create_enclave(args->keystore, args->enclave, args->source), "enclave " + args->enclave + " created");
  });
  CLI::App* revoke_cmd =
      security.add_subcommand("revoke", "Revoke an enclave's identity: a CRL every enclave's identity CA carries");
  revoke_cmd->add_option("keystore", args->keystore, "Keystore folder")->required();
  revoke_cmd->add_option("enclave", args->enclave, "Enclave name")->required();
  revoke_cmd->callback([args, report] {
    std::string done;
    const std::string error = revoke(args->keystore, args->enclave, done);
    report(error, done);
  });
  CLI::App* permission =
      security.add_subcommand("create_permission", "Re-write an enclave's permissions from a policy file");
  permission_options(permission);
  permission->add_option("policy", args->source.policy_file, "SROS2 policy file")->required()->check(CLI::ExistingFile);
  permission->callback([args, report, &ns] {
    args->source.policy_namespace = ns;
    report(create_permission(args->keystore, args->enclave, args->source),
           "permissions of " + args->enclave + " created");
  });
}

}  // namespace snake_dc::snakectl
