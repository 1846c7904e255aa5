#pragma once
// `snakectl bag play FILE.mcap [--rate R] [--topics T...] [--clock]`: republishes a recording over
// DDS as `ros2 bag play` does: each channel on its topic with its type (the schema's name) and
// the QoS its offered_qos_profiles name (reliability, durability), samples as recorded (CDR),
// paced by log time / rate; with --clock, /clock at each new log time (the recorded /clock is
// then not replayed: one clock).

#include <string>
#include <vector>

namespace snake_dc::snakectl {

struct PlayOptions {
  double rate = 1.0;                ///< playback speed (2: twice as fast)
  std::vector<std::string> topics;  ///< only these (empty: all)
  bool clock = false;               ///< publish /clock from the log times
  double delay_s = 1.0;             ///< wait before the first message (subscribers discover the topics)
};

/// Plays `path`; prints what it plays; returns the exit code (1 naming the file when unreadable).
int play_bag(const std::string& path, const PlayOptions& options);

}  // namespace snake_dc::snakectl
