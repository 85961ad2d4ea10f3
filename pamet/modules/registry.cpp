#include "pamet/modules/registry.hpp"

#include <algorithm>
#include <set>

#include "actors/module_kind.hpp"
#include "actors/runtime.hpp"
#include "common/check.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

using actors::param_list;
using actors::param_string;

// A record's bytes, decoded (through the cache when there is one: the length and the
// trailing checksum identify bytes seen before).
template <class R, class Decode>
std::shared_ptr<const R> decoded(const std::string& module, const std::string& bytes, RecordCache::Entries<R>* cache,
                                 Decode decode) {
  if (!cache) return std::make_shared<const R>(decode(bytes));
  const auto id = std::to_string(bytes.size()) + ":" + (bytes.size() >= 8 ? bytes.substr(bytes.size() - 8) : bytes);
  auto it = cache->find(module);
  if (it == cache->end() || it->second.first != id)
    it = cache->insert_or_assign(module, std::make_pair(id, std::make_shared<const R>(decode(bytes)))).first;
  return it->second.second;
}

void read_mover_modeller(const msg::ModuleInfo& m, const std::string& pm, ModelRegistry& reg, RecordCache* cache) {
  const auto& s = m.spec();
  const auto record = pm.empty()
                          ? std::make_shared<const MoverModellerRecord>()
                          : decoded(s.name(), pm, cache ? &cache->movers : nullptr, mover_modeller_record_from_bytes);
  const auto& rec = *record;
  auto& d = reg.mover_diag[s.name()];
  d.mover = param_string(s, "mover", "");
  d.state_ref = param_string(s, "state", "");
  d.r2 = rec.r2;
  d.record = record;
  d.batches = rec.batches;
  d.gave_up = rec.gave_up;
  d.found = rec.model.has_value();
  d.found_t = rec.found_t;
  if (rec.model) reg.movers[s.name()] = RegisteredMover{*rec.model, s.name(), param_string(s, "mover_module", ""), d.state_ref};
}

void read_controller(const msg::ModuleInfo& m, ModelRegistry& reg) {
  const auto& s = m.spec();
  ModelRegistry::Controller c;
  c.state_ref = param_string(s, "state", "");
  c.movers = param_list(s, "movers", "");
  for (const auto& h : param_list(s, "models", "")) {
    const auto model = mover_model_from_bytes(from_hex(h));
    if (c.axes.size() < model.axes.size()) c.axes.resize(model.axes.size(), false);
    for (std::size_t a = 0; a < model.axes.size(); ++a) c.axes[a] = c.axes[a] || model.axes[a];
  }
  reg.controllers[s.name()] = std::move(c);
}

// The module a connection from `module`:`port` goes to ("" when none).
std::string fed_by(const msg::ModuleInfo& m, const std::string& port) {
  for (const auto& c : m.connections())
    if (c.src_module() == m.spec().name() && c.src_port() == port) return c.dst_module();
  return {};
}

void read_actor(const msg::ModuleInfo& m, const std::string& pm, ModelRegistry& reg, RecordCache* cache) {
  const auto& s = m.spec();
  ModelRegistry::Actor a;
  if (!pm.empty() && tagged(pm, ModelTag::kActorRecord)) {
    const auto held = decoded(s.name(), pm, cache ? &cache->actors : nullptr, actor_record_from_bytes);
    const auto& rec = *held;
    a.model = rec.model;
    a.version = rec.version;
    a.active = rec.active && !rec.state.expired;
    a.onset_t = rec.onset_t;
    a.end_t = rec.end_t;
    a.activations = rec.activations;
    a.expired = rec.state.expired;
  } else {  // not yet saved (or an older checkpoint's bare ActorState): the spawn's model
    a.model = action_model_from_bytes(from_hex(param_string(s, "model", "")));
  }
  a.state_ref = param_string(s, "state", a.model.state);
  a.goal_ref = a.model.goal_state;
  const auto driven = fed_by(m, "VEL.out");
  a.controller = driven.empty() ? param_string(s, "controller", "") : driven;
  reg.actors[s.name()] = std::move(a);
}

void read_trigger(const msg::ModuleInfo& m, const std::string& pm, ModelRegistry& reg, RecordCache* cache) {
  const auto& s = m.spec();
  ModelRegistry::Trigger t;
  if (!pm.empty() && tagged(pm, ModelTag::kTriggerRecord)) {
    const auto held = decoded(s.name(), pm, cache ? &cache->triggers : nullptr, trigger_record_from_bytes);
    const auto& rec = *held;
    t.model = rec.model;
    t.version = rec.version;
    t.firings = rec.firings;
    t.bounded = rec.bounded;
  } else {
    t.model = trigger_model_from_bytes(from_hex(param_string(s, "model", "")));
    t.bounded = param_string(s, "bounded", "0") == "1";
  }
  t.stimulus_ref = t.model.stimulus;
  t.actor = t.model.actor;
  reg.triggers[s.name()] = std::move(t);
}

