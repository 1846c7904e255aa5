// The writer's side of the min-period filter test, in a process of its own (Fast DDS filters on
// the writer only between processes; in one process it delivers intra-process and the reader
// filters): waits for two readers of TOPIC, publishes rosgraph_msgs/Clock at about 1 kHz for
// 1.05 s, waits until both (reliable) readers acknowledged them, then prints "sent N refused M" (M:
// samples its writer held back from filtered readers).
//   min_period_publisher TOPIC
#include <chrono>
#include <cstdio>
#include <thread>

#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/runtime/publisher.hpp"

using namespace snake_dc::runtime;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: min_period_publisher TOPIC\n");
    return 2;
  }
  DdsParticipant participant("min_period_publisher");
  // Keep-last deeper than the run (about 1000 samples): with ROS's 10, a sample not yet
  // acknowledged when ten more followed was overwritten, and the test's reliable reader missed it.
  Publisher<rosgraph_msgs::msg::ClockPubSubType> publisher(participant, argv[1], QosProfile{true, false, 2000});
  for (const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30); publisher.matched() < 2;) {
    if (std::chrono::steady_clock::now() > end) return 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  rosgraph_msgs::msg::Clock c;
  int sent = 0;
  for (const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1050);
       std::chrono::steady_clock::now() < end; ++sent) {
    c.clock().nanosec(static_cast<std::uint32_t>(sent));
    publisher.publish(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // The readers' last samples are resent until they acknowledge them: a process that ended
  // at a fixed 0.5 s lost the last one on a loaded machine (876 of 877, beside the demo).
  if (!publisher.wait_for_acknowledgments(std::chrono::seconds(30))) {
    std::fprintf(stderr, "the readers did not acknowledge every sample in 30 s\n");
    return 1;
  }
  std::printf("sent %d refused %llu\n", sent, static_cast<unsigned long long>(participant.min_period_refused()));
  return 0;
}
