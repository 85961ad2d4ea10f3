#include "pamet/serialize.hpp"

#include <cmath>
#include <cstring>

#include "common/check.hpp"
#include "common/hash.hpp"
#include "pamet/serialize_io.hpp"

namespace cog::pamet {

using namespace serial;

namespace {

void put(Writer& w, const MoverModel& m) {
  w.str(m.mover); w.str(m.state); w.vec(m.m); w.vec(m.r2); w.bits(m.axes);
}
MoverModel get_mover(Reader& r) {
  MoverModel m;
  m.mover = r.str(); m.state = r.str(); m.m = r.vec(); m.r2 = r.vec(); m.axes = r.bits();
  return m;
}
void put(Writer& w, const ActionModel& m) {
  w.u8(static_cast<std::uint8_t>(m.kind)); w.str(m.state); w.str(m.goal_state); w.bits(m.axes); w.vec(m.area);
  w.gauss(m.rewarded); w.gauss(m.unrewarded); w.u32(m.merges);
}
ActionModel get_action(Reader& r) {
  ActionModel m;
  const std::uint8_t k = r.u8();
  COG_REQUIRE(k <= 1, "model bytes: unknown action kind");
  m.kind = static_cast<ActionKind>(k);
  m.state = r.str(); m.goal_state = r.str(); m.axes = r.bits(); m.area = r.vec();
  m.rewarded = r.gauss(); m.unrewarded = r.gauss(); m.merges = r.u32();
  validate(m);
  return m;
}
void put(Writer& w, const TriggerModel& m) {
  w.u8(static_cast<std::uint8_t>(m.basis)); w.str(m.stimulus); w.str(m.actor); w.bits(m.axes); w.vec(m.area);
  w.gauss(m.stimulus_g); w.gauss(m.background_g); w.f64(m.p_t); w.f64(m.lag_s); w.u32(m.merges);
}
TriggerModel get_trigger(Reader& r) {
  TriggerModel m;
  const std::uint8_t b = r.u8();
  COG_REQUIRE(b <= 1, "model bytes: unknown trigger basis");
  m.basis = static_cast<TriggerBasis>(b);
  m.stimulus = r.str(); m.actor = r.str(); m.axes = r.bits(); m.area = r.vec();
  m.stimulus_g = r.gauss(); m.background_g = r.gauss(); m.p_t = r.f64(); m.lag_s = r.f64(); m.merges = r.u32();
  validate(m);
  return m;
}
void put_ids(Writer& w, const std::vector<std::uint32_t>& ids, std::uint32_t next) {
  w.u32(static_cast<std::uint32_t>(ids.size()));
  for (auto id : ids) w.u32(id);
  w.u32(next);
}
void get_ids(Reader& r, std::size_t n_models, std::vector<std::uint32_t>& ids, std::uint32_t& next) {
  const std::uint32_t n = r.count(4);
  COG_REQUIRE(n == n_models, "model bytes: id count does not match model count");
  ids.resize(n);
  for (auto& id : ids) {
    id = r.u32();
  }
  next = r.u32();
  for (auto id : ids) COG_REQUIRE(id < next, "model bytes: id not below next id");
}

}  // namespace

ModelTag peek_tag(std::string_view bytes) {
  ModelTag t;
  open(bytes, &t);
  return t;
}

std::string to_bytes(const MoverModel& m) {
  validate(m);
  Writer w;
  put(w, m);
  return w.finish(ModelTag::kMoverModel);
}
std::string to_bytes(const ActionModel& m) {
  validate(m);
  Writer w;
  put(w, m);
  return w.finish(ModelTag::kActionModel);
}
std::string to_bytes(const TriggerModel& m) {
  validate(m);
  Writer w;
  put(w, m);
  return w.finish(ModelTag::kTriggerModel);
}
std::string to_bytes(const LooseTransform& t) {
  validate(t);
  Writer w;
  w.u32(static_cast<std::uint32_t>(t.joints)); w.u32(static_cast<std::uint32_t>(t.outputs)); w.vec(t.w);
  return w.finish(ModelTag::kLooseTransform);
}
std::string to_bytes(const ActionModellerState& s) {
  Writer w;
  w.u32(static_cast<std::uint32_t>(s.models.size()));
  for (const auto& m : s.models) { validate(m); put(w, m); }
  put_ids(w, s.ids, s.next_id);
  return w.finish(ModelTag::kActionModellerState);
}
std::string to_bytes(const TriggerModellerState& s) {
  Writer w;
  w.u32(static_cast<std::uint32_t>(s.models.size()));
  for (const auto& m : s.models) { validate(m); put(w, m); }
  put_ids(w, s.ids, s.next_id);
  return w.finish(ModelTag::kTriggerModellerState);
}
std::string to_bytes(const MoverGroupState& s) {
  Writer w;
  w.vec(s.external_s);
  w.u32(static_cast<std::uint32_t>(s.active + 1));
  w.u8(s.spontaneous ? 1 : 0);
  w.f64(s.level); w.f64(s.remaining_s); w.f64(s.rate_scale);
  return w.finish(ModelTag::kMoverGroupState);
}

std::string to_bytes(const ActorState& s) {
  Writer w;
  w.f64(s.created_t); w.u8(s.proven); w.u8(s.pursuing); w.f64(s.pursuit_start_t); w.u8(s.external_prev);
  w.u8(s.expired);
  return w.finish(ModelTag::kActorState);
}
std::string to_bytes(const TriggerState& s) {
  validate(s.background, "trigger state background");
  Writer w;
  w.gauss(s.background);
  return w.finish(ModelTag::kTriggerState);
}

MoverModel mover_model_from_bytes(std::string_view bytes) {
  return decode<MoverModel>(bytes, ModelTag::kMoverModel, "mover model", [](Reader& r) {
    MoverModel m = get_mover(r);
    validate(m);
    return m;
  });
}
ActionModel action_model_from_bytes(std::string_view bytes) {
  return decode<ActionModel>(bytes, ModelTag::kActionModel, "action model", get_action);
}
TriggerModel trigger_model_from_bytes(std::string_view bytes) {
  return decode<TriggerModel>(bytes, ModelTag::kTriggerModel, "trigger model", get_trigger);
}
LooseTransform loose_transform_from_bytes(std::string_view bytes) {
  return decode<LooseTransform>(bytes, ModelTag::kLooseTransform, "loose transform", [](Reader& r) {
    LooseTransform t;
    t.joints = r.u32(); t.outputs = r.u32(); t.w = r.vec();
    validate(t);
    return t;
  });
}
ActionModellerState action_modeller_state_from_bytes(std::string_view bytes) {
  return decode<ActionModellerState>(bytes, ModelTag::kActionModellerState, "action modeller state", [](Reader& r) {
    ActionModellerState s;
    const std::uint32_t n = r.count(1);
    for (std::uint32_t i = 0; i < n; ++i) s.models.push_back(get_action(r));
    get_ids(r, s.models.size(), s.ids, s.next_id);
    return s;
  });
}
TriggerModellerState trigger_modeller_state_from_bytes(std::string_view bytes) {
  return decode<TriggerModellerState>(bytes, ModelTag::kTriggerModellerState, "trigger modeller state", [](Reader& r) {
    TriggerModellerState s;
    const std::uint32_t n = r.count(1);
    for (std::uint32_t i = 0; i < n; ++i) s.models.push_back(get_trigger(r));
    get_ids(r, s.models.size(), s.ids, s.next_id);
    return s;
  });
}
MoverGroupState mover_group_state_from_bytes(std::string_view bytes) {
  return decode<MoverGroupState>(bytes, ModelTag::kMoverGroupState, "mover group state", [](Reader& r) {
    MoverGroupState s;
    s.external_s = r.vec();
    const std::uint32_t a = r.u32();
    COG_REQUIRE(a <= s.external_s.size(), "model bytes: active mover out of range");
    s.active = static_cast<int>(a) - 1;
    const std::uint8_t sp = r.u8();
    COG_REQUIRE(sp <= 1, "model bytes: bad flag value");
    s.spontaneous = sp == 1;
    s.level = r.f64(); s.remaining_s = r.f64(); s.rate_scale = r.f64();
    COG_REQUIRE(std::isfinite(s.level) && std::isfinite(s.remaining_s), "model bytes: non-finite mover state");
    COG_REQUIRE(std::isfinite(s.rate_scale) && s.rate_scale >= 0 && s.rate_scale <= 1, "model bytes: bad rate_scale");
    for (double e : s.external_s) COG_REQUIRE(std::isfinite(e) && e >= 0, "model bytes: bad external time");
    return s;
  });
}

ActorState actor_state_from_bytes(std::string_view bytes) {
  return decode<ActorState>(bytes, ModelTag::kActorState, "actor state", [](Reader& r) {
    auto flag = [&r] {
      const std::uint8_t v = r.u8();
      COG_REQUIRE(v <= 1, "model bytes: bad flag value");
      return v == 1;
    };
    ActorState s;
    s.created_t = r.f64(); s.proven = flag(); s.pursuing = flag(); s.pursuit_start_t = r.f64();
    s.external_prev = flag(); s.expired = flag();
    COG_REQUIRE(std::isfinite(s.created_t) && std::isfinite(s.pursuit_start_t), "model bytes: non-finite actor times");
    return s;
  });
}

TriggerState trigger_state_from_bytes(std::string_view bytes) {
  return decode<TriggerState>(bytes, ModelTag::kTriggerState, "trigger state", [](Reader& r) {
    TriggerState s{r.gauss()};
    validate(s.background, "trigger state background");
    return s;
  });
}

}  // namespace cog::pamet
