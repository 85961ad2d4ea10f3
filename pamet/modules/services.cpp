#include "pamet/modules/services.hpp"

#include <cmath>

#include "actors/runtime.hpp"
#include "common/check.hpp"

namespace cog::pamet {

void SpawnService::spawn(const std::string& kind, const std::string& name,
                         const std::map<std::string, std::string>& params) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::SPAWN);
  r.set_module(name);
  r.mutable_spec()->set_kind(kind);
  r.mutable_spec()->set_name(name);
  for (const auto& [k, v] : params) (*r.mutable_spec()->mutable_params())[k] = v;
  pending.push_back(std::move(r));
}

void SpawnService::connect(const std::string& src, const std::string& dst) {
  const auto [sm, sp] = actors::split_port_ref(src);
  const auto [dm, dp] = actors::split_port_ref(dst);
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::CONNECT);
  auto* c = r.mutable_connection();
  c->set_src_module(sm);
  c->set_src_port(sp);
  c->set_dst_module(dm);
  c->set_dst_port(dp);
  pending.push_back(std::move(r));
}

void SpawnService::exit(const std::string& module) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::EXIT);
  r.set_module(module);
  pending.push_back(std::move(r));
}

std::size_t drain_spawns(actors::Runtime& rt, SpawnService& svc) {
  std::size_t n = 0;
  while (!svc.pending.empty()) {
    auto batch = std::move(svc.pending);
    svc.pending.clear();
    for (const auto& req : batch) {
      const auto reply = rt.control(req);
      ++n;
      ++svc.applied;
      if (!reply.ok()) {
        std::string what = req.op() == msg::ControlRequest::CONNECT
                               ? req.connection().src_module() + ":" + req.connection().src_port() + " -> " +
                                     req.connection().dst_module() + ":" + req.connection().dst_port()
                               : req.module();
        svc.errors.push_back(msg::ControlRequest::Op_Name(req.op()) + " " + what + ": " + reply.error());
      }
    }
  }
  return n;
}

void advance_with_spawns(actors::Runtime& rt, SpawnService& svc, double seconds, double chunk_s, double tick_s) {
  COG_REQUIRE(seconds >= 0 && chunk_s > 0 && tick_s > 0, "advance_with_spawns: bad durations");
  const auto chunks = static_cast<long long>(std::llround(seconds / chunk_s));
  for (long long i = 0; i < chunks; ++i) {
    rt.advance(chunk_s, tick_s);
    drain_spawns(rt, svc);
  }
}

std::string to_hex(const std::string& bytes) {
  static const char* d = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (unsigned char c : bytes) {
    s.push_back(d[c >> 4]);
    s.push_back(d[c & 15]);
  }
  return s;
}

std::string from_hex(const std::string& hex) {
  COG_REQUIRE(hex.size() % 2 == 0, "hex string of odd length " << hex.size());
  auto val = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    COG_REQUIRE(false, "not a hex digit: '" << c << "'");
    return 0;
  };
  std::string out(hex.size() / 2, '\0');
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<char>(val(hex[2 * i]) << 4 | val(hex[2 * i + 1]));
  return out;
}

}  // namespace cog::pamet
