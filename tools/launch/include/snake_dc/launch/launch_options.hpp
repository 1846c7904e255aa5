#pragma once
/// snake_launch's command line: the options, and the launch file they turn into (found, read,
/// with the command line's overrides applied).

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "snake_dc/launch/launch_spec.hpp"

namespace snake_dc::launch {

/// What the command line asks for (defaults: as the launch file says).
struct LaunchOptions {
  std::string launch_file;
  double duration = -1.0;  ///< seconds of sim time, 0 until stopped; < 0: the file's
  bool single_process = false, no_plots = false, no_bag = false, no_video = false;
  bool video_3d = false;   ///< run.mp4 drawn by the live page's 3D scene (tools/video/render_run_3d.mjs)
  std::string output, ns;  ///< "" : the file's
  std::vector<std::string> node_overrides;  ///< NODE:key:=value
  std::vector<std::string> record_topics;   ///< for run.mcap; empty: every topic
  int viewer_port = -1;                     ///< > 0: run the Foxglove bridge on it
};

/// A -p that is not NODE:key:=value (a usage error: exit code 2).
struct LaunchUsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Adds snake_launch's options and its positional launch file to `app`, writing into `out`.
void add_launch_options(CLI::App& app, LaunchOptions& out);

/// The launch file `options` name, found (a path, or one under config/) and read.
struct ResolvedLaunch {
  std::string file;  ///< the path found
  LaunchSpec spec;   ///< with the command line applied
};

/// Finds and reads the launch file and applies the command line (a --viewer adds the bridge
/// first, so it is activated last). Throws LaunchUsageError for a malformed -p and
/// LaunchSpecError for a file not found, unreadable, or a -p naming a node it does not have.
ResolvedLaunch resolve_launch(const LaunchOptions& options);

}  // namespace snake_dc::launch
