#include "teleop_keyboard.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>
#include <tuple>
#include <vector>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::snakectl {

namespace {

using runtime::DdsParticipant;
using runtime::Publisher;
using runtime::QosProfile;

// teleop_twist_keyboard's moveBindings: key -> (x, y, th).
const std::map<char, std::tuple<double, double, double>> kMoves = {
    {'i', {1, 0, 0}},  {'o', {1, 0, -1}},  {'j', {0, 0, 1}},   {'l', {0, 0, -1}}, {'u', {1, 0, 1}}, {',', {-1, 0, 0}},
    {'.', {-1, 0, 1}}, {'m', {-1, 0, -1}}, {'O', {1, -1, 0}},  {'I', {1, 0, 0}},  {'J', {0, 1, 0}}, {'L', {0, -1, 0}},
    {'U', {1, 1, 0}},  {'<', {-1, 0, 0}},  {'>', {-1, -1, 0}}, {'M', {-1, 1, 0}}};
// speedBindings: key -> (speed factor, turn factor).
const std::map<char, std::pair<double, double>> kSpeeds = {{'q', {1.1, 1.1}}, {'z', {0.9, 0.9}}, {'w', {1.1, 1.0}},
                                                           {'x', {0.9, 1.0}}, {'e', {1.0, 1.1}}, {'c', {1.0, 0.9}}};

struct Step {
  double duration, x, y, z;
};

std::vector<Step> read_script(const std::string& path) {
  using Reader = yaml::YamlReader<std::runtime_error>;
  const std::string found = runtime::find_config_file(path);
  const std::string file = found.empty() ? path : found;
  const YAML::Node root = Reader::load(file, "teleop script");
  const Reader r{file};
  if (!root["steps"] || !root["steps"].IsSequence())
    r.fail(root, "steps", "expected a list of {duration, linear_x, linear_y, angular_z}");
  std::vector<Step> steps;
  for (const auto& s : root["steps"]) {
    r.only(s, "steps[]", {"duration", "linear_x", "linear_y", "angular_z"});
    auto get = [&](const char* k, double lo, double hi) {
      return s[k] ? r.number(s[k], std::string("steps[].") + k, lo, hi) : 0.0;
    };
    if (!s["duration"]) r.fail(s, "steps[].duration", "is required (s)");
    steps.push_back(
        {get("duration", 0.0, 3600.0), get("linear_x", -10, 10), get("linear_y", -10, 10), get("angular_z", -10, 10)});
  }
  return steps;
}

/// The terminal in raw mode while alive (keys unbuffered, no echo), restored after.
class RawTerminal {
 public:
  RawTerminal() : active_(isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &saved_) == 0) {
    if (!active_) return;
    termios raw = saved_;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }

 private:
  termios saved_{};
  bool active_;
};

}  // namespace

bool KeyTwist::press(char key) {
  if (key == 3 || key == 4) {  // Ctrl-C, Ctrl-D
    x_ = y_ = th_ = 0;
    return false;
  }
  if (auto m = kMoves.find(key); m != kMoves.end()) {
    std::tie(x_, y_, th_) = m->second;
  } else if (auto s = kSpeeds.find(key); s != kSpeeds.end()) {
    speed_ *= s->second.first;
    turn_ *= s->second.second;
  } else {
    x_ = y_ = th_ = 0;
  }
  return true;
}

int run_teleop(const TeleopOptions& options) {
  std::vector<Step> script;
  try {
    if (!options.script.empty()) script = read_script(options.script);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "snakectl teleop: %s\n", e.what());
    return 1;
  }
  DdsParticipant participant("snakectl_teleop");
  const std::string topic = runtime::resolve_name(options.ns, "teleop", "cmd_vel");
  Publisher<geometry_msgs::msg::TwistPubSubType> publisher(participant, runtime::topic_to_dds(topic),
                                                           QosProfile::reliable_default());
  auto publish = [&](double x, double y, double z) {
    geometry_msgs::msg::Twist t;
    t.linear().x(x);
    t.linear().y(y);
    t.angular().z(z);
    publisher.publish(t);
  };
  const auto period = std::chrono::duration<double>(1.0 / options.rate);
  if (!script.empty()) {
    std::printf("snakectl teleop: %zu steps on %s\n", script.size(), topic.c_str());
    for (const Step& s : script) {
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s.duration);
      while (std::chrono::steady_clock::now() < end) {
        publish(s.x, s.y, s.z);
        std::this_thread::sleep_for(period);
      }
    }
    publish(0, 0, 0);
    return 0;
  }
  std::printf(
      "snakectl teleop on %s: u i o / j k l / m , .  (shift: sidewind), q/z faster/slower, k stop, Ctrl-C quit\n",
      topic.c_str());
  std::fflush(stdout);
  KeyTwist keys(options.speed, options.turn);
  RawTerminal raw;
  bool running = true;
  while (running) {
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    if (poll(&fd, 1, static_cast<int>(1000.0 / options.rate)) > 0) {
      char key = 0;
      const ssize_t n = read(STDIN_FILENO, &key, 1);
      running = n > 0 ? keys.press(key) : false;  // end of input quits
      std::printf("\rspeed %.3g m/s turn %.3g rad/s   linear.x %+.3g linear.y %+.3g angular.z %+.3g   ", keys.speed(),
                  keys.turn(), keys.linear_x(), keys.linear_y(), keys.angular_z());
      std::fflush(stdout);
    }
    publish(keys.linear_x(), keys.linear_y(), keys.angular_z());
  }
  publish(0, 0, 0);
  std::printf("\n");
  return 0;
}

}  // namespace snake_dc::snakectl
