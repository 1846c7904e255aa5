// Each component's header follows the template (Topics, Parameters, Lifecycle, Threads), names
// every parameter the component declares (its --print-parameters), and every default it states is
// the table's, so the header cannot drift from the code.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "../helpers/test_support.hpp"

using snake_dc::test::built;
using snake_dc::test::run_command;
using snake_dc::test::source;

namespace {

/// The leading comment block of a header.
std::string header_comment(const std::string& path) {
  std::ifstream in(path);
  std::string line, text;
  while (std::getline(in, line)) {
    if (line.rfind("#pragma", 0) == 0) continue;
    if (line.rfind("///", 0) != 0) break;
    text += line.substr(3) + "\n";
  }
  return text;
}

bool names(const std::string& comment, const std::string& parameter) {
  if (std::regex_search(comment, std::regex("\\b" + std::regex_replace(parameter, std::regex("\\."), "\\.") + "\\b")))
    return true;
  // "lateral.* and dorsal.*: amplitude, ..." covers lateral.amplitude.
  const auto dot = parameter.find('.');
  if (dot == std::string::npos) return false;
  return comment.find(parameter.substr(0, dot) + ".*") != std::string::npos &&
         std::regex_search(comment, std::regex("\\b" + parameter.substr(dot + 1) + "\\b"));
}

/// The default a header states for `parameter` ("name (unit, default..." or "name (default)"):
/// the first item in its parentheses, before any ':' or ';', that is a number, a bool or a quoted
/// string; "" when the header states none.
std::string stated_default(const std::string& comment, const std::string& parameter) {
  const std::regex at("\\b" + std::regex_replace(parameter, std::regex("\\."), "\\.") + " \\(([^):;]*)");
  std::smatch m;
  if (!std::regex_search(comment, m, at)) return "";
  std::stringstream items(m[1].str());
  static const std::regex value(R"(\s*("[^"]*"|true|false|[-+]?[0-9.]+(e[-+]?[0-9]+)?)\s*)");
  for (std::string item; std::getline(items, item, ',');) {
    if (item.find('|') != std::string::npos) return "";  // a list of choices, not a default
    std::smatch v;
    if (std::regex_match(item, v, value)) return v[1].str();
  }
  return "";
}

/// Whether a header's stated default is the declared one (numbers to 4 significant digits).
bool same_default(std::string stated, const std::string& declared) {
  if (stated.size() >= 2 && stated.front() == '"') return stated.substr(1, stated.size() - 2) == declared;
  if (stated == "true" || stated == "false") return stated == declared;
  try {
    const double a = std::stod(stated), b = std::stod(declared);
    return std::abs(a - b) <= 1e-4 * std::max(std::abs(a), std::abs(b));
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

TEST(ComponentHeaders, FollowTheTemplateAndNameEveryDeclaredParameter) {
  const std::vector<std::pair<std::string, std::string>> components = {
      {"snake_controller", "components/controller/component/include/snake_dc/controller/controller_component.hpp"},
      {"snake_hal", "hal/component/include/snake_dc/hal/hal_component.hpp"},
      {"snake_sim", "sim/component/include/snake_dc/sim/simulator_component.hpp"},
      {"snake_foxglove_bridge",
       "components/foxglove_bridge/include/snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"},
  };
  for (const auto& [exe, header] : components) {
    const std::string comment = header_comment(source(header));
    for (const char* section : {"Topics", "Parameters:", "Lifecycle", "Threads:"})
      EXPECT_NE(comment.find(section), std::string::npos) << header << " has no '" << section << "' section";
    std::string out;
    ASSERT_EQ(run_command({built(exe), "--print-parameters"}, out), 0) << out;
    std::istringstream lines(out);
    int declared = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] == ' ') continue;  // descriptions are indented
      const std::string parameter = line.substr(0, line.find(' '));
      ++declared;
      EXPECT_TRUE(names(comment, parameter)) << header << " does not name parameter '" << parameter << "'";
      // "name (type) = value  range [...]": a default the header states must be this one.
      const auto eq = line.find(" = ");
      const std::string value = eq == std::string::npos ? "" : line.substr(eq + 3, line.find("  ", eq + 3) - eq - 3);
      const std::string stated = stated_default(comment, parameter);
      if (!stated.empty()) {
        EXPECT_TRUE(same_default(stated, value))
            << header << " says parameter '" << parameter << "' defaults to " << stated << ", the table to " << value;
      }
    }
    EXPECT_GT(declared, 5) << exe;
  }
}
