#include "actors/tls.hpp"

#include <caf/io/basp_broker.hpp>
#include <caf/io/middleman_actor_impl.hpp>
#include <caf/io/network/default_multiplexer.hpp>
#include <caf/io/network/doorman_impl.hpp>
#include <caf/io/network/stream_impl.hpp>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>

#include "common/check.hpp"

namespace cog::actors {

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

void set_tls_files(caf::actor_system_config& cfg, const TlsFiles& files) {
  cfg.openssl_cafile = files.ca;
  cfg.openssl_certificate = files.cert;
  cfg.openssl_key = files.key;
}

bool tls_enabled(const caf::actor_system& sys) { return !sys.config().openssl_certificate.empty(); }

// ------------------------------------------------------------ transport ----

namespace {

namespace net = caf::io::network;
const caf::atom_value kRegistryKey = caf::atom("cogtls");  // where a system keeps its TLS middleman
using SslCtxPtr = std::shared_ptr<SSL_CTX>;

// One SSL_CTX per system: our certificate and key, the cluster CA, peers verified on both
// ends (a node dials and listens), TLS 1.2 or newer.
SslCtxPtr make_ssl_ctx(const TlsFiles& f) {
  ERR_clear_error();
  SslCtxPtr ctx(SSL_CTX_new(TLS_method()), SSL_CTX_free);
  COG_CHECK(ctx, "OpenSSL: " << openssl_error());
  auto* c = ctx.get();
  COG_REQUIRE(SSL_CTX_use_certificate_chain_file(c, f.cert.c_str()) == 1,
              "cannot load certificate '" << f.cert << "' (" << openssl_error() << ")");
  COG_REQUIRE(SSL_CTX_use_PrivateKey_file(c, f.key.c_str(), SSL_FILETYPE_PEM) == 1,
              "cannot load key '" << f.key << "' (" << openssl_error() << ")");
  COG_REQUIRE(SSL_CTX_check_private_key(c) == 1,
              "key '" << f.key << "' does not belong to certificate '" << f.cert << "'");
  COG_REQUIRE(SSL_CTX_load_verify_locations(c, f.ca.c_str(), nullptr) == 1,
              "cannot load cluster CA '" << f.ca << "' (" << openssl_error() << ")");
  SSL_CTX_set_verify(c, SSL_VERIFY_PEER | SSL_VERIFY_FAIL_IF_NO_PEER_CERT, nullptr);
  COG_CHECK(SSL_CTX_set_min_proto_version(c, TLS1_2_VERSION) == 1, "OpenSSL: " << openssl_error());
  COG_CHECK(SSL_CTX_set_cipher_list(c, "HIGH:!aNULL:!MD5") == 1, "OpenSSL: " << openssl_error());
  // CAF's stream retries a write from the same bytes, but its buffer may move between calls.
  SSL_CTX_set_mode(c, SSL_MODE_ACCEPT_MOVING_WRITE_BUFFER);
  return ctx;
}

// A write BIO that sends with MSG_NOSIGNAL: a peer that went away is an error for that
// connection, not a SIGPIPE for the process (reads use OpenSSL's socket BIO).
int nosig_write(BIO* b, const char* data, int len) {
  BIO_clear_retry_flags(b);
  const auto fd = static_cast<int>(reinterpret_cast<std::intptr_t>(BIO_get_data(b)));
  const ssize_t n = ::send(fd, data, static_cast<size_t>(len), MSG_NOSIGNAL);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) BIO_set_retry_write(b);
  return static_cast<int>(n);
}

long nosig_ctrl(BIO*, int cmd, long, void*) { return cmd == BIO_CTRL_FLUSH ? 1 : 0; }

int nosig_create(BIO* b) {
  BIO_set_init(b, 1);
  return 1;
}

const BIO_METHOD* nosig_method() {
  static BIO_METHOD* m = [] {
    auto* meth = BIO_meth_new(BIO_get_new_index() | BIO_TYPE_SOURCE_SINK, "cog socket write");
    COG_CHECK(meth && BIO_meth_set_write(meth, nosig_write) == 1 && BIO_meth_set_ctrl(meth, nosig_ctrl) == 1 &&
                  BIO_meth_set_create(meth, nosig_create) == 1,
              "OpenSSL: " << openssl_error());
    return meth;
  }();
  return m;
}

// One TLS connection. Every SSL call starts with an empty error queue, and a failure's
// errors are drained before returning: nothing is left for the next connection served by
// this thread (see tls.hpp).
class TlsSession {
 public:
  // Starts the handshake on the connected or accepted non-blocking socket `fd`; nullptr
  // when OpenSSL refuses at once.
  static std::unique_ptr<TlsSession> start(const SslCtxPtr& ctx, int fd, bool accepting) {
    std::unique_ptr<TlsSession> s(new TlsSession(ctx));
    ERR_clear_error();
    if (!s->ssl_) return drained(nullptr);
    BIO* rd = BIO_new_socket(fd, BIO_NOCLOSE);
    BIO* wr = BIO_new(nosig_method());
    if (!rd || !wr) {
      BIO_free(rd);
      BIO_free(wr);
      return drained(nullptr);
    }
    BIO_set_data(wr, reinterpret_cast<void*>(static_cast<std::intptr_t>(fd)));
    SSL_set_bio(s->ssl_, rd, wr);
    accepting ? SSL_set_accept_state(s->ssl_) : SSL_set_connect_state(s->ssl_);
    size_t n = 0;
    if (s->io(0, nullptr, 0, n) == net::rw_state::failure) return nullptr;
    return s;
  }
  ~TlsSession() { SSL_free(ssl_); }

