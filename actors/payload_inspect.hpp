#pragma once
// CAF serialization of Payload: the full type name and the Protobuf bytes. On load the
// type is looked up in the generated descriptor pool; an unknown type or bytes that do
// not parse make the load fail with an error (never a crash).
#include <caf/all.hpp>

#include "actors/payload.hpp"
#include "common/check.hpp"

namespace cog::actors {

template <class Inspector>
typename std::enable_if<Inspector::reads_state, typename Inspector::result_type>::type inspect(Inspector& f,
                                                                                              Payload& x) {
  auto [name, bytes] = payload_to_bytes(x);
  return f(caf::meta::type_name("cog.payload"), name, bytes);
}

template <class Inspector>
typename std::enable_if<Inspector::writes_state, typename Inspector::result_type>::type inspect(Inspector& f,
                                                                                               Payload& x) {
  std::string name;
  std::string bytes;
  auto load = caf::meta::load_callback([&]() -> caf::error {
    try {
      x = payload_from_bytes(name, bytes);
    } catch (const InputError& e) {
      return caf::make_error(caf::sec::invalid_argument, e.what());
    }
    return caf::none;
  });
  return f(caf::meta::type_name("cog.payload"), name, bytes, load);
}

}  // namespace cog::actors
