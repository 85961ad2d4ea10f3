// Port payload bytes from another node. The first input byte picks what the rest is read
// as, the way CAF's BASP hands it to cog: a whole caf::message (type names, then each
// element through cog's inspect: Payload, Delivery, Batch), or one Payload, Delivery or
// Batch alone. What loads is used as a shell uses it: bytes, values, text, time.
#include <caf/all.hpp>

#include <memory>

#include "actors/atoms.hpp"
#include "actors/payload_inspect.hpp"
#include "actors/runtime.hpp"
#include "fuzz/fuzz.hpp"
#include "messages/payloads.pb.h"

namespace {

using namespace cog::actors;

// One actor system for the process (never destroyed: no exit-order trouble; LeakSanitizer
// counts it as reachable).
caf::actor_system& sys() {
  static caf::actor_system_config cfg;
  static caf::actor_system* s = [] {
    add_cog_types(cfg);
    cfg.set("logger.verbosity", caf::atom("quiet"));
    cfg.set("scheduler.max-threads", 1);
    return new caf::actor_system(cfg);
  }();
  return *s;
}

void use(const Payload& p) {
  if (p.empty()) return;
  payload_to_bytes(p);
  payload_to_text(p);
  payload_time(p);
  double t;
  std::vector<double> v;
  if (payload_values(p, t, v)) cog::fuzz::guard([&] { payload_with_values(p.type_name(), t, v); });
}

void use(const Delivery& d) { use(d.payload); }

void use(const Batch& b) {
  for (const auto& d : b.items) use(d.payload);
}

void use(const caf::message& m) {
  for (size_t i = 0; i < m.size(); ++i) {
    if (m.match_element<Payload>(i)) use(m.get_as<Payload>(i));
    if (m.match_element<Delivery>(i)) use(m.get_as<Delivery>(i));
    if (m.match_element<Batch>(i)) use(m.get_as<Batch>(i));
  }
}

template <class T>
std::string serialized(T x) {
  std::vector<char> buf;
  caf::binary_serializer sink{sys(), buf};
  if (sink(x)) std::abort();
  return std::string(buf.begin(), buf.end());
}

std::vector<std::string> seeds() {
  cog::msg::Vector v;
  v.set_t(1.5);
  v.add_v(0.25);
  v.add_v(-3);
  const Payload p = make_payload(v);
  cog::msg::Text txt;
  txt.set_t(2);
  txt.set_text("hello");
  const Delivery d{1, 7, make_payload(txt)};
  const Batch b{{d, Delivery{0, 2, p}}};
  auto tag = [](char c) { return std::string(1, c); };
  return {tag(0) + serialized(caf::make_message(data_atom::value, std::uint32_t{3}, std::uint64_t{9}, p)),
          tag(0) + serialized(caf::make_message(b)), tag(1) + serialized(p), tag(2) + serialized(d),
          tag(3) + serialized(b)};
}

template <class T>
void load(const char* data, size_t size) {
  caf::binary_deserializer src{sys(), data, size};
  T x;
  if (!src(x)) use(x);
}

}  // namespace

COG_FUZZ_INITIALIZE(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto* rest = reinterpret_cast<const char*>(data + 1);
  cog::fuzz::guard([&] {
    switch (data[0] % 4) {
      case 0: {
        caf::binary_deserializer src{sys(), rest, size - 1};
        caf::message m;
        if (!src(m)) use(m);
        break;
      }
      case 1:
        return load<Payload>(rest, size - 1);
      case 2:
        return load<Delivery>(rest, size - 1);
      default:
        return load<Batch>(rest, size - 1);
    }
  });
  return 0;
}