  net::rw_state read_some(size_t& n, void* buf, size_t len) { return io(1, buf, len, n); }
  net::rw_state write_some(size_t& n, const void* buf, size_t len) { return io(2, const_cast<void*>(buf), len, n); }
  // Decrypted bytes OpenSSL holds beyond what the socket shows (CAF reads on while >= threshold).
  bool holds(size_t threshold) const { return static_cast<size_t>(SSL_pending(ssl_)) >= threshold; }

 private:
  explicit TlsSession(const SslCtxPtr& ctx) : ctx_(ctx), ssl_(SSL_new(ctx.get())) {}

  template <class T>
  static T drained(T v) {
    ERR_clear_error();
    return v;
  }

  // What a non-positive SSL return means for CAF's stream: waiting is success with no bytes.
  net::rw_state classify(int ret) {
    const int e = SSL_get_error(ssl_, ret);
    ERR_clear_error();
    return e == SSL_ERROR_WANT_READ || e == SSL_ERROR_WANT_WRITE ? net::rw_state::success : net::rw_state::failure;
  }

  // op 0: handshake only; 1: read; 2: write. The handshake is driven by whichever comes first.
  net::rw_state io(int op, void* buf, size_t len, size_t& n) {
    n = 0;
    ERR_clear_error();
    if (handshaking_) {
      const int r = SSL_do_handshake(ssl_);
      if (r != 1) {
        const auto st = classify(r);
        // A zero-byte write while the handshake waits for the peer: stop asking to write.
        return st == net::rw_state::success && op == 2 && len == 0 ? net::rw_state::indeterminate : st;
      }
      handshaking_ = false;
    }
    if (op == 0) return net::rw_state::success;
    if (len == 0) return net::rw_state::indeterminate;
    const int chunk = static_cast<int>(std::min<size_t>(len, 1 << 30));
    const int r = op == 1 ? SSL_read(ssl_, buf, chunk) : SSL_write(ssl_, buf, chunk);
    if (r > 0) {
      n = static_cast<size_t>(r);
      return net::rw_state::success;
    }
    return classify(r);
  }

  SslCtxPtr ctx_;  // keeps the context alive as long as its sessions
  SSL* ssl_;
  bool handshaking_ = true;
};

// The policy CAF's stream calls for each read and write of one socket.
class TlsPolicy {
 public:
  explicit TlsPolicy(std::unique_ptr<TlsSession> s) : s_(std::move(s)) {}
  net::rw_state read_some(size_t& n, net::native_socket, void* buf, size_t len) { return s_->read_some(n, buf, len); }
  net::rw_state write_some(size_t& n, net::native_socket, const void* buf, size_t len) {
    return s_->write_some(n, buf, len);
  }
  bool must_read_more(net::native_socket, size_t threshold) { return s_->holds(threshold); }

 private:
  std::unique_ptr<TlsSession> s_;
};

// A connection as the BASP broker sees it (CAF's scribe over a TLS stream).
class TlsScribe final : public caf::io::scribe {
 public:
  TlsScribe(net::default_multiplexer& mpx, net::native_socket fd, std::unique_ptr<TlsSession> s)
      : scribe(net::conn_hdl_from_socket(fd)), stream_(mpx, fd, std::move(s)) {}

  void configure_read(caf::io::receive_policy::config config) override {
    stream_.configure_read(config);
    if (!launched_) launch();
  }
  void ack_writes(bool enable) override { stream_.ack_writes(enable); }
  std::vector<char>& wr_buf() override { return stream_.wr_buf(); }
  std::vector<char>& rd_buf() override { return stream_.rd_buf(); }
  void graceful_shutdown() override {
    stream_.graceful_shutdown();
    detach(&stream_.backend(), false);
  }
  void flush() override { stream_.flush(this); }
  std::string addr() const override {
    auto x = net::remote_addr_of_fd(stream_.fd());
    return x ? *x : std::string{};
  }
  std::uint16_t port() const override {
    auto x = net::remote_port_of_fd(stream_.fd());
    return x ? *x : 0;
  }
  void add_to_loop() override { stream_.activate(this); }
  void remove_from_loop() override { stream_.passivate(); }

