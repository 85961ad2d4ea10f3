#include "actors/cluster.hpp"
#include "actors/requests.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <set>
#include <sstream>

#include "actors/wake_after_unlock.hpp"
#include "common/check.hpp"

namespace cog::actors {

msg::Rack parse_rack(const std::string& text, const std::string& where) {
  msg::Rack r;
  parse_text_message(text, r, where, "rack");
  COG_REQUIRE(r.nodes_size() > 0, where << " names no nodes");
  std::set<std::string> names;
  for (const auto& n : r.nodes()) {
    COG_REQUIRE(!n.name().empty(), where << ": a node without a name");
    COG_REQUIRE(names.insert(n.name()).second, where << ": node '" << n.name() << "' appears twice");
    COG_REQUIRE(!n.host().empty() && n.port() > 0 && n.port() < 65536,
                where << ": node '" << n.name() << "' needs host and a port in 1..65535");
  }
  for (const auto& p : r.placements())
    COG_REQUIRE(names.count(p.node()), where << ": placement '" << p.prefix() << "' names unknown node '" << p.node()
                                             << "'");
  COG_REQUIRE(r.locator_node().empty() || names.count(r.locator_node()),
              where << ": locator_node '" << r.locator_node() << "' is not a rack node");
  return r;
}

msg::Rack load_rack(const std::string& path) {
  std::ifstream in(path);
  COG_REQUIRE(in, "cannot read rack file '" << path << "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_rack(ss.str(), "rack file '" + path + "'");
}

std::string placement(const msg::Rack& rack, const std::string& module) {
  const msg::Placement* best = nullptr;
  for (const auto& p : rack.placements())
    if (module.compare(0, p.prefix().size(), p.prefix()) == 0 && (!best || p.prefix().size() > best->prefix().size()))
      best = &p;
  return best ? best->node() : std::string{};
}

std::string place(const msg::Rack& rack, const std::string& module) {
  const auto p = placement(rack, module);
  if (!p.empty()) return p;
  return rack.locator_node().empty() ? rack.nodes(0).name() : rack.locator_node();
}

const msg::RackNode& rack_node(const msg::Rack& rack, const std::string& name) {
  std::string known;
  for (const auto& n : rack.nodes()) {
    if (n.name() == name) return n;
    known += (known.empty() ? "" : ", ") + n.name();
  }
  throw InputError("no node '" + name + "' in the rack (nodes: " + known + ")");
}

void configure_network(caf::actor_system_config& cfg, const NetOptions& opts) {
  cfg.load<caf::io::middleman>();
  if (opts.tls) set_tls_files(cfg, *opts.tls);
  if (opts.low_latency) {
    // See docs/cluster.md, "Round trip": idle scheduler threads block on a condition
    // variable that every enqueue signals (work stealing polls with 50 µs sleeps), after
    // releasing the queue's lock (WakeAfterUnlock); and the multiplexer thread deserializes
    // incoming messages itself (no worker hop). A scheduler.policy in caf_settings wins.
    if (!opts.caf_settings.count("scheduler.policy")) cfg.load<WakeAfterUnlockScheduler>();
    cfg.set("middleman.workers", 0);
  }
  auto span = [](double s) { return caf::timespan{static_cast<std::int64_t>(s * 1e9)}; };
  COG_REQUIRE(opts.heartbeat_s > 0 && opts.connection_timeout_s > 2 * opts.heartbeat_s,
              "the connection timeout must outlast two heartbeats");
  cfg.set("middleman.heartbeat-interval", span(opts.heartbeat_s));
  cfg.set("middleman.connection-timeout", span(opts.connection_timeout_s));
  for (const auto& [key, text] : opts.caf_settings) {
    auto v = caf::config_value::parse(text);
    COG_REQUIRE(v, "CAF setting " << key << "=" << text << " does not parse");
    cfg.set(key, std::move(*v));
  }
}

caf::expected<std::uint16_t> publish_node(caf::actor_system& sys, const caf::actor& who, const std::string& host,
                                          std::uint16_t port) {
  if (!tls_enabled(sys)) return sys.middleman().publish(who, port, host.c_str(), true);
  auto f = caf::make_function_view(tls_middleman(sys));
  return f(caf::publish_atom::value, port, caf::actor_cast<caf::strong_actor_ptr>(who), std::set<std::string>{}, host,
           true);
}

caf::expected<caf::actor> reach_node(caf::actor_system& sys, const std::string& host, std::uint16_t port) {
  if (!tls_enabled(sys)) return sys.middleman().remote_actor(host, port);
  auto f = caf::make_function_view(tls_middleman(sys));
  auto r = f(caf::connect_atom::value, host, port);
  if (!r) return std::move(r.error());
  auto a = caf::actor_cast<caf::actor>(std::get<1>(*r));
  if (!a) return caf::make_error(caf::sec::no_actor_published_at_port);
  return a;
}

std::string reach_error(caf::actor_system& sys, const caf::error& e) {
  auto s = sys.render(e);
  // A TLS handshake that either side refuses ends the connection before CAF's own
  // handshake completes: a disconnect during handshake.
  if (e == caf::sec::disconnect_during_handshake)
    s += tls_enabled(sys)
             ? " (the TLS handshake failed: is it a TLS node of the same cluster as these certificates?)"
             : " (no certificates given: a TLS node refuses processes without the cluster's --certs)";
  else if (e == caf::sec::cannot_connect_to_node && tls_enabled(sys))
    s += " (nothing listens there, or the TLS handshake failed: is it a TLS node of the same cluster?)";
  return s;
}

caf::io::middleman_actor connector(caf::actor_system& sys) {
  return tls_enabled(sys) ? tls_middleman(sys) : sys.middleman().actor_handle();
}

}  // namespace cog::actors
