#include "snake_dc/runtime/ros_names.hpp"

#include <cctype>

namespace snake_dc::runtime {

std::string normalize_namespace(std::string_view ns) {
  std::string out(ns);
  while (!out.empty() && out.back() == '/') out.pop_back();
  if (!out.empty() && out.front() != '/') out.insert(out.begin(), '/');
  return out;
}

std::string node_fqn(std::string_view ns, std::string_view node) {
  return normalize_namespace(ns) + "/" + std::string(node);
}

std::string resolve_name(std::string_view ns, std::string_view node, std::string_view name) {
  std::string out;
  if (!name.empty() && name.front() == '/') {
    out = std::string(name);
  } else if (name.size() >= 1 && name.front() == '~') {
    out = node_fqn(ns, node) + std::string(name.substr(1));
  } else {
    out = normalize_namespace(ns) + "/" + std::string(name);
  }
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::string topic_to_dds(std::string_view ros_topic) { return "rt" + std::string(ros_topic); }
std::string service_request_to_dds(std::string_view s) { return "rq" + std::string(s) + "Request"; }
std::string service_reply_to_dds(std::string_view s) { return "rr" + std::string(s) + "Reply"; }

std::string dds_to_topic(std::string_view dds_topic) {
  if (dds_topic.size() > 3 && dds_topic.substr(0, 3) == "rt/") return std::string(dds_topic.substr(2));
  return {};
}

std::string dds_request_to_service(std::string_view dds_topic) {
  constexpr std::string_view kSuffix = "Request";
  if (dds_topic.size() <= 3 + kSuffix.size() || dds_topic.substr(0, 3) != "rq/" ||
      dds_topic.substr(dds_topic.size() - kSuffix.size()) != kSuffix)
    return {};
  return std::string(dds_topic.substr(2, dds_topic.size() - 2 - kSuffix.size()));
}

std::string dds_type_to_ros(std::string_view dds_type) {
  std::string t(dds_type);
  if (const auto pos = t.find("::dds_::"); pos != std::string::npos) t.erase(pos, 6);
  if (!t.empty() && t.back() == '_') t.pop_back();
  for (std::size_t p; (p = t.find("::")) != std::string::npos;) t.replace(p, 2, "/");
  return t;
}

std::string ros_type_to_dds(std::string_view ros_type) {
  std::string t(ros_type);
  const auto last = t.rfind('/');
  if (last == std::string::npos) return t;
  t.insert(last + 1, "dds_/");
  for (std::size_t p; (p = t.find('/')) != std::string::npos;) t.replace(p, 1, "::");
  return t + "_";
}

std::string name_error(std::string_view name) {
  if (name.empty()) return "name is empty";
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '~'))
      return std::string("character '") + c + "' is not allowed (use [A-Za-z0-9_/~])";
  }
  if (name.find("//") != std::string_view::npos) return "contains '//'";
  return {};
}

std::string node_name_error(std::string_view name) {
  if (auto why = name_error(name); !why.empty()) return why;
  if (name.find('/') != std::string_view::npos) return "contains '/'";
  return {};
}

}  // namespace snake_dc::runtime
