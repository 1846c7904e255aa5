#include "snake_dc/security/security_policy.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <list>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

namespace snake_dc::security {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

/// An element and the file it came from (for "file:line" in errors).
struct Located {
  std::string file;
  const XMLElement* element;
};

std::string at(const Located& e) { return e.file + ":" + std::to_string(e.element->GetLineNum()) + ": "; }

/// Parses policy files, keeping every document (included ones too) alive while the policy is read.
class Reader {
 public:
  const XMLElement* load(const std::string& file) {
    auto& doc = *documents_.emplace_back(std::make_unique<XMLDocument>());
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
      const int line = doc.ErrorLineNum();
      throw PolicyError(
          file + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
          (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND ? "no such file" : std::string(doc.ErrorStr())));
    }
    return doc.RootElement();
  }

  /// The child elements of `parent`, each xi:include replaced by what it includes.
  std::vector<Located> children(const Located& parent, int depth = 0) {
    std::vector<Located> out;
    for (const XMLElement* c = parent.element->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) != "xi:include") {
        out.push_back({parent.file, c});
        continue;
      }
      const Located inc{parent.file, c};
      if (depth > 8) throw PolicyError(at(inc) + "xi:include nested more than 8 deep");
      const char* href = c->Attribute("href");
      if (!href) throw PolicyError(at(inc) + "xi:include: expected an href attribute");
      const std::string file = (std::filesystem::path(parent.file).parent_path() / href).string();
      const XMLElement* root = load(file);
      const std::string pointer = c->Attribute("xpointer") ? c->Attribute("xpointer") : "";
      if (pointer.empty()) {
        out.push_back({file, root});
        continue;
      }
      const std::string want = "xpointer(/" + std::string(root->Name()) + "/*)";
      if (pointer != want)
        throw PolicyError(at(inc) + "xi:include xpointer '" + pointer + "': expected '" + want +
                          "' (the children of the included file's root) or none");
      for (auto& l : children({file, root}, depth + 1)) out.push_back(l);
    }
    return out;
  }

 private:
  std::list<std::unique_ptr<XMLDocument>> documents_;
};

std::string attribute(const Located& e, const char* name, const std::string& expected) {
  const char* v = e.element->Attribute(name);
  if (!v || !*v)
    throw PolicyError(at(e) + "<" + e.element->Name() + ">: no attribute " + name + ", expected " + expected);
  return v;
}

std::string name_of(const Located& e) { return e.element->Name(); }

/// SROS2's name resolution: absolute as is, "~/x" under the node, else under the namespace.
std::string resolve(const std::string& name, const std::string& ns, const std::string& node) {
  if (!name.empty() && name.front() == '/') return name;
  const std::string prefix = ns.back() == '/' ? ns : ns + "/";
  if (!name.empty() && name.front() == '~') return prefix + node + name.substr(1);
  return prefix + name;
}

const std::map<std::string, std::pair<std::string, std::vector<std::string>>>& rule_kinds() {
  // list element -> (item element, verbs)
  static const std::map<std::string, std::pair<std::string, std::vector<std::string>>> kinds = {
      {"topics", {"topic", {"publish", "subscribe"}}},
      {"services", {"service", {"reply", "request"}}},
      {"actions", {"action", {"call", "execute"}}}};
  return kinds;
}

PolicyProfile read_profile(Reader& reader, const Located& p) {
  PolicyProfile profile{attribute(p, "ns", "a namespace like /snake"), attribute(p, "node", "a node name"), {}};
  if (profile.ns.front() != '/') throw PolicyError(at(p) + "ns '" + profile.ns + "': expected an absolute namespace");
  for (const auto& list : reader.children(p)) {
    const auto kind = rule_kinds().find(name_of(list));
    if (kind == rule_kinds().end())
      throw PolicyError(at(list) + "<" + name_of(list) + "> in a profile: expected topics, services or actions");
    const auto& [item, verbs] = kind->second;
    std::vector<std::string> names;
    for (const auto& i : reader.children(list)) {
      if (name_of(i) != item)
        throw PolicyError(at(i) + "<" + name_of(i) + "> in <" + kind->first + ">: expected <" + item + ">");
      const char* text = i.element->GetText();
      if (!text || !*text) throw PolicyError(at(i) + "<" + item + ">: expected a name");
      names.push_back(resolve(text, profile.ns, profile.node));
    }
    bool any = false;
    for (const tinyxml2::XMLAttribute* a = list.element->FirstAttribute(); a; a = a->Next()) {
      const std::string verb = a->Name(), value = a->Value();
      if (verb.rfind("xml", 0) == 0) continue;  // xml:base from XInclude processors
      if (std::find(verbs.begin(), verbs.end(), verb) == verbs.end())
        throw PolicyError(at(list) + "<" + kind->first + "> attribute " + verb + ": expected " + verbs[0] + " or " +
                          verbs[1]);
      if (value != "ALLOW" && value != "DENY")
        throw PolicyError(at(list) + "<" + kind->first + "> " + verb + "=\"" + value + "\": expected ALLOW or DENY");
      profile.rules.push_back({kind->first, verb, value == "ALLOW", names});
      any = true;
    }
    if (!any)
      throw PolicyError(at(list) + "<" + kind->first + ">: no " + verbs[0] + " or " + verbs[1] +
                        " attribute, expected one (ALLOW or DENY)");
  }
  return profile;
}

