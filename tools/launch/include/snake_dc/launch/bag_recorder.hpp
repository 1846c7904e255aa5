#pragma once
/// Records a run's topics into run.mcap as rosbag2's MCAP storage writes them (bag/mcap_writer.hpp):
/// every topic a writer is discovered on (or the ones asked for), subscribed with that writer's
/// reliability and durability (as `ros2 bag record` adapts), one channel per topic with its
/// `ros2msg` schema (the definition generated from the IDL) and `offered_qos_profiles`, each sample
/// stored as received (CDR), log and publish time = the latest /clock (sim time). Topics of types
/// without a definition here are left out and named in unrecorded(). Service topics and
/// ros_discovery_info are not recorded (rosbag2 does not either).
/// Threads: discovery and samples arrive on Fast DDS threads, which only queue them; the
/// recorder's own thread makes the subscriptions (a reader made inside a discovery callback can
/// deadlock Fast DDS) and writes the samples (compressing a chunk on a listener thread stalled
/// delivery long enough for best-effort samples to be lost: 4 % of the joint states once).

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::bag {
class McapWriter;
}

namespace snake_dc::launch {

class BagRecorder {
 public:
  /// Records into `path` the ROS topics in `topics` (all when empty), on a participant named
  /// `participant_name` (its DDS Security enclave unless ROS_SECURITY_ENCLAVE_OVERRIDE).
  BagRecorder(const std::string& path, std::vector<std::string> topics,
              const std::string& participant_name = "/snake_bag_recorder");
  ~BagRecorder();
  BagRecorder(const BagRecorder&) = delete;
  BagRecorder& operator=(const BagRecorder&) = delete;

  /// True once every topic of `topics` is subscribed (waits at most `timeout_s`).
  bool wait_for(const std::vector<std::string>& topics, double timeout_s);
  /// Stops recording and finishes the file (summary, indexes). Idempotent.
  void finish();
  /// Messages recorded per ROS topic, and each topic's ROS type.
  std::map<std::string, std::uint64_t> counts() const;
  std::map<std::string, std::string> types() const;
  /// Topics seen but not recorded, with why.
  std::map<std::string, std::string> unrecorded() const;

 private:
  class Discovery;
  struct Channel;
  void run();
  void subscribe(const std::string& dds_topic, const std::string& dds_type, bool reliable, bool transient_local);

  std::unique_ptr<Discovery> discovery_;
  std::unique_ptr<runtime::DdsParticipant> participant_;
  std::set<std::string> wanted_;  // ROS names; empty: all
  mutable std::mutex mutex_;      // writer_, channels_, unrecorded_, clock_ns_
  std::condition_variable cv_;
  std::deque<std::tuple<std::string, std::string, bool, bool>> pending_;  // discovered writers
  struct Sample {
    Channel* channel;
    std::uint64_t time;
    std::vector<std::uint8_t> cdr;
  };
  std::deque<Sample> samples_;  // received, not yet written
  std::unique_ptr<bag::McapWriter> writer_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;  // by DDS topic
  std::map<std::string, std::string> unrecorded_;
  std::atomic<std::int64_t> clock_ns_{0};
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace snake_dc::launch
