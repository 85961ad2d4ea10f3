// Rack files (textproto, messages/rack.proto): parse_rack, then what a node and `cog boot`
// do with an accepted rack — look up nodes and place module names.
#include "actors/cluster.hpp"
#include "fuzz/fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cog::fuzz::guard([&] {
    const auto rack = cog::actors::parse_rack(cog::fuzz::text(data, size), "fuzz");
    for (const auto& n : rack.nodes()) cog::actors::rack_node(rack, n.name());
    for (const auto& p : rack.placements()) cog::actors::place(rack, p.prefix() + "/x");
    cog::actors::place(rack, "example/sum");
    cog::actors::rack_node(rack, "no such node");
  });
  return 0;
}
