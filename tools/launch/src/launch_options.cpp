#include "snake_dc/launch/launch_options.hpp"

#include <map>

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::launch {

void add_launch_options(CLI::App& app, LaunchOptions& o) {
  app.add_option("launch_file", o.launch_file, "Launch file (a path, or one under config/: launch/peg_array_demo.yaml)")
      ->required();
  app.add_option("--duration", o.duration, "Seconds of sim time (0: until Ctrl-C); overrides the file's")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--single-process", o.single_process, "Run the components as threads of this process");
  app.add_option("--output", o.output, "Folder for the run folder (default: the file's output_dir)");
  app.add_flag("--no-plots", o.no_plots, "Skip plot_run.py");
  app.add_option("--namespace", o.ns, "Namespace of every node (default: the file's)");
  app.add_option("--record", o.record_topics, "Topics to record into run.mcap (default: every topic)")
      ->allow_extra_args(false);
  app.add_flag("--no-bag", o.no_bag, "Do not write run.mcap");
  app.add_flag("--no-video", o.no_video, "Do not render run.mp4");
  app.add_flag("--video-3d", o.video_3d,
               "Render run.mp4 from run.mcap with the live page's 3D scene in headless Chromium instead of the top "
               "view (slower: docs/performance.md)")
      ->excludes("--no-video")
      ->excludes("--no-bag");
  app.add_option("--viewer", o.viewer_port,
                 "Also run the Foxglove bridge on this port (8765 is foxglove_bridge's): Foxglove at "
                 "ws://127.0.0.1:PORT, the live page at http://127.0.0.1:PORT/")
      ->check(CLI::Range(1, 65535))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // ./run demo gives one, a user may give another
  app.add_option("-p,--param", o.node_overrides, "Parameter override NODE:key:=value (repeatable)")
      ->allow_extra_args(false);
}

ResolvedLaunch resolve_launch(const LaunchOptions& o) {
  std::map<std::string, std::vector<std::string>> overrides;
  for (const auto& v : o.node_overrides) {
    const auto split = split_node_override(v);
    if (!split) throw LaunchUsageError("-p: expected NODE:key:=value, got '" + v + "'");
    overrides[split->first].push_back(split->second);
  }
  ResolvedLaunch r;
  r.file = runtime::find_config_file(o.launch_file);
  if (r.file.empty()) throw LaunchSpecError("launch file '" + o.launch_file + "' not found");
  LaunchSpec& spec = r.spec;
  spec = load_launch_spec(r.file);
  if (o.duration >= 0) spec.duration = o.duration;
  if (o.single_process) spec.single_process = true;
  if (o.no_plots) spec.plots = false;
  if (!o.output.empty()) spec.output_dir = o.output;
  if (!o.ns.empty()) spec.ns = o.ns;
  if (o.viewer_port > 0 && !spec.node_named("foxglove_bridge"))  // first: activated last, when the rest runs
    spec.nodes.insert(spec.nodes.begin(),
                      {"foxglove_bridge", "snake_foxglove_bridge", {}, {}, 0, false, 0.0, kObserverNice});
  if (o.viewer_port > 0) overrides["foxglove_bridge"].push_back("port:=" + std::to_string(o.viewer_port));
  for (const auto& [node, list] : overrides)
    if (!spec.node_named(node)) throw LaunchSpecError("-p: no node '" + node + "' in " + r.file);
  for (auto& n : spec.nodes) n.overrides = overrides[n.name];
  return r;
}

}  // namespace snake_dc::launch