void add(std::set<std::string>& into, const std::string& prefix, const std::string& name, const std::string& suffix) {
  into.insert(prefix + name + suffix);
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void topics_block(std::ostringstream& x, const char* tag, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << tag << ">\n          <topics>\n";
  for (const auto& t : topics) x << "            <topic>" << escape(t) << "</topic>\n";
  x << "          </topics>\n        </" << tag << ">\n";
}

constexpr const char* kDomains = "        <domains><id_range><min>0</min><max>232</max></id_range></domains>\n";

}  // namespace

const PolicyEnclave* Policy::find(const std::string& path) const {
  for (const auto& e : enclaves)
    if (e.path == path) return &e;
  return nullptr;
}

Policy read_policy_file(const std::string& path) {
  Reader reader;
  const Located root{path, reader.load(path)};
  if (name_of(root) != "policy") throw PolicyError(at(root) + "root <" + name_of(root) + ">: expected <policy>");
  attribute(root, "version", "the policy format's version (0.2.0)");
  Policy policy;
  for (const auto& enclaves : reader.children(root)) {
    if (name_of(enclaves) != "enclaves")
      throw PolicyError(at(enclaves) + "<" + name_of(enclaves) + "> in <policy>: expected <enclaves>");
    for (const auto& e : reader.children(enclaves)) {
      if (name_of(e) != "enclave") throw PolicyError(at(e) + "<" + name_of(e) + "> in <enclaves>: expected <enclave>");
      PolicyEnclave enclave{attribute(e, "path", "an absolute enclave name like /snake/controller"), {}};
      if (enclave.path.front() != '/')
        throw PolicyError(at(e) + "path '" + enclave.path + "': expected an absolute enclave name");
      if (policy.find(enclave.path)) throw PolicyError(at(e) + "enclave " + enclave.path + " appears twice");
      for (const auto& profiles : reader.children(e)) {
        if (name_of(profiles) != "profiles")
          throw PolicyError(at(profiles) + "<" + name_of(profiles) + "> in <enclave>: expected <profiles>");
        for (const auto& p : reader.children(profiles)) {
          if (name_of(p) == "metadata") continue;
          if (name_of(p) != "profile")
            throw PolicyError(at(p) + "<" + name_of(p) + "> in <profiles>: expected <profile>");
          enclave.profiles.push_back(read_profile(reader, p));
        }
      }
      policy.enclaves.push_back(std::move(enclave));
    }
  }
  if (policy.enclaves.empty()) throw PolicyError(path + ": no <enclave>, expected at least one");
  return policy;
}

Policy rebase(const Policy& policy, const std::string& from, const std::string& to) {
  auto move = [&](const std::string& name) {
    if (name == from) return to;
    if (name.rfind(from + "/", 0) == 0) return to + name.substr(from.size());
    return name;
  };
  Policy out = policy;
  for (auto& e : out.enclaves) {
    e.path = move(e.path);
    for (auto& p : e.profiles) {
      p.ns = move(p.ns);
      for (auto& r : p.rules)
        for (auto& n : r.names) n = move(n);
    }
  }
  return out;
}

DdsGrant dds_grant(const PolicyEnclave& enclave) {
  std::set<std::string> pub[2], sub[2];  // [0] deny, [1] allow
  for (const auto& profile : enclave.profiles) {
    for (const auto& rule : profile.rules) {
      auto& p = pub[rule.allow];
      auto& s = sub[rule.allow];
      for (const auto& n : rule.names) {
        if (rule.verb == "publish") add(p, "rt", n, "");
        if (rule.verb == "subscribe") add(s, "rt", n, "");
        if (rule.verb == "request") add(p, "rq", n, "Request"), add(s, "rr", n, "Reply");
        if (rule.verb == "reply") add(p, "rr", n, "Reply"), add(s, "rq", n, "Request");
        const bool call = rule.verb == "call", execute = rule.verb == "execute";
        if (!call && !execute) continue;
        for (const char* service : {"/_action/cancel_goal", "/_action/get_result", "/_action/send_goal"}) {
          add(call ? p : s, "rq", n + service, "Request");
          add(call ? s : p, "rr", n + service, "Reply");
        }
        for (const char* topic : {"/_action/feedback", "/_action/status"}) add(call ? s : p, "rt", n + topic, "");
      }
    }
  }
  auto list = [](const std::set<std::string>& s) { return std::vector<std::string>(s.begin(), s.end()); };
  return {list(pub[1]), list(sub[1]), list(pub[0]), list(sub[0])};
}

