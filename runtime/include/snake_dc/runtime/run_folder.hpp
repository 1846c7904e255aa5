#pragma once
/// What snake_launch and snake_experiment share about their output: a new run folder named by
/// the time it was made, and the plot scripts they run on it once it is written.

#include <filesystem>
#include <string>

namespace snake_dc::runtime {

/// A folder `parent`/<YYYYmmdd-HHMMSS>-`name` (local time), with -1, -2, ... appended until the
/// name is free. Only the name: the caller creates it.
std::filesystem::path stamped_folder(const std::filesystem::path& parent, const std::string& name);

/// The shipped tool script `name` (e.g. "plot_run.py"): the installed share/snake_dc/tools/ one
/// next to the running executable, else the source tree's tools/; "" when neither exists.
std::string find_tool_script(const std::string& name);

/// Runs `python3 SCRIPT FOLDER` (no shell) with its output in `log`. "" on success, else what
/// went wrong: "<name> not found", or "<name> failed (see LOG)".
std::string run_plot_script(const std::string& name, const std::filesystem::path& folder,
                            const std::filesystem::path& log);

}  // namespace snake_dc::runtime
