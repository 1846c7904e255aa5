// The default participant must keep DDS on this machine: every UDP socket it opens is bound to
// 127.0.0.1 (no wildcard, no multicast group port), and the QoS has no multicast locator.
#include <arpa/inet.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <fastrtps/utils/IPLocator.h>
#include "../helpers/test_support.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

using namespace snake_dc::runtime;

namespace {

std::set<std::string> own_socket_inodes() {
  std::set<std::string> inodes;
  DIR* dir = opendir("/proc/self/fd");
  while (dirent* e = readdir(dir)) {
    char target[256] = {0};
    const std::string path = std::string("/proc/self/fd/") + e->d_name;
    if (readlink(path.c_str(), target, sizeof(target) - 1) > 0) {
      const std::string t = target;
      if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
    }
  }
  closedir(dir);
  return inodes;
}

// Local addresses (hex "0100007F:1CF2") of this process's UDP sockets.
std::vector<std::string> own_udp_local_addresses() {
  const auto inodes = own_socket_inodes();
  std::vector<std::string> out;
  for (const char* table : {"/proc/self/net/udp", "/proc/self/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
      fields >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
      if (inodes.count(inode)) out.push_back(local);
    }
  }
  return out;
}

}  // namespace

TEST(LoopbackProfile, QosHasNoMulticastAndLoopbackPeers) {
  const auto qos = loopback_participant_qos("x");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
  ASSERT_FALSE(qos.wire_protocol().builtin.initialPeersList.empty());
  for (const auto& l : qos.wire_protocol().builtin.initialPeersList)
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(l), "127.0.0.1");
}

TEST(LoopbackProfile, EverySocketIsBoundToLoopback) {
  const auto before = own_udp_local_addresses();
  EXPECT_TRUE(before.empty());
  DdsParticipant participant(snake_dc::test::unique("loopback_probe"));
  const auto sockets = own_udp_local_addresses();
  ASSERT_FALSE(sockets.empty());
  for (const auto& local : sockets) {
    // 127.0.0.1 is 0100007F in /proc's little-endian hex.
    EXPECT_EQ(local.substr(0, 8), "0100007F") << "socket bound to " << local;
  }
}

namespace {

/// Whether UDP port `port` on 127.0.0.1 is free now (bind and release it).
bool udp_port_free(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return free;
}

/// Sets an environment variable for one scope.
struct ScopedVariable {
  ScopedVariable(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
  ~ScopedVariable() { ::unsetenv(name_); }
  const char* name_;
};

}  // namespace

TEST(LoopbackProfile, AParticipantIdFromTheEnvironmentGivesItThatIdsPorts) {
  // The discovery unicast port of participant id `id` (RTPS 9.6.1.1: PB + DG domain + d1 + PG id).
  const auto port_of = [](int id) { return 7400 + 250 * domain_id_from_environment() + 10 + 2 * id; };
  int id = 31;
  while (id > 16 && !(udp_port_free(port_of(id)) && udp_port_free(port_of(id) + 1))) --id;  // others may hold some
  ScopedVariable variable(kParticipantIdVariable, std::to_string(id));
  EXPECT_EQ(participant_id_from_environment(), id);
  DdsParticipant participant(snake_dc::test::fresh("participant_id_probe"));
  char expected[16];
  std::snprintf(expected, sizeof(expected), "0100007F:%04X", port_of(id));
  const auto sockets = own_udp_local_addresses();
  EXPECT_NE(std::find(sockets.begin(), sockets.end(), expected), sockets.end()) << "no socket on " << expected;
}

TEST(LoopbackProfile, AProcesssParticipantsTakeItsIdsInTurnAndGiveThemBack) {
  // The bridge has two participants: both from the launcher's id (one each), neither refused as a
  // duplicate id (Fast DDS aborts the second of one id in a process).
  const auto port_of = [](int id) { return 7400 + 250 * domain_id_from_environment() + 10 + 2 * id; };
  const auto free = [&](int id) { return udp_port_free(port_of(id)) && udp_port_free(port_of(id) + 1); };
  int id = 30;
  while (id > 16 && !(free(id) && free(id + 1))) --id;
  ScopedVariable variable(kParticipantIdVariable, std::to_string(id));
  const auto bound = [&](int on) {
    char expected[16];
    std::snprintf(expected, sizeof(expected), "0100007F:%04X", port_of(on));
    const auto sockets = own_udp_local_addresses();
    return std::find(sockets.begin(), sockets.end(), expected) != sockets.end();
  };
  {
    DdsParticipant first(snake_dc::test::fresh("participant_id_first"));
    DdsParticipant second(snake_dc::test::fresh("participant_id_second"));
    EXPECT_TRUE(bound(id));
    EXPECT_TRUE(bound(id + 1));
    DdsParticipant third(snake_dc::test::fresh("participant_id_third"));  // beyond the two: Fast DDS picks
  }
  EXPECT_FALSE(bound(id));
  DdsParticipant again(snake_dc::test::fresh("participant_id_again"));  // the first id is free again
  EXPECT_TRUE(bound(id));
  EXPECT_FALSE(bound(id + 1));
}

TEST(LoopbackProfile, AMalformedParticipantIdIsRefusedNamingTheVariable) {
  for (const char* bad : {"x", "120", "-1", "3x"}) {
    ScopedVariable variable(kParticipantIdVariable, bad);
    try {
      DdsParticipant participant(snake_dc::test::fresh("participant_id_bad"));
      ADD_FAILURE() << bad << " was taken";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("SNAKE_DC_DDS_PARTICIPANT_ID: expected an integer in [0, 119], got '") + bad + "'");
    }
  }
  ::unsetenv(kParticipantIdVariable);
  EXPECT_EQ(participant_id_from_environment(), -1);
}
