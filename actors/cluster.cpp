#include "actors/cluster.hpp"

#include <caf/openssl/all.hpp>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "actors/wake_after_unlock.hpp"
#include "common/check.hpp"

namespace cog::actors {

msg::Rack parse_rack(const std::string& text, const std::string& where) {
  msg::Rack r;
  struct Collector : google::protobuf::io::ErrorCollector {
    std::string first;
    void AddError(int line, int col, const std::string& m) override {
      if (first.empty()) first = "line " + std::to_string(line + 1) + ": " + m;
    }
  } errors;
  google::protobuf::TextFormat::Parser p;
  p.RecordErrorsTo(&errors);
  COG_REQUIRE(p.ParseFromString(text, &r), where << " is not a rack textproto (" << errors.first << ")");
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

// ---------------------------------------------------------------- TLS ----

std::string openssl_error() {
  std::string s;
  while (auto e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    s += (s.empty() ? "" : "; ") + std::string(buf);
  }
  return s.empty() ? "no detail" : s;
}

namespace {

// Opens a PEM file or throws one line naming it.
std::unique_ptr<BIO, decltype(&BIO_free)> open_pem(const std::string& path, const std::string& what) {
  std::ifstream probe(path);
  COG_REQUIRE(probe, "cannot read " << what << " '" << path << "'");
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(path.c_str(), "r"), BIO_free);
  COG_REQUIRE(bio, "cannot read " << what << " '" << path << "'");
  return bio;
}

std::unique_ptr<X509, decltype(&X509_free)> read_cert(const std::string& path, const std::string& what) {
  auto bio = open_pem(path, what);
  std::unique_ptr<X509, decltype(&X509_free)> x(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr), X509_free);
  COG_REQUIRE(x, what << " '" << path << "' is not a PEM certificate (" << openssl_error() << ")");
  return x;
}

}  // namespace

TlsFiles load_tls(const std::string& dir, const std::string& name) {
  COG_REQUIRE(!dir.empty(), "--certs needs a cluster directory (made by `cog cluster init`)");
  COG_REQUIRE(std::filesystem::is_directory(dir) && access(dir.c_str(), R_OK | X_OK) == 0,
              "cannot read cluster directory '" << dir << "' (make one with `cog cluster init`)");
  TlsFiles f{dir + "/ca.pem", dir + "/" + name + ".pem", dir + "/" + name + ".key"};
  ERR_clear_error();
  auto ca = read_cert(f.ca, "cluster CA certificate");
  auto cert = read_cert(f.cert, "certificate of '" + name + "'");
  auto kbio = open_pem(f.key, "key of '" + name + "'");
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> key(PEM_read_bio_PrivateKey(kbio.get(), nullptr, nullptr, nullptr),
                                                          EVP_PKEY_free);
  COG_REQUIRE(key, "key of '" << name << "' '" << f.key << "' is not a PEM private key (" << openssl_error() << ")");
  COG_REQUIRE(X509_check_private_key(cert.get(), key.get()) == 1,
              "key '" << f.key << "' does not belong to certificate '" << f.cert << "'");
  std::unique_ptr<X509_STORE, decltype(&X509_STORE_free)> store(X509_STORE_new(), X509_STORE_free);
  std::unique_ptr<X509_STORE_CTX, decltype(&X509_STORE_CTX_free)> ctx(X509_STORE_CTX_new(), X509_STORE_CTX_free);
  COG_CHECK(store && ctx && X509_STORE_add_cert(store.get(), ca.get()) == 1, "OpenSSL: " << openssl_error());
  COG_CHECK(X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) == 1, "OpenSSL: " << openssl_error());
  const bool ok = X509_verify_cert(ctx.get()) == 1;
  COG_REQUIRE(ok, "certificate '" << f.cert << "' is not signed by the cluster CA '" << f.ca
                                  << "': " << X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
  return f;
}

void configure_network(caf::actor_system_config& cfg, const NetOptions& opts) {
  cfg.load<caf::io::middleman>();
  if (opts.tls) {
    cfg.openssl_cafile = opts.tls->ca;
    cfg.openssl_certificate = opts.tls->cert;
    cfg.openssl_key = opts.tls->key;
    cfg.load<caf::openssl::manager>();
  }
  if (opts.low_latency) {
    // See docs/cluster.md, "Round trip": idle scheduler threads block on a condition
    // variable that every enqueue signals (work stealing polls with 50 µs sleeps), after
    // releasing the queue's lock (WakeAfterUnlock); and the multiplexer thread deserializes
    // incoming messages itself (no worker hop). A scheduler.policy in caf_settings wins.
    if (!opts.caf_settings.count("scheduler.policy")) cfg.load<WakeAfterUnlockScheduler>();
    cfg.set("middleman.workers", 0);
  }
  for (const auto& [key, text] : opts.caf_settings) {
    auto v = caf::config_value::parse(text);
    COG_REQUIRE(v, "CAF setting " << key << "=" << text << " does not parse");
    cfg.set(key, std::move(*v));
  }
}

caf::expected<std::uint16_t> publish_node(caf::actor_system& sys, const caf::actor& who, const std::string& host,
                                          std::uint16_t port) {
  if (sys.has_openssl_manager()) return caf::openssl::publish(who, port, host.c_str(), true);
  return sys.middleman().publish(who, port, host.c_str(), true);
}

caf::expected<caf::actor> reach_node(caf::actor_system& sys, const std::string& host, std::uint16_t port) {
  if (sys.has_openssl_manager()) return caf::openssl::remote_actor(sys, host, port);
  return sys.middleman().remote_actor(host, port);
}

std::string reach_error(caf::actor_system& sys, const caf::error& e) {
  auto s = sys.render(e);
  // The dialling side checks the node's certificate inside connect (cannot_connect_to_node);
  // the node's refusal of ours shows as a disconnect during CAF's handshake.
  if (e == caf::sec::disconnect_during_handshake)
    s += sys.has_openssl_manager()
             ? " (the TLS handshake failed: is it a TLS node of the same cluster as these certificates?)"
             : " (no certificates given: a TLS node refuses processes without the cluster's --certs)";
  else if (e == caf::sec::cannot_connect_to_node && sys.has_openssl_manager())
    s += " (nothing listens there, or the TLS handshake failed: is it a TLS node of the same cluster?)";
  return s;
}

caf::io::middleman_actor connector(caf::actor_system& sys) {
  return sys.has_openssl_manager() ? sys.openssl_manager().actor_handle() : sys.middleman().actor_handle();
}

}  // namespace cog::actors
