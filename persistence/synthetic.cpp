#include "persistence/synthetic.hpp"

#include <google/protobuf/util/message_differencer.h>

#include <cstdio>

#include "common/rng.hpp"

namespace cog::persistence {

namespace {
std::string module_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "m%06zu", i);
  return buf;
}
std::string random_bytes(Rng& rng, std::size_t n) {
  std::string out(n, '\0');
  for (auto& c : out) c = static_cast<char>(rng.next_u64() & 0xff);
  return out;
}
}  // namespace

Checkpoint make_synthetic(std::uint64_t seed, const SyntheticShape& shape) {
  static const char* kKinds[] = {"meso.muscle", "meso.skeleton", "pamet.mover", "pamet.controller",
                                 "perception.skin", "perception.motion", "devices.arm", "pamet.mimic"};
  static const char* kPorts[] = {"angles", "torques", "activation", "image", "velocity", "pain"};
  Rng rng(seed);
  Checkpoint cp;
  cp.meta.set_robot_time_s(60.0 * static_cast<double>(seed % 100000));
  cp.meta.set_wall_time_unix_ms(1700000000000LL + static_cast<std::int64_t>(seed % 100000) * 1000);
  cp.meta.set_age_days(0.25 * static_cast<double>(seed % 1000));
  cp.meta.set_note("synthetic " + std::to_string(seed));
  cp.meta.set_module_count(static_cast<std::uint32_t>(shape.modules));
  for (std::size_t i = 0; i < shape.modules; ++i) {
    msg::ModuleRecord& r = cp.modules.emplace_back();
    auto* spec = r.mutable_spec();
    spec->set_kind(kKinds[rng.below(8)]);
    spec->set_name(module_name(i));
    spec->set_node("node" + std::to_string(rng.below(28)));
    (*spec->mutable_params())["gain"] = std::to_string(rng.uniform(0.0, 2.0));
    (*spec->mutable_params())["rate_hz"] = std::to_string(10 + rng.below(90));
    spec->set_start_time(rng.uniform(0.0, 1000.0));
    for (std::size_t c = 0; c < shape.connections && shape.modules > 0; ++c) {
      auto* conn = r.add_connections();
      conn->set_src_module(spec->name());
      conn->set_src_port(kPorts[rng.below(6)]);
      conn->set_dst_module(module_name(rng.below(shape.modules)));
      conn->set_dst_port(kPorts[rng.below(6)]);
    }
    const std::size_t span = shape.max_param_bytes - shape.min_param_bytes + 1;
    r.set_param_memory(random_bytes(rng, shape.min_param_bytes + rng.below(span)));
    r.set_restarts(static_cast<std::uint32_t>(rng.below(3)));
  }
  for (std::size_t m = 0; m < shape.models; ++m)
    cp.models["model/" + std::to_string(m)] = random_bytes(rng, shape.model_bytes);
  cp.age_state = random_bytes(rng, 24);
  return cp;
}

std::string difference(const Checkpoint& a, const Checkpoint& b) {
  using google::protobuf::util::MessageDifferencer;
  msg::CheckpointMeta ma = a.meta, mb = b.meta;
  ma.set_id(0);
  mb.set_id(0);
  if (!MessageDifferencer::Equals(ma, mb)) return "meta differs: " + ma.ShortDebugString() + " vs " + mb.ShortDebugString();
  if (a.modules.size() != b.modules.size())
    return "module counts differ: " + std::to_string(a.modules.size()) + " vs " + std::to_string(b.modules.size());
  for (std::size_t i = 0; i < a.modules.size(); ++i)
    if (!MessageDifferencer::Equals(a.modules[i], b.modules[i]))
      return "module " + std::to_string(i) + " ('" + a.modules[i].spec().name() + "') differs";
  if (a.models != b.models) return "model registries differ";
  if (a.age_state != b.age_state) return "age states differ";
  return "";
}

}  // namespace cog::persistence
