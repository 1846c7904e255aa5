#pragma once
/// Foxglove bridge component: the running system live in Foxglove (the app, or its open-source
/// fork Lichtblick: "Open connection" -> Foxglove WebSocket -> ws://127.0.0.1:8765) and in the
/// page it serves at http://127.0.0.1:8765/, as foxglove_bridge does for a ROS 2 system.
/// Protocol: foxglove_protocol.hpp (foxglove.websocket.v1); capabilities time, clientPublish,
/// parameters. HTTP beside it (for the page): GET / the page's files; GET
/// /api/parameters/<node fqn> the node's parameter descriptors (JSON: types, choices, ranges);
/// GET /api/config/<file>.yaml a shipped config file (the gait library the controller names).
///
/// Topics:
///   subscribes  every topic a writer is discovered on whose type has a ros2msg definition (the
///               topics run.mcap records), each only while a client is subscribed to it, with the
///               writer's reliability and durability; /clock always (the time capability)
///   publishes   for clients, when client_publish: cmd_vel (geometry_msgs/Twist), gait
///               (snake_msgs/GaitCommand), goal_pose (geometry_msgs/PoseStamped), joy
///               (sensor_msgs/Joy) in the node's namespace; every
///               client message is decoded before it is published (undecodable ones are refused
///               and counted); /diagnostics (clients, channels, dropped frames, refused messages)
/// Parameters: address (127.0.0.1), port (8765; 0 any), www_dir (the page; "" installed),
///   client_queue (frames per client before its oldest message goes), time_rate (Hz), max_rate
///   (messages per channel per second, Hz, held back by the writers through a min-period content
///   filter; 0 all), client_publish (bool); use_sim_time (every node)
/// Lifecycle:
///   configure   discovery starts (channels are collected), the page's folder is checked.
///   activate    listens on address:port (FAILURE naming why, e.g. the port in use) and serves
///               clients: server info, advertise, subscriptions, client publishing, parameters.
///   deactivate  closes every client and stops listening.
///   cleanup     drops the DDS endpoints.
/// Threads: the server's io thread (all sockets; frames are queued per client, a slow client
/// loses its oldest messages and never blocks a DDS thread), Fast DDS listener threads (samples
/// are framed and queued there), the parameter worker (parameter service calls), the lifecycle
/// worker.

#include <memory>

#include "snake_dc/runtime/lifecycle_node.hpp"

namespace snake_dc::foxglove {

/// The page's folder: `www_dir` when given, else the installed one (share/snake_dc/www), else the
/// build tree's. Also where the 3D run video's render.html is.
std::string page_dir(const std::string& www_dir = "");

class FoxgloveBridgeComponent : public runtime::LifecycleNode {
 public:
  explicit FoxgloveBridgeComponent(Options options);
  ~FoxgloveBridgeComponent() override;

  /// The port listened on while active (0 otherwise).
  std::uint16_t port() const;

 protected:
  runtime::CallbackReturn on_configure(const runtime::Parameters& p) override;
  runtime::CallbackReturn on_activate() override;
  runtime::CallbackReturn on_deactivate() override;
  void release() override;
  void report_diagnostics(runtime::DiagnosticReport& report) const override;

 private:
  class Bridge;
  std::unique_ptr<Bridge> bridge_;
};

}  // namespace snake_dc::foxglove
