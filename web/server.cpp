#include "web/server.hpp"

#include <httplib.h>

#include <filesystem>

#include "actors/atoms.hpp"
#include "actors/requests.hpp"
#include "common/check.hpp"
#include "web/api.hpp"
#include "web/stream.hpp"

namespace cog::web {
namespace {

void send_json(httplib::Response& res, const ApiReply& r) {
  res.status = r.status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(r.body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

RequestFacts facts_of(const httplib::Request& req) {
  return {req.remote_addr, req.get_header_value("Authorization"), req.get_header_value("Origin"),
          req.get_header_value("Host"), req.get_header_value("Content-Type")};
}

const char* status_line(int status) {
  switch (status) {
    case 400: return "malformed request";
    case 404: return "no such page or API route";
    case 405: return "method not allowed here";
    case 413: return "request body too large";
    case 414: return "request URI too long";
    default: return "the request failed";
  }
}

}  // namespace

WebServer::WebServer(caf::actor_system& sys, caf::actor node, ServerOptions opts)
    : sys_(sys), node_(std::move(node)), opts_(std::move(opts)) {
  if (opts_.tls) {
    auto ssl = std::make_unique<httplib::SSLServer>(opts_.tls->cert.c_str(), opts_.tls->key.c_str(), opts_.tls->ca.c_str());
    COG_REQUIRE(ssl->is_valid(), "--http: cannot serve TLS with " << opts_.tls->cert << " and " << opts_.tls->key);
    http_ = std::move(ssl);
  } else {
    http_ = std::make_unique<httplib::Server>();
  }
  rules_ = {opts_.host, 0, opts_.token, opts_.tls.has_value()};
  const int threads = opts_.max_streams + 8;  // each open stream holds a thread
  http_->new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  http_->set_payload_max_length(opts_.max_body);
  http_->set_read_timeout(5, 0);
  http_->set_write_timeout(5, 0);
  routes();
  const int port = opts_.port == 0 ? http_->bind_to_any_port(opts_.host) : (http_->bind_to_port(opts_.host, opts_.port) ? opts_.port : -1);
  COG_REQUIRE(port > 0, "--http: cannot listen on " << opts_.host << ":" << opts_.port);
  port_ = static_cast<std::uint16_t>(port);
  rules_.port = port_;
  thread_ = std::thread([this] { http_->listen_after_bind(); });
}

WebServer::~WebServer() {
  stopping_ = true;
  http_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string WebServer::url() const {
  const bool v6 = opts_.host.find(':') != std::string::npos;
  return std::string(opts_.tls ? "https://" : "http://") + (v6 ? "[" + opts_.host + "]" : opts_.host) + ":" + std::to_string(port_) + "/";
}

void WebServer::routes() {
  auto& s = *http_;
  ControlCall call = [this](const msg::ControlRequest& req) {
    msg::ControlReply reply;
    caf::scoped_actor self{sys_};
    self->request(node_, std::chrono::seconds(30), actors::control_atom::value, req.SerializeAsString())
        .receive([&](const std::string& r) { reply.ParseFromString(r); },
                 [&](const caf::error& e) { reply.set_error("node did not answer: " + sys_.render(e)); });
    return reply;
  };
  s.Get("/api/ls", [call](const httplib::Request&, httplib::Response& res) { send_json(res, api_ls(call)); });
  s.Get("/api/registry", [call](const httplib::Request&, httplib::Response& res) { send_json(res, api_registry(call)); });
  s.Get("/api/clock", [call](const httplib::Request&, httplib::Response& res) { send_json(res, api_clock(call)); });
  s.Get("/api/checkpoints", [call](const httplib::Request&, httplib::Response& res) { send_json(res, api_checkpoints(call)); });
  s.Get("/api/tree", [call](const httplib::Request&, httplib::Response& res) { send_json(res, api_tree(call)); });
  s.Get("/api/module", [call](const httplib::Request& req, httplib::Response& res) {
    send_json(res, api_module(call, req.get_param_value("name")));
  });
  s.Get("/api/access", [this](const httplib::Request& req, httplib::Response& res) {
    // What the page may offer: whether this request's changes would be let through
    // (with its token), and why not.
    auto f = facts_of(req);
    f.content_type = "application/json";
    const auto why = refuse_change(rules_, f);
    send_json(res, {200, {{"token_required", !rules_.token.empty()}, {"changes", why.empty()}, {"why", why}}});
  });
  s.Post("/api/sok", [this, call](const httplib::Request& req, httplib::Response& res) {
    const auto why = refuse_change(rules_, facts_of(req));
    if (!why.empty()) return send_json(res, api_error(403, why));
    send_json(res, api_sok(call, req.body));
  });
  s.Get("/api/stream", [this](const httplib::Request& req, httplib::Response& res) {
    std::pair<std::string, std::string> ref;
    try {
      ref = actors::split_port_ref(req.get_param_value("port"));
    } catch (const InputError& e) {
      return send_json(res, api_error(400, std::string("port=MODULE:PORT: ") + e.what()));
    }
    if (streams_.fetch_add(1) >= opts_.max_streams) {
      --streams_;
      return send_json(res, api_error(503, "too many open streams (" + std::to_string(opts_.max_streams) + ")"));
    }
    auto stream = std::make_shared<PortStream>(sys_, node_, ref.first, ref.second);
    if (!stream->error().empty()) {
      --streams_;
      return send_json(res, api_error(404, stream->error()));
    }
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, stream](std::size_t, httplib::DataSink& sink) {
          if (stopping_) {
            sink.done();
            return true;
          }
          std::string out;
          for (const auto& line : stream->take(std::chrono::milliseconds(250))) out += "data: " + line + "\n\n";
          if (out.empty()) out = ": quiet\n\n";  // a comment: finds a closed connection
          return sink.write(out.data(), out.size());
        },
        [this, stream](bool) { --streams_; });
  });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    send_json(res, api_error(res.status, status_line(res.status)));
  });
  std::error_code ec;
  if (!opts_.assets.empty() && std::filesystem::is_regular_file(std::filesystem::path(opts_.assets) / "index.html", ec)) {
    s.set_mount_point("/", opts_.assets);
  } else {
    s.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content("<!doctype html><title>cog</title><p>The page was not built (node and npm were missing when cog "
                      "was built: run scripts/deps.sh and build again). Its API answers at /api/ls.</p>",
                      "text/html");
    });
  }
}

}  // namespace cog::web
