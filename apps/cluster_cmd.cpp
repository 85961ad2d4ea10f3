// `cog cluster init DIR [--rack FILE] [--days N]`: makes a cluster CA (ca.key + the
// self-signed ca.pem) and, signed by it, one key + certificate per node of the rack
// (NAME.key, NAME.pem; without a rack one for the default node name "node") and one
// for the `cog sok` / `cog boot` tools (client.key, client.pem). Keys are EC P-256,
// written 0600; certificates carry serverAuth and clientAuth (every node both listens
// and dials). DIR must not hold a cluster already: nothing is overwritten.
#include <fcntl.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

#include "actors/cluster.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

using Key = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;
using Cert = std::unique_ptr<X509, decltype(&X509_free)>;

Key new_key() {
  Key k(EVP_EC_gen("P-256"), EVP_PKEY_free);
  COG_CHECK(k, "OpenSSL cannot make an EC key: " << actors::openssl_error());
  return k;
}

void add_ext(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  COG_CHECK(ext && X509_add_ext(cert, ext, -1) == 1, "OpenSSL extension " << value << ": " << actors::openssl_error());
  X509_EXTENSION_free(ext);
}

// A certificate for `cn` of cluster `org`, valid `days` from now, signed by issuer/ca_key
// (self-signed when issuer is null).
Cert make_cert(const std::string& org, const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* ca_key,
               long days) {
  Cert c(X509_new(), X509_free);
  COG_CHECK(c, "OpenSSL: " << actors::openssl_error());
  X509_set_version(c.get(), 2);
  unsigned char serial[16];
  COG_CHECK(RAND_bytes(serial, sizeof serial) == 1, "OpenSSL has no randomness: " << actors::openssl_error());
  serial[0] &= 0x7f;  // a positive serial
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get()));
  BN_free(bn);
  X509_gmtime_adj(X509_getm_notBefore(c.get()), -3600);  // tolerate clocks an hour apart
  X509_gmtime_adj(X509_getm_notAfter(c.get()), days * 86400L);
  X509_set_pubkey(c.get(), key);
  X509_NAME* name = X509_get_subject_name(c.get());
  X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(org.c_str()), -1, -1, 0);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509* signer = issuer ? issuer : c.get();
  X509_set_issuer_name(c.get(), X509_get_subject_name(signer));
  add_ext(c.get(), signer, NID_subject_key_identifier, "hash");
  if (issuer) {
    add_ext(c.get(), signer, NID_authority_key_identifier, "keyid:always");
    add_ext(c.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    add_ext(c.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
    add_ext(c.get(), signer, NID_ext_key_usage, "serverAuth,clientAuth");
  } else {
    add_ext(c.get(), signer, NID_basic_constraints, "critical,CA:TRUE,pathlen:0");
    add_ext(c.get(), signer, NID_key_usage, "critical,keyCertSign,cRLSign");
  }
  COG_CHECK(X509_sign(c.get(), ca_key ? ca_key : key, EVP_sha256()) > 0, "OpenSSL cannot sign: " << actors::openssl_error());
  return c;
}

std::string pem_of(const std::function<int(BIO*)>& write) {
  std::unique_ptr<BIO, decltype(&BIO_free)> b(BIO_new(BIO_s_mem()), BIO_free);
  COG_CHECK(b && write(b.get()) == 1, "OpenSSL cannot write PEM: " << actors::openssl_error());
  char* data = nullptr;
  const long n = BIO_get_mem_data(b.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

// Writes a new file (never over an old one) with permissions `mode`.
void write_new(const std::string& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, mode);
  COG_REQUIRE(fd >= 0, "cannot create '" << path << "': " << std::strerror(errno));
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  COG_REQUIRE(ok, "cannot write '" << path << "'");
}

}  // namespace

int cmd_cluster(int argc, char** argv) {
  Args args(argc, argv, 2, "cluster");
  const auto& pos = args.positional();
  COG_REQUIRE(pos.size() == 2 && pos[0] == "init", "usage: cog cluster init DIR [--rack FILE] [--days N]");
  const std::string dir = pos[1];
  const long days = args.get_int("days", 3650);
  COG_REQUIRE(days > 0 && days <= 36500, "--days takes 1..36500");
  std::string cluster = "cog";
  std::vector<std::string> names;
  if (args.has("rack")) {
    const auto rack = actors::load_rack(args.get("rack", ""));
    if (!rack.name().empty()) cluster = rack.name();
    for (const auto& n : rack.nodes()) names.push_back(n.name());
  } else {
    names.push_back("node");
  }
  for (const auto& n : names)
    COG_REQUIRE(n != "ca" && n != "client" && n.find('/') == std::string::npos && n[0] != '.',
                "node name '" << n << "' cannot name a certificate file (ca, client, '/', leading '.')");
  // Everything is checked before anything is written.
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    COG_REQUIRE(fs::is_directory(dir, ec), "'" << dir << "' exists and is not a directory");
    COG_REQUIRE(!fs::exists(fs::path(dir) / "ca.pem", ec), "'" << dir << "' holds a cluster already (ca.pem); nothing changed");
  } else {
    fs::create_directories(dir, ec);
    COG_REQUIRE(!ec, "cannot create '" << dir << "': " << ec.message());
    fs::permissions(dir, fs::perms::owner_all, ec);
  }
  std::vector<std::string> files = {"ca.key", "ca.pem", "client.key", "client.pem"};
  for (const auto& n : names) files.insert(files.end(), {n + ".key", n + ".pem"});
  for (const auto& f : files)
    COG_REQUIRE(!fs::exists(fs::path(dir) / f, ec), "'" << dir << "' holds " << f << " already; nothing changed");
  const auto ca_key = new_key();
  const auto ca = make_cert(cluster, cluster + " cluster CA", ca_key.get(), nullptr, nullptr, days);
  auto key_pem = [](EVP_PKEY* k) {
    return pem_of([&](BIO* b) { return PEM_write_bio_PrivateKey(b, k, nullptr, nullptr, 0, nullptr, nullptr); });
  };
  auto cert_pem = [](X509* c) { return pem_of([&](BIO* b) { return PEM_write_bio_X509(b, c); }); };
  write_new(dir + "/ca.key", key_pem(ca_key.get()), 0600);
  write_new(dir + "/ca.pem", cert_pem(ca.get()), 0644);
  names.push_back("client");
  for (const auto& n : names) {
    const auto k = new_key();
    const auto c = make_cert(cluster, n, k.get(), ca.get(), ca_key.get(), days);
    write_new(dir + "/" + n + ".key", key_pem(k.get()), 0600);
    write_new(dir + "/" + n + ".pem", cert_pem(c.get()), 0644);
  }
  for (const auto& n : names) actors::load_tls(dir, n);  // each identity verifies against the CA
  std::cout << "cluster " << cluster << " in " << dir << ": CA and " << names.size() - 1 << " node certificate"
            << (names.size() == 2 ? "" : "s") << " + client" << std::endl;
  return 0;
}

}  // namespace cog::apps
