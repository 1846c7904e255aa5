#pragma once
/// Finding the project's shipped files (worlds, robot model, parameter files) from any working
/// directory: a path that exists is used as given; a relative one is then looked up in
/// <exe>/../share/snake_dc/config (installed) and in the source tree's config/ (build tree).

#include <string>

namespace snake_dc::runtime {

/// The path to use for `path`, or "" when it exists nowhere (see the file comment).
std::string find_config_file(const std::string& path);

/// The shipped config file `path` names (relative, without ".."), looked up only in the config
/// directories, never as given: what may be served to others (the live page); "" otherwise.
std::string find_shipped_config_file(const std::string& path);

/// The installed config directory next to the running executable (may not exist).
std::string installed_config_dir();

/// The directory of the running executable ("" if /proc/self/exe cannot be read), or the one
/// set_executable_dir() gave.
std::string executable_dir();
/// For code embedded in another program (the Python module inside python3): the directory that
/// holds snake_dc's executables (<prefix>/bin), so config files and sibling programs are found
/// as from one of them.
void set_executable_dir(const std::string& dir);

}  // namespace snake_dc::runtime
