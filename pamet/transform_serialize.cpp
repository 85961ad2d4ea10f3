// Encodings of the transform approximators and the transform EM state (serialize.hpp).
#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "pamet/serialize.hpp"
#include "pamet/serialize_io.hpp"

namespace cog::pamet {

using namespace serial;

namespace {

bool flag(Reader& r) {
  const std::uint8_t v = r.u8();
  COG_REQUIRE(v <= 1, "model bytes: bad flag value");
  return v == 1;
}
std::size_t size_of(Reader& r) { return static_cast<std::size_t>(r.u32()); }
void put_u32(Writer& w, std::size_t v) {
  COG_REQUIRE(v <= 0xffffffffu, "model bytes: count too large to encode");
  w.u32(static_cast<std::uint32_t>(v));
}
void put3(Writer& w, const std::array<double, 3>& a) {
  for (double v : a) w.f64(v);
}
std::array<double, 3> get3(Reader& r) { return {r.f64(), r.f64(), r.f64()}; }
std::vector<double> flatten(const std::vector<std::array<double, 3>>& v) {
  std::vector<double> out;
  for (const auto& a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}
std::vector<std::array<double, 3>> unflatten(const std::vector<double>& v) {
  COG_REQUIRE(v.size() % 3 == 0, "model bytes: 3-vectors expected");
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < v.size(); i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
  return out;
}

void put(Writer& w, const MemoryApprox& a) {
  w.f64(a.params.sigma); w.f64(a.params.cutoff_sigmas); w.vec(a.params.sigma_candidates); put_u32(w, a.params.leaf_size);
  w.u8(is_fitted(a) ? 1 : 0);
  if (!is_fitted(a)) return;
  const SampleSet& s = stored_samples(a);
  w.f64(a.sigma); put_u32(w, s.dx); put_u32(w, s.dy); w.vec(s.x); w.vec(s.y); w.vec(a.w);
}
MemoryApprox get_memory(Reader& r) {
  MemoryParams p;
  p.sigma = r.f64(); p.cutoff_sigmas = r.f64(); p.sigma_candidates = r.vec(); p.leaf_size = size_of(r);
  if (!flag(r)) return make_memory_approx(p);
  const double sigma = r.f64();
  SampleSet s;
  s.dx = size_of(r); s.dy = size_of(r); s.x = r.vec(); s.y = r.vec();
  const auto w = r.vec();
  return memory_from_parts(p, sigma, s, w);
}

void put(Writer& w, const LooseApprox& a) {
  w.f64(a.params.ridge);
  w.u8(a.fitted ? 1 : 0);
  if (!a.fitted) return;
  validate(a.t);
  put_u32(w, a.t.joints); put_u32(w, a.t.outputs); w.vec(a.t.w);
}
LooseApprox get_loose(Reader& r) {
  LooseParams p;
  p.ridge = r.f64();
  LooseApprox a = make_loose_approx(p);
  if (!flag(r)) return a;
  a.t.joints = size_of(r); a.t.outputs = size_of(r); a.t.w = r.vec();
  validate(a.t);
  a.fitted = true;
  return a;
}

void put(Writer& w, const KinematicApprox& a) {
  validate(a);
  const KinematicParams& p = a.params;
  w.vec(flatten(p.axes)); w.u8(static_cast<std::uint8_t>(p.output)); w.f64(p.cx); w.f64(p.cy); w.f64(p.focal_start_px);
  w.u32(static_cast<std::uint32_t>(p.starts)); put_u32(w, p.start_samples);
  w.u32(static_cast<std::uint32_t>(p.start_iterations)); w.u32(static_cast<std::uint32_t>(p.iterations));
  w.u32(static_cast<std::uint32_t>(p.refit_iterations));
  w.f64(p.link_min); w.f64(p.link_max); w.f64(p.distance_min); w.f64(p.distance_max); w.u64(p.seed);
  w.u8(a.fitted ? 1 : 0);
  if (!a.fitted) return;
  w.vec(a.offset); w.vec(flatten(a.link)); put3(w, a.base_rot); put3(w, a.base_pos); w.f64(a.focal); w.f64(a.rms);
}
KinematicApprox get_kinematic(Reader& r) {
  KinematicParams p;
  p.axes = unflatten(r.vec());
  const std::uint8_t o = r.u8();
  COG_REQUIRE(o <= 3, "model bytes: unknown kinematic output kind");
  p.output = static_cast<KinematicOutput>(o);
  p.cx = r.f64(); p.cy = r.f64(); p.focal_start_px = r.f64();
  p.starts = static_cast<int>(r.u32()); p.start_samples = size_of(r);
  p.start_iterations = static_cast<int>(r.u32()); p.iterations = static_cast<int>(r.u32());
  p.refit_iterations = static_cast<int>(r.u32());
  p.link_min = r.f64(); p.link_max = r.f64(); p.distance_min = r.f64(); p.distance_max = r.f64(); p.seed = r.u64();
  KinematicApprox a = make_kinematic_approx(p);
  if (!flag(r)) return a;
  a.offset = r.vec(); a.link = unflatten(r.vec()); a.base_rot = get3(r); a.base_pos = get3(r); a.focal = r.f64();
  a.rms = r.f64();
  a.fitted = true;
  validate(a);
  return a;
}

void put(Writer& w, const Approximator& a) {
  w.u8(static_cast<std::uint8_t>(a.index()));
  std::visit([&](const auto& m) { put(w, m); }, a);
}
Approximator get_approximator(Reader& r) {
  switch (r.u8()) {
    case 0: return get_memory(r);
    case 1: return get_loose(r);
    case 2: return get_kinematic(r);
    default: COG_REQUIRE(false, "model bytes: unknown approximator kind");
  }
  return {};
}

}  // namespace

std::string to_bytes(const Approximator& a) {
  Writer w;
  put(w, a);
  return w.finish(ModelTag::kApproximator);
}

std::string to_bytes(const TransformEmState& s) {
  validate(s);
  Writer w;
  put(w, s.f);
  w.f64(s.share); w.vec(s.noise_var); w.vec(s.box_lo); w.vec(s.box_hi); w.f64(s.anneal_sd);
  w.u32(static_cast<std::uint32_t>(s.iterations)); w.u8(s.converged ? 1 : 0); w.f64(s.log_lik);
  w.u8(s.lik_annealed ? 1 : 0); w.f64(s.gain); w.f64(s.best_log_lik); w.u32(static_cast<std::uint32_t>(s.stalled));
  return w.finish(ModelTag::kTransformEmState);
}

Approximator approximator_from_bytes(std::string_view bytes) {
  return decode<Approximator>(bytes, ModelTag::kApproximator, "approximator", get_approximator);
}

TransformEmState transform_em_state_from_bytes(std::string_view bytes) {
  return decode<TransformEmState>(bytes, ModelTag::kTransformEmState, "transform EM state", [](Reader& r) {
    TransformEmState s;
    s.f = get_approximator(r);
    s.share = r.f64(); s.noise_var = r.vec(); s.box_lo = r.vec(); s.box_hi = r.vec(); s.anneal_sd = r.f64();
    const std::uint32_t it = r.u32();
    COG_REQUIRE(it <= 0x7fffffffu, "model bytes: iteration count out of range");
    s.iterations = static_cast<int>(it);
    s.converged = flag(r); s.log_lik = r.f64(); s.lik_annealed = flag(r); s.gain = r.f64(); s.best_log_lik = r.f64();
    const std::uint32_t stalled = r.u32();
    COG_REQUIRE(stalled <= 0x7fffffffu, "model bytes: stall count out of range");
    s.stalled = static_cast<int>(stalled);
    validate(s);
    return s;
  });
}

// The records nest the EM state's own encoding (its checksum and all).
std::string to_bytes(const TransformModellerRecord& rec) {
  Writer w;
  w.u8(rec.em ? 1 : 0);
  if (rec.em) w.str(to_bytes(*rec.em));
  w.u8(rec.found ? 1 : 0); w.u8(rec.gave_up ? 1 : 0);
  w.u32(static_cast<std::uint32_t>(std::max(0, rec.batches))); w.u64(rec.version);
  w.f64(rec.found_t); w.f64(rec.held_out_gain); w.str(rec.transformer);
  return w.finish(ModelTag::kTransformModellerRecord);
}
TransformModellerRecord transform_modeller_record_from_bytes(std::string_view bytes) {
  return decode<TransformModellerRecord>(bytes, ModelTag::kTransformModellerRecord, "transform modeller record", [](Reader& r) {
    TransformModellerRecord rec;
    if (flag(r)) rec.em = transform_em_state_from_bytes(r.str());
    rec.found = flag(r); rec.gave_up = flag(r);
    const std::uint32_t b = r.u32();
    COG_REQUIRE(b <= 0x7fffffffu, "model bytes: batch count out of range");
    rec.batches = static_cast<int>(b);
    rec.version = r.u64(); rec.found_t = r.f64(); rec.held_out_gain = r.f64(); rec.transformer = r.str();
    COG_REQUIRE(!rec.found || rec.em, "transform modeller record: found without a model");
    return rec;
  });
}

std::string to_bytes(const TransformerRecord& rec) {
  Writer w;
  w.str(to_bytes(rec.model));
  w.u64(rec.version); w.f64(rec.found_t);
  return w.finish(ModelTag::kTransformerRecord);
}
TransformerRecord transformer_record_from_bytes(std::string_view bytes) {
  return decode<TransformerRecord>(bytes, ModelTag::kTransformerRecord, "transformer record", [](Reader& r) {
    TransformerRecord rec;
    rec.model = transform_em_state_from_bytes(r.str());
    rec.version = r.u64(); rec.found_t = r.f64();
    COG_REQUIRE(rec.version >= 1, "transformer record: version 0");
    return rec;
  });
}

}  // namespace cog::pamet
