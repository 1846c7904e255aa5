#include "snake_dc/runtime/run_folder.hpp"

#include <ctime>
#include <system_error>

#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::runtime {

namespace fs = std::filesystem;

fs::path stamped_folder(const fs::path& parent, const std::string& name) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  fs::path dir = parent / (std::string(stamp) + "-" + name);
  for (int k = 1; fs::exists(dir); ++k) dir = parent / (std::string(stamp) + "-" + name + "-" + std::to_string(k));
  return dir;
}

std::string find_tool_script(const std::string& name) {
  std::error_code ec;
  // Not find_config_file("../tools/NAME"): a relative path is tried from the working directory first.
  const std::string config = installed_config_dir();  // <prefix>/share/snake_dc/config
  if (!config.empty()) {
    const fs::path installed = fs::path(config).parent_path() / "tools" / name;
    if (fs::exists(installed, ec)) return installed.string();
  }
  const fs::path source = fs::path(SNAKE_DC_SOURCE_CONFIG_DIR).parent_path() / "tools" / name;
  return fs::exists(source, ec) ? source.string() : std::string();
}

std::string run_plot_script(const std::string& name, const fs::path& folder, const fs::path& log) {
  const std::string script = find_tool_script(name);
  if (script.empty()) return name + " not found";
  const pid_t pid = spawn_process({"/usr/bin/python3", script, folder.string()}, log.string());
  if (pid < 0 || wait_process(pid) != 0) return name + " failed (see " + log.string() + ")";
  return {};
}

}  // namespace snake_dc::runtime
