#include "pamet/serialize.hpp"

#include <algorithm>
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

void put(Writer& w, const ActorState& s) {
  w.f64(s.created_t); w.u8(s.proven); w.u8(s.pursuing); w.f64(s.pursuit_start_t); w.u8(s.external_prev);
  w.u8(s.expired);
}
bool get_flag(Reader& r) {
  const std::uint8_t v = r.u8();
  COG_REQUIRE(v <= 1, "model bytes: bad flag value");
  return v == 1;
}
ActorState get_actor_state(Reader& r) {
  ActorState s;
  s.created_t = r.f64(); s.proven = get_flag(r); s.pursuing = get_flag(r); s.pursuit_start_t = r.f64();
  s.external_prev = get_flag(r); s.expired = get_flag(r);
  COG_REQUIRE(std::isfinite(s.created_t) && std::isfinite(s.pursuit_start_t), "model bytes: non-finite actor times");
  return s;
}
double get_time(Reader& r) {
  const double t = r.f64();
  COG_REQUIRE(std::isfinite(t), "model bytes: non-finite time");
  return t;
}

}  // namespace

bool tagged(std::string_view bytes, ModelTag tag) {
  return bytes.size() >= 18 && std::memcmp(bytes.data(), kMagic, 4) == 0 && static_cast<std::uint8_t>(bytes[4]) == static_cast<std::uint8_t>(tag);
}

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
  put(w, s);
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
  return decode<ActorState>(bytes, ModelTag::kActorState, "actor state", get_actor_state);
}

TriggerState trigger_state_from_bytes(std::string_view bytes) {
  return decode<TriggerState>(bytes, ModelTag::kTriggerState, "trigger state", [](Reader& r) {
    TriggerState s{r.gauss()};
    validate(s.background, "trigger state background");
    return s;
  });
}

std::string to_bytes(const MoverModellerRecord& rec) {
  Writer w;
  w.u8(rec.model.has_value());
  if (rec.model) {
    validate(*rec.model);
    put(w, *rec.model);
  }
  w.u8(rec.gave_up);
  w.u32(static_cast<std::uint32_t>(std::max(0, rec.batches)));
  w.vec(rec.r2);
  w.f64(rec.found_t);
  COG_REQUIRE(rec.fit_a.size() == rec.fit_v.size(), "mover modeller record: one velocity row per activation");
  w.vec(rec.fit_a);
  for (const auto& v : rec.fit_v) w.vec(v);
  return w.finish(ModelTag::kMoverModellerRecord);
}
MoverModellerRecord mover_modeller_record_from_bytes(std::string_view bytes) {
  return decode<MoverModellerRecord>(bytes, ModelTag::kMoverModellerRecord, "mover modeller record", [](Reader& r) {
    MoverModellerRecord rec;
    if (get_flag(r)) {
      rec.model = get_mover(r);
      validate(*rec.model);
    }
    rec.gave_up = get_flag(r);
    rec.batches = static_cast<int>(r.u32());
    rec.r2 = r.vec();
    rec.found_t = get_time(r);
    rec.fit_a = r.vec();
    for (std::size_t i = 0; i < rec.fit_a.size(); ++i) rec.fit_v.push_back(r.vec());
    return rec;
  });
}

std::string to_bytes(const ActorRecord& rec) {
  validate(rec.model);
  Writer w;
  put(w, rec.model);
  w.u64(rec.version);
  put(w, rec.state);
  w.u32(static_cast<std::uint32_t>(std::max(0, rec.activations)));
  w.u8(rec.active);
  w.f64(rec.onset_t);
  w.f64(rec.end_t);
  return w.finish(ModelTag::kActorRecord);
}
ActorRecord actor_record_from_bytes(std::string_view bytes) {
  return decode<ActorRecord>(bytes, ModelTag::kActorRecord, "actor record", [](Reader& r) {
    ActorRecord rec;
    rec.model = get_action(r);
    rec.version = r.u64();
    rec.state = get_actor_state(r);
    rec.activations = static_cast<int>(r.u32());
    rec.active = get_flag(r);
    rec.onset_t = get_time(r);
    rec.end_t = get_time(r);
    return rec;
  });
}

std::string to_bytes(const TriggerRecord& rec) {
  validate(rec.model);
  validate(rec.state.background, "trigger state background");
  Writer w;
  put(w, rec.model);
  w.u64(rec.version);
  w.gauss(rec.state.background);
  w.u32(static_cast<std::uint32_t>(std::max(0, rec.firings)));
  w.u8(rec.bounded);
  return w.finish(ModelTag::kTriggerRecord);
}
TriggerRecord trigger_record_from_bytes(std::string_view bytes) {
  return decode<TriggerRecord>(bytes, ModelTag::kTriggerRecord, "trigger record", [](Reader& r) {
    TriggerRecord rec;
    rec.model = get_trigger(r);
    rec.version = r.u64();
    rec.state.background = r.gauss();
    validate(rec.state.background, "trigger state background");
    rec.firings = static_cast<int>(r.u32());
    rec.bounded = get_flag(r);
    return rec;
  });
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
