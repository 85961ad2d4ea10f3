#pragma once
// Shared harness of pamet's module tests: a deterministic Runtime (virtual time, CAF's
// test_coordinator) that watches the model registry in sok space, and small test kinds.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"
#include "pamet/modules/kinds.hpp"
#include "pamet/modules/registry.hpp"

namespace cog::pamet::testing {

/// Sends an Activation (or a VelocityDrive of dim= values a, −a, −a, …) a at 50 Hz while
/// from <= t < until. Kind "test/source".
class SourceBody : public actors::Body {
 public:
  explicit SourceBody(const msg::ModuleSpec& s)
      : a_(actors::param_double(s, "a", 1.0)), from_(actors::param_double(s, "from", 0)),
        until_(actors::param_double(s, "until", 1e9)), dim_(actors::param_int(s, "dim", 0)) {}
  void on_tick(actors::BodyContext& ctx) override {
    const double t = ctx.now();
    if (t < from_ - 1e-9 || t >= until_ - 1e-9) return;
    if (dim_ == 0) {
      msg::Activation m;
      m.set_t(t);
      m.set_a(a_);
      ctx.emit("OUT", actors::make_payload(std::move(m)));
    } else {
      msg::VelocityDrive m;
      m.set_t(t);
      for (long i = 0; i < dim_; ++i) m.add_v(i == 0 ? a_ : -a_);
      ctx.emit("OUT", actors::make_payload(std::move(m)));
    }
  }
  double a_, from_, until_;
  long dim_;
};

/// Adds "test/source" (above) to r.
inline void add_source_kind(actors::KindRegistry& r) {
  r.add({"test/source", "activation source",
         [](const msg::ModuleSpec& s) {
           actors::ModuleDecl d;
           const long dim = actors::param_int(s, "dim", 0);
           d.ports.push_back(actors::outport(
               "OUT", dim ? actors::type_of("cog.msg.VelocityDrive", static_cast<std::uint32_t>(dim))
                          : actors::type_of("cog.msg.Activation")));
           d.rate_hz = 50;
           return d;
         },
         [](const msg::ModuleSpec& s) { return std::make_unique<SourceBody>(s); }});
}

/// A msg::Vector payload at time t.
inline actors::Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

/// A deterministic Runtime named "pamet" and the model registry as read from its sok
/// space while it runs (advance()).
struct Fixture {
  actors::Runtime rt;
  ModelRegistry reg;  // kept over the run by advance()
  Fixture(std::uint64_t seed, const actors::KindRegistry& kinds) : rt(opts(seed), kinds) {}
  /// Advances robot time, reading the registry every chunk_s.
  void advance(double seconds, double chunk_s = 0.5, double tick_s = 0.005) {
    advance_watching(rt, reg, seconds, chunk_s, tick_s);
  }
  /// Every status line that reports refused control-plane requests ("" items: none).
  std::vector<std::string> refusals() {
    std::vector<std::string> out;
    const auto listing = rt.ls();
    for (const auto& m : listing.modules())
      if (m.status().find("requests refused") != std::string::npos) out.push_back(m.spec().name() + ": " + m.status());
    return out;
  }
  static actors::RuntimeOptions opts(std::uint64_t seed) {
    actors::RuntimeOptions o;
    o.node_name = "pamet";
    o.seed = seed;
    o.deterministic = true;
    return o;
  }
  void ok(const msg::ControlReply& r) { ASSERT_TRUE(r.ok()) << r.error(); }
};

}  // namespace cog::pamet::testing
