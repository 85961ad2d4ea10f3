#include "apps/sok_request.hpp"

#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::apps {
namespace {

std::optional<msg::ControlRequest> request(std::vector<std::string> words) {
  words.insert(words.begin(), {"cog", "sok"});
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  return sok_request(Args(static_cast<int>(argv.size()), argv.data(), 2, "sok"));
}

TEST(SokRequest, BuildsEachVerbsRequest) {
  using Op = msg::ControlRequest;
  EXPECT_EQ(request({"ls", "--json"})->op(), Op::LS);
  auto c = request({"connect", "a/b:STATE.out", "c:STATE.in"});
  EXPECT_EQ(c->op(), Op::CONNECT);
  EXPECT_EQ(c->connection().src_module(), "a/b");
  EXPECT_EQ(c->connection().dst_port(), "STATE.in");
  auto s = request({"spawn", "signal", "src", "rate=10", "shape=sine"});
  EXPECT_EQ(s->spec().kind(), "signal");
  EXPECT_EQ(s->spec().params().at("rate"), "10");
  auto k = request({"kill", "m", "--hold", "--for", "1.5m"});
  EXPECT_TRUE(k->hold());
  EXPECT_DOUBLE_EQ(k->hold_for_s(), 90);
  EXPECT_EQ(request({"restore", "--id", "3"})->checkpoint_id(), 3u);
  EXPECT_FALSE(request({"echo", "m:STATE.out"}).has_value());
  auto clock = request({"clock", "--scale", "2.5", "--pause"});
  EXPECT_EQ(clock->op(), Op::CLOCK);
  EXPECT_DOUBLE_EQ(clock->time_scale(), 2.5);
  EXPECT_EQ(clock->clock_run(), Op::CLOCK_PAUSE);
  EXPECT_EQ(request({"clock", "--run"})->clock_run(), Op::CLOCK_RUN);
  EXPECT_EQ(request({"clock"})->time_scale(), 0.0);  // read only
}

TEST(SokRequest, RefusesBadCommandLinesWithOneLine) {
  for (const auto& words : std::vector<std::vector<std::string>>{{},
                                                                   {"fly"},
                                                                   {"connect", "a:STATE.out"},
                                                                   {"connect", "nocolon", "c:STATE.in"},
                                                                   {"spawn", "signal"},
                                                                   {"spawn", "signal", "s", "=1"},
                                                                   {"kill", "m", "--for", "2s"},
                                                                   {"kill", "m", "--hold", "--for", "soon"},
                                                                   {"dump", "--id", "2"},
                                                                   {"restore", "--id", "0"},
                                                                   {"tree", "x"},
                                                                   {"clock", "--scale", "0"},
                                                                   {"clock", "--scale", "1000"},
                                                                   {"clock", "--pause", "--run"},
                                                                   {"clock", "later"},
                                                                   {"echo"}}) {
    try {
      request(words);
      ADD_FAILURE() << "accepted: " << ::testing::PrintToString(words);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace cog::apps
