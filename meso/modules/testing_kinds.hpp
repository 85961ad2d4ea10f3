#pragma once
// Test-only module kinds for driving modules through real ports in a deterministic
// Runtime (header-only; used by the tests of meso/modules and devices/modules).
//   "test/source"  params channel=NAME type=MSG dim=N rate=HZ: each tick emits on OUT
//                  what the Source service `NAME` makes for robot time t (nothing if empty)
//   "test/sink"    params channel=NAME type=MSG dim=N: records every message on IN (with
//                  its arrival time) into the Sink service `NAME`
// The test puts the Source / Sink objects into rt.services() before spawning.
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "actors/module_kind.hpp"

namespace cog::meso::testing {

/// What a test/source sends: make(t) → a payload, or nothing for silence.
struct Source {
  std::function<std::optional<actors::Payload>(double t)> make;
};

/// What a test/sink heard: (arrival time s, payload), in order.
struct Sink {
  std::vector<std::pair<double, actors::Payload>> got;
  const actors::Payload* last() const { return got.empty() ? nullptr : &got.back().second; }
};

inline void register_testing_kinds(actors::KindRegistry& reg) {
  using namespace cog::actors;
  class SourceBody : public Body {
   public:
    void start(BodyContext& ctx) override {
      src_ = ctx.services().get<Source>(param_string(ctx.spec(), "channel", ""));
    }
    void on_tick(BodyContext& ctx) override {
      if (!src_->make) return;
      if (auto p = src_->make(ctx.now())) ctx.emit(std::size_t{0}, std::move(*p));
    }
    std::shared_ptr<Source> src_;
  };
  class SinkBody : public Body {
   public:
    void start(BodyContext& ctx) override { sink_ = ctx.services().get<Sink>(param_string(ctx.spec(), "channel", "")); }
    void on_input(BodyContext& ctx, std::size_t port) override { sink_->got.emplace_back(ctx.now(), ctx.take(port)); }
    std::shared_ptr<Sink> sink_;
  };
  auto type = [](const msg::ModuleSpec& s) {
    return type_of(param_string(s, "type", "cog.msg.Vector"), static_cast<std::uint32_t>(param_int(s, "dim", 0)));
  };
  reg.add(ModuleKind{"test/source", "test: emits what a Source service makes",
                     [type](const msg::ModuleSpec& s) {
                       ModuleDecl d;
                       d.ports.push_back(outport("OUT", type(s)));
                       d.rate_hz = param_double(s, "rate", 50);
                       return d;
                     },
                     [](const msg::ModuleSpec&) -> std::unique_ptr<Body> { return std::make_unique<SourceBody>(); }});
  reg.add(ModuleKind{"test/sink", "test: records what arrives into a Sink service",
                     [type](const msg::ModuleSpec& s) {
                       ModuleDecl d;
                       d.ports.push_back(inport("IN", type(s)));
                       return d;
                     },
                     [](const msg::ModuleSpec&) -> std::unique_ptr<Body> { return std::make_unique<SinkBody>(); }});
}

}  // namespace cog::meso::testing