 private:
  void launch() {
    launched_ = true;
    stream_.start(this);
    stream_.force_empty_write(this);  // drives the handshake as soon as the socket is writable
  }
  bool launched_ = false;
  net::stream_impl<TlsPolicy> stream_;
};

// Accepts TCP connections and wraps each in a TLS session (the listening side's handshake).
class TlsDoorman final : public net::doorman_impl {
 public:
  TlsDoorman(net::default_multiplexer& mpx, net::native_socket fd, SslCtxPtr ctx)
      : doorman_impl(mpx, fd), ctx_(std::move(ctx)) {}

  bool new_connection() override {
    if (detached()) return false;  // the broker let go while the socket was still polled
    auto& mpx = acceptor_.backend();
    const auto fd = acceptor_.accepted_socket();
    net::nonblocking(fd, true);
    auto session = TlsSession::start(ctx_, fd, true);
    if (!session) {
      net::close_socket(fd);
      return false;
    }
    auto scribe = caf::make_counted<TlsScribe>(mpx, fd, std::move(session));
    auto hdl = scribe->hdl();
    parent()->add_scribe(std::move(scribe));
    return doorman::new_connection(&mpx, hdl);
  }

 private:
  SslCtxPtr ctx_;
};

// CAF's middleman actor (publish, connect, caching) with TLS sockets under it.
class TlsMiddleman final : public caf::io::middleman_actor_impl {
 public:
  TlsMiddleman(caf::actor_config& cfg, caf::actor broker, SslCtxPtr ctx)
      : middleman_actor_impl(cfg, broker), ctx_(std::move(ctx)), broker_(std::move(broker)) {
    // Leave with the BASP broker (the middleman stops it); other down messages are the
    // base's (cached endpoints whose remote actor went down).
    auto base = std::move(down_handler_);
    set_down_handler([this, base](caf::down_msg& dm) {
      if (dm.source == broker_.address()) return quit(dm.reason);
      if (base) base(this, dm);
    });
  }
  behavior_type make_behavior() override {
    monitor(broker_);
    return middleman_actor_impl::make_behavior();
  }
  // A detached actor's thread waits for the actor's last reference: the registry's goes here.
  void on_exit() override {
    broker_ = caf::actor{};
    system().registry().erase(kRegistryKey);
    middleman_actor_impl::on_exit();
  }
  const char* name() const override { return "cog.tls_middleman"; }

 protected:
  caf::expected<caf::io::scribe_ptr> connect(const std::string& host, std::uint16_t port) override {
    auto fd = net::new_tcp_connection(host, port);
    if (!fd) return std::move(fd.error());
    net::nonblocking(*fd, true);
    auto session = TlsSession::start(ctx_, *fd, false);
    if (!session) {
      net::close_socket(*fd);
      return caf::sec::cannot_connect_to_node;
    }
    return caf::make_counted<TlsScribe>(mpx(), *fd, std::move(session));
  }

  caf::expected<caf::io::doorman_ptr> open(std::uint16_t port, const char* addr, bool reuse) override {
    auto fd = net::new_tcp_acceptor_impl(port, addr, reuse);
    if (!fd) return std::move(fd.error());
    return caf::make_counted<TlsDoorman>(mpx(), *fd, ctx_);
  }

 private:
  net::default_multiplexer& mpx() { return static_cast<net::default_multiplexer&>(system().middleman().backend()); }
  SslCtxPtr ctx_;
  caf::actor broker_;
};

}  // namespace

caf::io::middleman_actor tls_middleman(caf::actor_system& sys) {
  COG_CHECK(tls_enabled(sys), "tls_middleman on a system without TLS files");
  static std::mutex mtx;  // one spawn per system even when threads race for it
  std::lock_guard<std::mutex> lock(mtx);
  if (auto found = sys.registry().get(kRegistryKey)) return caf::actor_cast<caf::io::middleman_actor>(found);
  const auto& cfg = sys.config();
  auto ctx = make_ssl_ctx(TlsFiles{cfg.openssl_cafile, cfg.openssl_certificate, cfg.openssl_key});
  auto broker = sys.middleman().named_broker<caf::io::basp_broker>(caf::atom("BASP"));
  auto mm = sys.spawn<TlsMiddleman, caf::detached + caf::hidden>(broker, std::move(ctx));
  sys.registry().put(kRegistryKey, caf::actor_cast<caf::strong_actor_ptr>(mm));
  return mm;
}

}  // namespace cog::actors
