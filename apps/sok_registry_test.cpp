// `cog sok registry`'s JSON (what `sok registry` prints and the page's registry shows): a
// transformer read from a FIND reply with its pair, fit and controller (issue 14).
#include "apps/sok_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pamet/records.hpp"
#include "pamet/serialize.hpp"
#include "pamet/transform_fixtures.hpp"

namespace cog::apps {
namespace {

TEST(SokRegistry, ATransformerIsListedWithItsFitAndController) {
  pamet::TransformerRecord rec;
  rec.model.f = pamet::fixtures::cog_arm(pamet::KinematicOutput::kGazeDistance);
  rec.model.share = 0.4;
  rec.model.noise_var = {1e-4, 4e-4, 9e-4};
  rec.model.box_lo = {-1, -1, 0.1};
  rec.model.box_hi = {1, 1, 1.0};
  rec.model.gain = 1.25;
  rec.version = 3;
  rec.found_t = 420;
  msg::ControlReply r;
  r.set_ok(true);
  auto* m = r.add_modules();
  m->mutable_spec()->set_kind("pamet/transformer");
  m->mutable_spec()->set_name("_XFM/0x7");
  (*m->mutable_spec()->mutable_params())["x"] = "motor/msprings:STATE.arm";
  (*m->mutable_spec()->mutable_params())["y"] = "eye/vision:STATE.tracker";
  m->set_param_memory(pamet::to_bytes(rec));
  auto* c = m->add_connections();
  c->set_src_module("_XFM/0x7");
  c->set_src_port("VEL.out");
  c->set_dst_module("_CTRL/0x3");
  c->set_dst_port("VEL.in");
  const auto j = registry_json(r);
  ASSERT_EQ(j["transformers"].size(), 1u) << j.dump();
  const auto& t = j["transformers"][0];
  EXPECT_EQ(t["name"], "_XFM/0x7");
  EXPECT_EQ(t["x"], "motor/msprings:STATE.arm");
  EXPECT_EQ(t["y"], "eye/vision:STATE.tracker");
  EXPECT_EQ(t["approximator"], "kinematic");
  EXPECT_DOUBLE_EQ(t["share"].get<double>(), 0.4);
  ASSERT_EQ(t["noise_sd"].size(), 3u);
  EXPECT_NEAR(t["noise_sd"][1].get<double>(), 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(t["gain_nats"].get<double>(), 1.25);
  EXPECT_EQ(t["version"], 3);
  EXPECT_DOUBLE_EQ(t["found_t"].get<double>(), 420);
  EXPECT_EQ(t["controller"], "_CTRL/0x3");
  EXPECT_TRUE(j["problems"].empty());
  // A record that does not decode is named among the problems, not listed.
  m->set_param_memory(m->param_memory().substr(0, 20));
  const auto bad = registry_json(r);
  EXPECT_TRUE(bad["transformers"].empty());
  ASSERT_EQ(bad["problems"].size(), 1u);
}

}  // namespace
}  // namespace cog::apps
