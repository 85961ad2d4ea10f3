#pragma once
// The page's HTTP server inside a node (`cog node … --http HOST:PORT`): the page's built
// files (web/page, bundled at build time) and the JSON API of web/api.hpp, with port
// streams as server-sent events. Rules of access in web/access.hpp; docs/page.md.
#include <caf/all.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "actors/tls.hpp"
#include "web/access.hpp"

namespace httplib {
class Server;
}

namespace cog::web {

struct ServerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;     // 0: any free port (port() says which)
  std::string token;             // access token for changes ("" = loopback rules)
  std::string assets;            // folder of the built page ("" or missing: a note instead)
  std::size_t max_body = 64 * 1024;  // bytes; larger bodies are refused (413)
  int max_streams = 32;          // open port streams at once; more are refused (503)
  std::optional<actors::TlsFiles> tls;  // HTTPS with these files, a client certificate of their CA required
};

class WebServer {
 public:
  /// Binds and starts serving on its own threads; throws cog::InputError when it cannot
  /// listen on host:port.
  WebServer(caf::actor_system& sys, caf::actor node, ServerOptions opts);
  /// Stops: open streams end, threads are joined.
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// The port it listens on.
  std::uint16_t port() const { return port_; }
  /// The URL to open ("http://HOST:PORT/", https with TLS).
  std::string url() const;

 private:
  void routes();

  caf::actor_system& sys_;
  caf::actor node_;
  ServerOptions opts_;
  AccessRules rules_;
  std::unique_ptr<httplib::Server> http_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> streams_{0};
  std::thread thread_;
};

}  // namespace cog::web
