#include "snake_dc/runtime/config_files.hpp"

#include <filesystem>
#include <system_error>

namespace snake_dc::runtime {

namespace fs = std::filesystem;

namespace {
std::string& embedded_executable_dir() {  // set_executable_dir()'s: one per process
  static std::string dir;
  return dir;
}
}  // namespace

void set_executable_dir(const std::string& dir) { embedded_executable_dir() = dir; }

std::string executable_dir() {
  if (!embedded_executable_dir().empty()) return embedded_executable_dir();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().string();
}

std::string installed_config_dir() {
  const std::string bin = executable_dir();
  if (bin.empty()) return {};
  return (fs::path(bin).parent_path() / "share" / "snake_dc" / "config").string();
}

namespace {
/// `path` under the installed or the source tree's config directory, or "".
std::string find_in_config_dirs(const fs::path& p) {
  std::error_code ec;
  for (const fs::path& base : {fs::path(installed_config_dir()), fs::path(SNAKE_DC_SOURCE_CONFIG_DIR)}) {
    // Accept both "worlds/x.yaml" and "config/worlds/x.yaml".
    for (const fs::path& candidate : {base / p, base.parent_path() / p}) {
      if (fs::exists(candidate, ec)) return candidate.string();
    }
  }
  return {};
}
}  // namespace

std::string find_config_file(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return {};
  if (fs::exists(path, ec)) return path;
  const fs::path p(path);
  if (p.is_absolute()) return {};
  return find_in_config_dirs(p);
}

std::string find_shipped_config_file(const std::string& path) {
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || path.find("..") != std::string::npos) return {};
  return find_in_config_dirs(p);
}

}  // namespace snake_dc::runtime
