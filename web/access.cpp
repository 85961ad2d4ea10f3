#include "web/access.hpp"

#include <algorithm>
#include <cctype>

namespace cog::web {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Constant-time comparison: the token's length leaks, its characters do not.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

// "host:port", "[v6]:port" or "host" → host.
std::string host_of(const std::string& authority) {
  if (!authority.empty() && authority[0] == '[') {
    const auto close = authority.find(']');
    return close == std::string::npos ? authority : authority.substr(1, close - 1);
  }
  const auto colon = authority.rfind(':');
  return colon == std::string::npos ? authority : authority.substr(0, colon);
}

}  // namespace

bool is_loopback(const std::string& host) {
  const auto h = lower(host);
  if (h == "localhost" || h == "::1") return true;
  const std::string mapped = "::ffff:";
  const auto v4 = h.compare(0, mapped.size(), mapped) == 0 ? h.substr(mapped.size()) : h;
  return v4.compare(0, 4, "127.") == 0;
}

std::string start_warning(const AccessRules& server) {
  if (is_loopback(server.bind_host) || !server.token.empty() || server.mutual_tls) return "";
  return "the page on " + server.bind_host + " has no access token (--http-token or $COG_HTTP_TOKEN) and no TLS "
         "(--certs): it shows sok space to anyone who reaches it and refuses every change";
}

std::string refuse_change(const AccessRules& server, const RequestFacts& req) {
  if (server.mutual_tls) {
    // the TLS handshake checked the client's certificate
  } else if (!server.token.empty()) {
    const std::string bearer = "Bearer ";
    if (req.authorization.compare(0, bearer.size(), bearer) != 0 ||
        !same_secret(req.authorization.substr(bearer.size()), server.token))
      return "this change needs the page's access token (Authorization: Bearer TOKEN)";
  } else if (!is_loopback(server.bind_host)) {
    return "the page listens off loopback without an access token: it refuses every change";
  } else if (!is_loopback(req.remote_addr)) {
    return "a change from off loopback needs an access token";
  }
  // A browser lets any site POST here: refuse what a form or a foreign page could send.
  if (lower(req.content_type).compare(0, 16, "application/json") != 0) return "a change is a JSON body (Content-Type: application/json)";
  const auto host = host_of(req.host);
  if (server.token.empty() && !server.mutual_tls && !is_loopback(host)) return "Host '" + req.host + "' is not this loopback server";
  if (!req.origin.empty()) {
    const auto scheme = req.origin.find("://");
    if (scheme == std::string::npos || req.origin.substr(scheme + 3) != req.host)
      return "Origin '" + req.origin + "' is not this server";
  }
  return "";
}

}  // namespace cog::web
