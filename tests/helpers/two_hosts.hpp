#pragma once
// Two "hosts" for network tests: two network namespaces joined by a veth pair
// (10.200.0.1 <-> 10.200.0.2, the addresses config/dds/multi_host.xml lists), made by the test
// and removed again. Needs root and iproute2.

#include <unistd.h>

#include <string>
#include <vector>

#include "test_support.hpp"

namespace snake_dc::test {

/// Runs `ip` with `args`; true on exit code 0.
inline bool ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/sbin/ip"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string output;
  return run_command(argv, output, std::chrono::seconds(10)) == 0;
}

/// Two namespaces and the link between them, removed again on destruction.
struct TwoHosts {
  std::string a = "sdc" + std::to_string(::getpid()) + "a", b = "sdc" + std::to_string(::getpid()) + "b";
  std::string veth_a = "v" + a, veth_b = "v" + b;  // <= 15 characters
  bool up = false;
  TwoHosts() {
    const std::string& va = veth_a;
    const std::string& vb = veth_b;
    up = ip({"netns", "add", a}) && ip({"netns", "add", b}) &&
         ip({"link", "add", va, "type", "veth", "peer", "name", vb}) && ip({"link", "set", va, "netns", a}) &&
         ip({"link", "set", vb, "netns", b}) && ip({"-n", a, "addr", "add", "10.200.0.1/24", "dev", va}) &&
         ip({"-n", b, "addr", "add", "10.200.0.2/24", "dev", vb}) && ip({"-n", a, "link", "set", va, "up"}) &&
         ip({"-n", b, "link", "set", vb, "up"}) && ip({"-n", a, "link", "set", "lo", "up"}) &&
         ip({"-n", b, "link", "set", "lo", "up"});
  }
  ~TwoHosts() {
    ip({"netns", "del", a});  // deletes the veth pair with it
    ip({"netns", "del", b});
  }
  /// argv running `program` inside namespace `ns`, with the multi-host profile when `profile`.
  static std::vector<std::string> in(const std::string& ns, bool profile, std::vector<std::string> program) {
    std::vector<std::string> argv = {"/usr/sbin/ip", "netns", "exec", ns, "/usr/bin/env"};
    if (profile) {
      argv.push_back("SNAKE_DC_DDS_PROFILES_FILE=" + source("config/dds/multi_host.xml"));
      argv.push_back("SNAKE_DC_DDS_PROFILE=snake_dc_multi_host");
    } else {
      argv.push_back("-u");
      argv.push_back("SNAKE_DC_DDS_PROFILES_FILE");
    }
    argv.insert(argv.end(), program.begin(), program.end());
    return argv;
  }
};

inline bool can_make_namespaces() {
  if (::geteuid() != 0 || ::access("/usr/sbin/ip", X_OK) != 0) return false;
  const std::string probe = "sdc" + std::to_string(::getpid()) + "p";
  const bool ok = ip({"netns", "add", probe});
  if (ok) ip({"netns", "del", probe});
  return ok;
}

}  // namespace snake_dc::test
