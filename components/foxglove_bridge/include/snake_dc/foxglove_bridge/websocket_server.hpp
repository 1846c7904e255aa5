#pragma once
/// A WebSocket server for one subprotocol (Boost.Beast), with plain HTTP GET of static files on
/// the same port. One io_context thread does all network work; sends from any thread are posted
/// to it. Each client has a bounded queue: when it is full the client's oldest droppable frame
/// goes (a slow client loses old messages, the sender never waits). No DDS, no JSON.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

namespace snake_dc::foxglove {

/// An answer to GET /api/... (HTTP status, content type, body).
struct ApiReply {
  int status = 404;
  std::string type = "text/plain";
  std::string body = "not found\n";
};

class WebSocketServer {
 public:
  using ClientId = std::uint64_t;
  /// Called on the server's thread; they must not block.
  struct Handlers {
    std::function<void(ClientId)> on_open;
    std::function<void(ClientId, const std::string&)> on_text, on_binary;
    std::function<void(ClientId)> on_close;
  };
  struct Options {
    std::string address = "127.0.0.1";
    std::uint16_t port = 8765;       ///< 0: any free port (see port())
    std::string subprotocol;         ///< a client must offer it (Sec-WebSocket-Protocol)
    std::string http_root;           ///< GET /x serves http_root/x ("/" -> index.html); "" = no files
    std::size_t queue_limit = 1024;  ///< frames queued per client before the oldest droppable goes
    /// GET /api/...: answered by this (the target with its query), on the server's thread, so it
    /// must be quick (a local file, a loopback service call with a short timeout); unset: 404.
    std::function<ApiReply(const std::string& target)> api;
  };

  /// Listens (throws std::runtime_error "cannot listen on ADDRESS:PORT: why") and serves.
  WebSocketServer(Options options, Handlers handlers);
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  /// The port listened on.
  std::uint16_t port() const { return port_; }
  /// Queues a frame for `client` (ignored once it has gone). Thread safe.
  void send(ClientId client, std::string frame, bool binary, bool droppable = false);
  /// Closes a client's connection (a protocol violation). Thread safe.
  void disconnect(ClientId client);
  /// Frames dropped for slow clients since the start.
  std::uint64_t dropped() const { return dropped_.load(); }
  std::size_t client_count() const { return clients_.load(); }

 private:
  class Session;
  void accept();

  Options options_;
  Handlers handlers_;
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::map<ClientId, std::shared_ptr<Session>> sessions_;  // io thread only
  ClientId next_id_ = 1;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::size_t> clients_{0};
  std::thread thread_;
};

}  // namespace snake_dc::foxglove
