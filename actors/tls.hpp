#pragma once
// Mutual TLS between nodes and tools: the cluster's files and cog's TLS transport for
// CAF 0.17's middleman (docs/cluster.md).
//
// A cluster directory (made by `cog cluster init`) holds ca.pem (the cluster CA), ca.key,
// and one NAME.pem + NAME.key per node plus client.pem + client.key for the `cog sok` /
// `cog boot` tools. Both ends of every connection require and verify the peer's
// certificate against ca.pem (SSL_VERIFY_PEER | SSL_VERIFY_FAIL_IF_NO_PEER_CERT); host
// names are not checked: any certificate the cluster CA signed is a member.
//
// Why cog has its own transport instead of caf-openssl: caf-openssl 0.17 reads OpenSSL's
// per-thread error queue only inside CAF_LOG_INFO, which Debian's build compiles out, so an
// error one connection leaves there (a tool that closes its socket without a TLS
// close_notify leaves "unexpected eof while reading") makes SSL_get_error on the *next*
// connection served by the same multiplexer thread report SSL_ERROR_SSL for a plain
// "want read": CAF closes that healthy connection and the node reports its peer lost.
// Here every SSL call starts from an empty error queue and leaves it empty.
#include <caf/all.hpp>
#include <caf/io/all.hpp>

#include <cstdint>
#include <string>

namespace cog::actors {

/// The three files one process presents: the CA to trust, its certificate and key (paths).
struct TlsFiles {
  std::string ca;
  std::string cert;
  std::string key;
};

/// OpenSSL's queued errors as one line (and clears the queue).
std::string openssl_error();

/// The TLS files of identity `name` ("client" for the tools) in cluster directory `dir`;
/// checks that each parses, that the key matches the certificate and that the cluster CA
/// signed it. Throws cog::InputError with one line naming the file and the problem.
TlsFiles load_tls(const std::string& dir, const std::string& name);

/// Makes a system built from `cfg` dial and listen with TLS using `files` (stored in the
/// config's openssl_* fields; caf-openssl itself is not loaded).
void set_tls_files(caf::actor_system_config& cfg, const TlsFiles& files);
/// Whether set_tls_files gave `sys` TLS files.
bool tls_enabled(const caf::actor_system& sys);

/// The middleman actor of `sys` that dials (connect_atom) and listens (publish_atom) over
/// TLS, speaking CAF's BASP through the system's BASP broker: spawned on the first call (one
/// per system, detached: a dial blocks in connect), it leaves when that broker does, i.e.
/// when the system's middleman stops. Requires tls_enabled(sys); throws cog::InputError
/// with one line if the files do not load.
caf::io::middleman_actor tls_middleman(caf::actor_system& sys);

}  // namespace cog::actors