void read_transform_modeller(const msg::ModuleInfo& m, const std::string& pm, ModelRegistry& reg, RecordCache* cache) {
  const auto& s = m.spec();
  auto& d = reg.transform_diag[s.name()];
  d.x_ref = param_string(s, "x", "");
  d.y_ref = param_string(s, "y", "");
  reg.transform_modelled.insert(d.x_ref + "|" + d.y_ref);
  if (pm.empty() || !tagged(pm, ModelTag::kTransformModellerRecord)) return;
  const auto rec = decoded(s.name(), pm, cache ? &cache->transform_modellers : nullptr,
                           transform_modeller_record_from_bytes);
  d.batches = rec->batches;
  d.found = rec->found;
  d.gave_up = rec->gave_up;
  d.held_out_gain = rec->held_out_gain;
  d.share = rec->em ? rec->em->share : 0;
  d.transformer = rec->transformer;
}

void read_transformer(const msg::ModuleInfo& m, const std::string& pm, ModelRegistry& reg, RecordCache* cache) {
  const auto& s = m.spec();
  ModelRegistry::Transformer t;
  if (!pm.empty() && tagged(pm, ModelTag::kTransformerRecord)) {
    const auto rec = decoded(s.name(), pm, cache ? &cache->transformers : nullptr, transformer_record_from_bytes);
    t.model = std::shared_ptr<const TransformEmState>(rec, &rec->model);
    t.version = rec->version;
    t.found_t = rec->found_t;
  } else {  // not yet saved: the spawn's model
    t.model = std::make_shared<const TransformEmState>(transform_em_state_from_bytes(from_hex(param_string(s, "model", ""))));
    t.found_t = actors::param_double(s, "found_t", -1);
  }
  t.x_ref = param_string(s, "x", "");
  t.y_ref = param_string(s, "y", "");
  t.controller = fed_by(m, "VEL.out");
  reg.transformers[s.name()] = std::move(t);
}

}  // namespace

msg::ControlRequest find_request(const std::string& prefix) {
  msg::ControlRequest r;
  r.set_op(msg::ControlRequest::FIND);
  r.set_module(prefix);
  r.set_with_params(true);
  return r;
}

msg::ControlRequest find_request(const std::string& prefix, const RecordCache& cache) {
  auto r = find_request(prefix);
  for (const auto& [module, held] : cache.memory) (*r.mutable_known_params())[module] = held.first;
  return r;
}

namespace {

// The parameter memory of `m`: the reply's, or (left out as unchanged) the copy the cache
// holds of that version; a changed one is kept in the cache for the next reading.
const std::string& memory_of(const msg::ModuleInfo& m, RecordCache* cache) {
  if (!cache) return m.param_memory();
  const auto& name = m.spec().name();
  if (m.param_memory_unchanged()) {
    const auto it = cache->memory.find(name);
    COG_REQUIRE(it != cache->memory.end() && it->second.first == m.param_version(),
                "parameter memory left out as unchanged, but this reader holds no copy of version " << m.param_version());
    return it->second.second;
  }
  if (m.param_version() == 0 || m.param_memory().empty()) {
    cache->memory.erase(name);
    return m.param_memory();
  }
  auto& held = cache->memory[name];
  held = {m.param_version(), m.param_memory()};
  return held.second;
}

}  // namespace

ModelRegistry registry_of(const msg::ControlReply& find, std::vector<std::string>* problems, RecordCache* cache) {
  ModelRegistry reg;
  std::set<std::string> present;
  for (const auto& m : find.modules()) {
    const auto& s = m.spec();
    const auto& kind = s.kind();
    present.insert(s.name());
    try {
      const std::string& pm = memory_of(m, cache);
      if (kind == "pamet/mover-modeller") read_mover_modeller(m, pm, reg, cache);
      else if (kind == "pamet/controller") read_controller(m, reg);
      else if (kind == "pamet/actor") read_actor(m, pm, reg, cache);
      else if (kind == "pamet/trigger") read_trigger(m, pm, reg, cache);
      else if (kind == "pamet/transform-modeller") read_transform_modeller(m, pm, reg, cache);
      else if (kind == "pamet/transformer") read_transformer(m, pm, reg, cache);
      else if (kind == "pamet/action-modeller") {
        const auto state = param_string(s, "state", ""), goal = param_string(s, "goal", "");
        if (goal.empty()) reg.action_modelled_states.insert(state);
        else reg.action_modelled_pairs.insert(state + "|" + goal);
      } else if (kind == "pamet/trigger-modeller") {
        reg.trigger_modelled.insert(param_string(s, "actor", "") + "|" + param_string(s, "stimulus", ""));
      } else {
        continue;
      }
      reg.born[s.name()] = s.start_time();
    } catch (const std::exception& e) {
      if (problems) problems->push_back(s.name() + ": " + e.what());
    }
  }
  if (cache && find.text().empty())  // a whole answer: the copies of modules that left go
    for (auto it = cache->memory.begin(); it != cache->memory.end();)
      it = present.count(it->first) ? std::next(it) : cache->memory.erase(it);
  return reg;
}

