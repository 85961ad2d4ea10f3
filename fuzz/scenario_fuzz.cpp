// Scenario files (textproto, scenarios/scenario.proto): parse_scenario with its validation,
// then for_body as `cog scenario run --body cog` applies it.
#include "fuzz/fuzz.hpp"
#include "scenarios/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cog::fuzz::guard([&] {
    const auto s = cog::pamet::parse_scenario(cog::fuzz::text(data, size), "fuzz");
    cog::pamet::for_body(s, "cog");
  });
  return 0;
}
