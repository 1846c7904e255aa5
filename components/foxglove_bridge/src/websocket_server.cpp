#include "snake_dc/foxglove_bridge/websocket_server.hpp"

#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace snake_dc::foxglove {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

std::string content_type(const std::filesystem::path& p) {
  static const std::map<std::string, std::string> types = {{".html", "text/html; charset=utf-8"},
                                                           {".js", "text/javascript"},
                                                           {".mjs", "text/javascript"},
                                                           {".css", "text/css"},
                                                           {".json", "application/json"},
                                                           {".png", "image/png"},
                                                           {".svg", "image/svg+xml"},
                                                           {".map", "application/json"}};
  const auto it = types.find(p.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

/// Whether `offered` (a Sec-WebSocket-Protocol header: "a, b") names `wanted`.
bool offers(const std::string& offered, const std::string& wanted) {
  std::stringstream list(offered);
  for (std::string item; std::getline(list, item, ',');) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    if (b != std::string::npos && item.substr(b, e - b + 1) == wanted) return true;
  }
  return false;
}

}  // namespace

class WebSocketServer::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(WebSocketServer& server, tcp::socket socket, ClientId id)
      : server_(server), http_(std::move(socket)), id_(id) {}

  void start() { read_request(); }

  /// On the io thread.
  void send(std::string data, bool binary, bool droppable) {
    if (!ws_ || closed_) return;
    queue_.push_back({std::move(data), binary, droppable});
    if (queue_.size() > server_.options_.queue_limit) {
      // The oldest droppable frame goes (the one being written is not in the queue).
      for (auto it = queue_.begin(); it != queue_.end(); ++it)
        if (it->droppable) {
          queue_.erase(it);
          ++server_.dropped_;
          break;
        }
    }
    if (!writing_) write_next();
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    beast::error_code ignored;
    if (ws_)
      beast::get_lowest_layer(*ws_).socket().close(ignored);
    else
      http_.socket().close(ignored);
  }

 private:
  struct Frame {
    std::string data;
    bool binary = false, droppable = false;
  };

  void read_request() {
    http_.expires_after(std::chrono::seconds(30));
    http::async_read(http_, buffer_, request_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) self->on_request();
    });
  }

  void on_request() {
    if (websocket::is_upgrade(request_)) return upgrade();
    serve_file();
  }

  void upgrade() {
    const std::string offered(request_[http::field::sec_websocket_protocol]);
    const std::string& wanted = server_.options_.subprotocol;
    if (!offers(offered, wanted))
      return respond(http::status::bad_request, "text/plain",
                     "expected the WebSocket subprotocol " + wanted + ", offered '" + offered + "'\n");
    http_.expires_never();
    ws_.emplace(std::move(http_));
    ws_->set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_->set_option(websocket::stream_base::decorator([wanted](websocket::response_type& r) {
      r.set(http::field::sec_websocket_protocol, wanted);
      r.set(http::field::server, "snake_dc foxglove_bridge");
    }));
    ws_->async_accept(request_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      ++self->server_.clients_;
      self->open_ = true;
      if (self->server_.handlers_.on_open) self->server_.handlers_.on_open(self->id_);
      self->read_frame();
    });
  }

  void read_frame() {
    ws_->async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->gone();
      std::string data = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      const auto& h = self->server_.handlers_;
      if (self->ws_->got_binary()) {
        if (h.on_binary) h.on_binary(self->id_, data);
      } else if (h.on_text) {
        h.on_text(self->id_, data);
      }
      if (!self->closed_) self->read_frame();
    });
  }

  void write_next() {
    if (queue_.empty() || closed_) {
      writing_ = false;
      return;
    }
    writing_ = true;
    // Out of the queue while it is written: dropping from the queue moves its elements.
    current_ = std::move(queue_.front());
    queue_.pop_front();
    ws_->binary(current_.binary);
    ws_->async_write(net::buffer(current_.data), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->gone();
      self->write_next();
    });
  }

  /// The connection ended (either side): tell the server once.
  void gone() {
    close();
    if (open_) {
      open_ = false;
      --server_.clients_;
      if (server_.handlers_.on_close) server_.handlers_.on_close(id_);
    }
    server_.sessions_.erase(id_);
  }

  void serve_file() {
    const std::string target(request_.target());
    if (target.rfind("/api/", 0) == 0 && request_.method() == http::verb::get && server_.options_.api) {
      ApiReply r = server_.options_.api(target);
      return respond(static_cast<http::status>(r.status), r.type, std::move(r.body));
    }
    std::filesystem::path rel = target.substr(0, target.find('?'));
    if (rel == "/" || rel.empty()) rel = "/index.html";
    const std::string root = server_.options_.http_root;
    const bool escapes = rel.string().find("..") != std::string::npos;
    if (request_.method() != http::verb::get || root.empty() || escapes)
      return respond(http::status::not_found, "text/plain", "not found\n");
    const std::filesystem::path file = std::filesystem::path(root) / rel.relative_path();
    std::ifstream in(file, std::ios::binary);
    if (!in) return respond(http::status::not_found, "text/plain", "not found: " + rel.string() + "\n");
    respond(http::status::ok, content_type(file),
            std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  }

  void respond(http::status status, const std::string& type, std::string body) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::server, "snake_dc foxglove_bridge");
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(false);
    response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(http_, *response, [self = shared_from_this(), response](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->http_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      self->server_.sessions_.erase(self->id_);
    });
  }

  WebSocketServer& server_;
  beast::tcp_stream http_;
  std::optional<websocket::stream<beast::tcp_stream>> ws_;
  beast::flat_buffer buffer_, in_;
  http::request<http::string_body> request_;
  ClientId id_;
  std::deque<Frame> queue_;  // waiting to be written
  Frame current_;            // being written
  bool writing_ = false, closed_ = false, open_ = false;
};

WebSocketServer::WebSocketServer(Options options, Handlers handlers)
    : options_(std::move(options)), handlers_(std::move(handlers)), acceptor_(io_) {
  beast::error_code ec;
  const auto address = net::ip::make_address(options_.address, ec);
  const std::string where = options_.address + ":" + std::to_string(options_.port);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  const tcp::endpoint endpoint(address, options_.port);
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  port_ = acceptor_.local_endpoint().port();
  accept();
  thread_ = std::thread([this] { io_.run(); });
}

WebSocketServer::~WebSocketServer() {
  net::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
    for (auto& [id, s] : sessions_) s->close();
  });
  // Let the closes run, then stop whatever is still pending.
  net::post(io_, [this] { io_.stop(); });
  thread_.join();
  sessions_.clear();
}

void WebSocketServer::accept() {
  acceptor_.async_accept(io_, [this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // closed
    const ClientId id = next_id_++;
    auto session = std::make_shared<Session>(*this, std::move(socket), id);
    sessions_[id] = session;
    session->start();
    accept();
  });
}

void WebSocketServer::send(ClientId client, std::string frame, bool binary, bool droppable) {
  net::post(io_, [this, client, frame = std::move(frame), binary, droppable]() mutable {
    if (auto it = sessions_.find(client); it != sessions_.end()) it->second->send(std::move(frame), binary, droppable);
  });
}

void WebSocketServer::disconnect(ClientId client) {
  net::post(io_, [this, client] {
    if (auto it = sessions_.find(client); it != sessions_.end()) it->second->close();
  });
}

}  // namespace snake_dc::foxglove
