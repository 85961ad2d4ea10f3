#pragma once
// Who may change sok space through the page's HTTP API (docs/page.md "Security"): pure
// rules, no HTTP library. Reading is open to whoever reaches the server; a change (any
// POST) needs, on a server with the cluster's mutual TLS, nothing more (every client has
// shown a certificate the cluster CA signed); else, with an access token configured,
// "Authorization: Bearer TOKEN", and without one a server bound to loopback and a request
// from loopback. Against other sites' pages
// in the same browser (CSRF, DNS rebinding) a change also needs a JSON body and an Origin
// and Host naming this server.
#include <cstdint>
#include <string>

namespace cog::web {

/// True for a loopback address or name: 127.0.0.0/8, ::1, ::ffff:127.x, "localhost".
bool is_loopback(const std::string& host);

/// How the server was started.
struct AccessRules {
  std::string bind_host;  // the address it listens on
  std::uint16_t port = 0;
  std::string token;      // the access token ("" = none)
  bool mutual_tls = false;  // HTTPS that requires a client certificate of the cluster
};

/// What a request says about itself (header values "" when absent).
struct RequestFacts {
  std::string remote_addr;
  std::string authorization;  // Authorization header
  std::string origin;         // Origin header
  std::string host;           // Host header
  std::string content_type;   // Content-Type header
};

/// The rules' one-line objection when `server` must serve nothing off loopback without a
/// token (never: reading is open) — "" when the server may start. Throws nothing.
std::string start_warning(const AccessRules& server);

/// "" when the request may change sok space, else the one-line reason it may not.
std::string refuse_change(const AccessRules& server, const RequestFacts& req);

}  // namespace cog::web