void observe(ModelRegistry& kept, const ModelRegistry& now, double t) {
  auto born = [&](const std::string& n) {
    const auto it = now.born.find(n);
    return it == now.born.end() ? t : it->second;
  };
  // Mover modellers: a model found is logged when it was found; one that left sok space
  // without a model gave up, and keeps its last diagnostics.
  for (const auto& [n, d] : now.mover_diag) {
    const auto old = kept.mover_diag.find(n);
    if (d.found && (old == kept.mover_diag.end() || !old->second.found))
      kept.log(d.found_t >= 0 ? d.found_t : t, "mover-model", n, d.mover + " on " + d.state_ref);
    kept.mover_diag[n] = d;
  }
  for (auto& [n, d] : kept.mover_diag)
    if (!now.mover_diag.count(n) && !d.found && !d.gave_up) {
      d.gave_up = true;
      kept.log(t, "mover-gave-up", n, d.mover + " on " + d.state_ref);
    }
  for (const auto& [n, m] : now.movers) kept.movers[n] = m;
  // Controllers: the current ones; the others were retired.
  for (const auto& [n, c] : now.controllers)
    if (!kept.controllers.count(n))
      kept.log(born(n), "controller", n, c.state_ref + " with " + std::to_string(c.movers.size()) + " movers");
  for (const auto& [n, c] : kept.controllers)
    if (!now.controllers.count(n)) kept.log(t, "controller-retired", n);
  kept.controllers = now.controllers;
  // Actors and triggers: new ones, merges (a newer version), and actors that expired.
  for (const auto& [n, a] : now.actors) {
    const auto old = kept.actors.find(n);
    if (old == kept.actors.end())
      kept.log(born(n), "action-model", n, a.goal_ref.empty() ? a.state_ref : a.state_ref + " to " + a.goal_ref);
    else if (a.version > old->second.version)
      kept.log(t, "action-merge", n);
    if (a.expired && (old == kept.actors.end() || !old->second.expired)) kept.log(t, "actor-expired", n);
    kept.actors[n] = a;
  }
  for (auto& [n, a] : kept.actors)
    if (!now.actors.count(n) && !a.expired) {
      a.expired = true;
      a.active = false;
      kept.log(t, "actor-expired", n);
    }
  for (const auto& [n, tr] : now.triggers) {
    const auto old = kept.triggers.find(n);
    if (old == kept.triggers.end())
      kept.log(born(n), "trigger-model", n, tr.stimulus_ref + " -> " + tr.actor);
    else if (tr.version > old->second.version)
      kept.log(t, "trigger-merge", n);
    kept.triggers[n] = tr;
  }
  // Transformers: new ones and refined models; transform modellers that gave up.
  for (const auto& [n, tr] : now.transformers) {
    const auto old = kept.transformers.find(n);
    if (old == kept.transformers.end())
      kept.log(tr.found_t >= 0 ? tr.found_t : born(n), "transform-model", n, tr.x_ref + " -> " + tr.y_ref);
    else if (tr.version > old->second.version)
      kept.log(t, "transform-refined", n);
    kept.transformers[n] = tr;
  }
  for (const auto& [n, d] : now.transform_diag) {
    const auto old = kept.transform_diag.find(n);
    if (d.gave_up && (old == kept.transform_diag.end() || !old->second.gave_up))
      kept.log(t, "transform-gave-up", n, d.x_ref + " -> " + d.y_ref);
    kept.transform_diag[n] = d;
  }
  for (const auto& [n, b] : now.born) kept.born[n] = b;
  kept.action_modelled_states.insert(now.action_modelled_states.begin(), now.action_modelled_states.end());
  kept.action_modelled_pairs.insert(now.action_modelled_pairs.begin(), now.action_modelled_pairs.end());
  kept.trigger_modelled.insert(now.trigger_modelled.begin(), now.trigger_modelled.end());
  kept.transform_modelled.insert(now.transform_modelled.begin(), now.transform_modelled.end());
  std::stable_sort(kept.events.begin(), kept.events.end(), [](const PametEvent& a, const PametEvent& b) { return a.t < b.t; });
}

ModelRegistry read_registry(actors::Runtime& rt, RecordCache* cache) {
  const auto reply = rt.control(cache ? find_request("_", *cache) : find_request());
  actors::require_ok(reply, "reading pamet's registry");
  return registry_of(reply, nullptr, cache);
}

void advance_watching(actors::Runtime& rt, ModelRegistry& kept, double seconds, double chunk_s, double tick_s) {
  COG_REQUIRE(seconds >= 0 && chunk_s > 0 && tick_s > 0, "advance_watching: bad durations");
  const auto chunks = static_cast<long long>(std::llround(seconds / chunk_s));
  RecordCache cache;
  for (long long i = 0; i < chunks; ++i) {
    rt.advance(chunk_s, tick_s);
    observe(kept, read_registry(rt, &cache), rt.now());
  }
}

}  // namespace cog::pamet