std::string permissions_xml(const PolicyEnclave& enclave, const Validity& validity) {
  const DdsGrant g = dds_grant(enclave);
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")"
    << escape(enclave.path) << "\">\n      <subject_name>CN=" << escape(enclave.path) << "</subject_name>\n"
    << "      <validity><not_before>" << validity.not_before << "</not_before><not_after>" << validity.not_after
    << "</not_after></validity>\n";
  if (!g.deny_publish.empty() || !g.deny_subscribe.empty()) {
    x << "      <deny_rule>\n" << kDomains;
    topics_block(x, "publish", g.deny_publish);
    topics_block(x, "subscribe", g.deny_subscribe);
    x << "      </deny_rule>\n";
  }
  if (!g.allow_publish.empty() || !g.allow_subscribe.empty()) {
    x << "      <allow_rule>\n" << kDomains;
    topics_block(x, "publish", g.allow_publish);
    topics_block(x, "subscribe", g.allow_subscribe);
    x << "      </allow_rule>\n";
  }
  // rmw's graph topic, which every participant writes and reads (SROS2's allow_ros_discovery_topic).
  x << "      <allow_rule>\n" << kDomains;
  topics_block(x, "publish", {"ros_discovery_info"});
  topics_block(x, "subscribe", {"ros_discovery_info"});
  x << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return x.str();
}

std::string policy_xml(const std::map<std::string, std::vector<ObservedNode>>& graph) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<policy version=\"0.2.0\" "
       "xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <enclaves>\n";
  for (const auto& [path, nodes] : graph) {
    x << "    <enclave path=\"" << escape(path) << "\">\n      <profiles>\n";
    std::map<std::string, ObservedNode> merged;  // one profile per node, in name order
    for (const auto& n : nodes) {
      auto& m = merged.try_emplace(n.fqn, ObservedNode{n.fqn, {}, {}}).first->second;
      m.reader_topics.insert(m.reader_topics.end(), n.reader_topics.begin(), n.reader_topics.end());
      m.writer_topics.insert(m.writer_topics.end(), n.writer_topics.begin(), n.writer_topics.end());
    }
    for (const auto& [fqn, node] : merged) {
      const auto slash = node.fqn.rfind('/');
      const std::string ns = slash == 0 ? "/" : node.fqn.substr(0, slash), name = node.fqn.substr(slash + 1);
      const std::string ns_prefix = ns == "/" ? "/" : ns + "/";
      auto relative = [&](const std::string& n) {
        if (n.rfind(node.fqn + "/", 0) == 0) return "~" + n.substr(node.fqn.size());
        if (n.rfind(ns_prefix, 0) == 0) return n.substr(ns_prefix.size());
        return n;
      };
      // (list, verb) -> names; std::map orders them: services reply/request, topics publish/subscribe.
      std::map<std::pair<std::string, std::string>, std::set<std::string>> rules;
      auto classify = [&](const std::string& t, bool writer) {
        auto ends = [&](const std::string& s) {
          return t.size() > 3 + s.size() && t.compare(t.size() - s.size(), s.size(), s) == 0;
        };
        const std::string head = t.substr(0, 3);
        if (head == "rt/") rules[{"topics", writer ? "publish" : "subscribe"}].insert(relative(t.substr(2)));
        if (head == "rq/" && ends("Request"))
          rules[{"services", writer ? "request" : "reply"}].insert(relative(t.substr(2, t.size() - 9)));
        if (head == "rr/" && ends("Reply"))
          rules[{"services", writer ? "reply" : "request"}].insert(relative(t.substr(2, t.size() - 7)));
      };
      for (const auto& t : node.writer_topics) classify(t, true);
      for (const auto& t : node.reader_topics) classify(t, false);
      x << "        <profile ns=\"" << escape(ns) << "\" node=\"" << escape(name) << "\">\n";
      for (const auto& [key, names] : rules) {
        const std::string item = key.first.substr(0, key.first.size() - 1);
        x << "          <" << key.first << " " << key.second << "=\"ALLOW\">\n";
        for (const auto& n : names) x << "            <" << item << ">" << escape(n) << "</" << item << ">\n";
        x << "          </" << key.first << ">\n";
      }
      x << "        </profile>\n";
    }
    x << "      </profiles>\n    </enclave>\n";
  }
  x << "  </enclaves>\n</policy>\n";
  return x.str();
}

}  // namespace snake_dc::security
