// Every test process runs in a DDS domain of its own, taken from a pool before main(): a ROS 2
// system, the demo (domain 0, namespace /snake) or another test on the host sees none of its
// traffic, and it none of theirs (global topics such as /clock, /tf and ros_discovery_info
// included). The domain is held with an flock on /tmp/snake_dc_test_domain_<id>.lock for the
// process's life; child processes (components, snake_launch, snakectl) inherit ROS_DOMAIN_ID.
// Domains 100-219 (below 233, so the RTPS ports stay under 65535). SNAKE_DC_TEST_DOMAIN=inherit
// keeps the environment's ROS_DOMAIN_ID (to watch a test from a ROS 2 shell).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace {

constexpr int kFirstDomain = 100;
constexpr int kLastDomain = 219;

class TestDomain {
 public:
  TestDomain() {
    if (const char* keep = std::getenv("SNAKE_DC_TEST_DOMAIN"); keep && std::string(keep) == "inherit") return;
    for (int d = kFirstDomain; d <= kLastDomain; ++d) {
      const std::string path = "/tmp/snake_dc_test_domain_" + std::to_string(d) + ".lock";
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        ::setenv("ROS_DOMAIN_ID", std::to_string(d).c_str(), 1);
        fd_ = fd;  // held until the process exits
        return;
      }
      ::close(fd);
    }
  }

 private:
  int fd_ = -1;
};

const TestDomain test_domain;

}  // namespace
