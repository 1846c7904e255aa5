#include "snake_dc/runtime/command_line.hpp"

#include <iostream>
#include <stdexcept>

#include "snake_dc/runtime/logging.hpp"

namespace snake_dc::runtime {

std::string usage_line(const CLI::App& app) {
  // The subcommand the line got to ("snakectl lifecycle get"), as CLI11's help() delegates.
  const CLI::App* at = &app;
  std::string name = app.get_name();
  for (auto subs = at->get_subcommands(); !subs.empty(); subs = at->get_subcommands()) {
    at = subs.front();
    name += " " + at->get_name();
  }
  std::string usage = CLI::Formatter().make_usage(at, name);
  // CLI11 writes "Usage: name [OPTIONS] ...\n\n"; keep one line, in the ROS 2 tools' case.
  while (!usage.empty() && usage.back() == '\n') usage.pop_back();
  if (usage.rfind("Usage: ", 0) == 0) usage = "usage: " + usage.substr(7);
  return usage;
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n"
              << usage_line(app) << "\nRun with --help for more information.\n";
    return kUsageExitCode;
  }
  return std::nullopt;
}

void add_ros_arguments(CLI::App& app, RosArguments& out) {
  app.add_flag("--ros-args", out.ros_args, "Accepted for ROS 2 habits: the node options below work with or without it");
  app.add_option("--params-file,--params", out.param_files,
                 "ROS 2 parameter file (repeatable; later files override earlier ones)")
      ->allow_extra_args(false)
      ->check(CLI::ExistingFile);
  app.add_option("-p,--param", out.overrides, "Parameter override key:=value (repeatable, applied last)")
      ->allow_extra_args(false);
  app.add_option("-r,--remap", out.remaps, "ROS 2 remap: __ns:=/namespace or __node:=name")->allow_extra_args(false);
  app.add_option("--log-level", out.log_level, "Lowest level logged")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
}

void apply_remaps(const std::vector<std::string>& remaps, std::string& ns, std::string& name) {
  for (const auto& r : remaps) {
    const auto sep = r.find(":=");
    const std::string from = sep == std::string::npos ? "" : r.substr(0, sep);
    const std::string to = sep == std::string::npos ? "" : r.substr(sep + 2);
    if (from == "__ns" && !to.empty()) {
      ns = to;
    } else if ((from == "__node" || from == "__name") && !to.empty()) {
      name = to;
    } else {
      throw std::invalid_argument("remap '" + r +
                                  "': expected __ns:=/namespace or __node:=name "
                                  "(topic remapping is not supported)");
    }
  }
}

}  // namespace snake_dc::runtime
