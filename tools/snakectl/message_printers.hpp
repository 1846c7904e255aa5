#pragma once
// YAML-like printing of the project's message types, as `ros2 topic echo` shows them.

#include <ostream>
#include <string>
#include <vector>

#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "lifecycle_msgs/msg/TransitionEvent.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "sensor_msgs/msg/JointState.h"
#include "snake_msgs/action/Traverse.h"
#include "snake_msgs/msg/BodyState.h"
#include "snake_msgs/msg/ControllerState.h"
#include "snake_msgs/msg/GaitCommand.h"
#include "snake_msgs/msg/JointCommand.h"
#include "snake_msgs/msg/ModuleCommandArray.h"
#include "snake_msgs/msg/ModuleFeedbackArray.h"

namespace snake_dc::tools {

/// Writes "key: value" lines with indentation.
class YamlWriter {
 public:
  explicit YamlWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void scalar(const std::string& key, const T& value) {
    pad();
    out_ << key << ": " << value << "\n";
  }
  void text(const std::string& key, const std::string& value) {
    pad();
    out_ << key << ": " << (value.empty() ? "''" : value) << "\n";
  }
  void flag(const std::string& key, bool value) { scalar(key, value ? "true" : "false"); }
  template <class T>
  void list(const std::string& key, const std::vector<T>& values) {
    pad();
    if (values.empty()) {
      out_ << key << ": []\n";
      return;
    }
    out_ << key << ":\n";
    for (const auto& v : values) {
      pad();
      out_ << "- " << v << "\n";
    }
  }
  void open(const std::string& key) {
    pad();
    out_ << key << ":\n";
    indent_ += 2;
  }
  void close() { indent_ -= 2; }
  /// Starts one element of a list of maps ("- " before its first key).
  void item() {
    pad();
    out_ << "-\n";
  }

 private:
  void pad() { out_ << std::string(static_cast<std::size_t>(indent_), ' '); }
  std::ostream& out_;
  int indent_ = 0;
};

void print(YamlWriter& w, const builtin_interfaces::msg::Time& m);
void print(YamlWriter& w, const std_msgs::msg::Header& m);
void print(YamlWriter& w, const sensor_msgs::msg::JointState& m);
void print(YamlWriter& w, const rosgraph_msgs::msg::Clock& m);
void print(YamlWriter& w, const lifecycle_msgs::msg::TransitionEvent& m);
void print(YamlWriter& w, const snake_msgs::msg::GaitCommand& m);
void print(YamlWriter& w, const snake_msgs::msg::JointCommand& m);
void print(YamlWriter& w, const snake_msgs::msg::ControllerState& m);
void print(YamlWriter& w, const snake_msgs::msg::ModuleFeedbackArray& m);
void print(YamlWriter& w, const snake_msgs::msg::ModuleCommandArray& m);
void print(YamlWriter& w, const snake_msgs::msg::BodyState& m);
void print(YamlWriter& w, const diagnostic_msgs::msg::DiagnosticArray& m);
void print(YamlWriter& w, const snake_msgs::action::Traverse_Goal& m);
void print(YamlWriter& w, const snake_msgs::action::Traverse_Feedback& m);
void print(YamlWriter& w, const snake_msgs::action::Traverse_Result& m);

}  // namespace snake_dc::tools
