#include <gtest/gtest.h>

#include "actors/payload.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

msg::Vector vec(double t, std::vector<double> v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return m;
}

TEST(Payload, BytesRoundTripKeepsTypeAndValue) {
  auto p = make_payload(vec(1.5, {1, 2, 3}));
  auto [type, bytes] = payload_to_bytes(p);
  EXPECT_EQ(type, "cog.msg.Vector");
  auto q = payload_from_bytes(type, bytes);
  ASSERT_NE(q.as<msg::Vector>(), nullptr);
  EXPECT_EQ(q.as<msg::Vector>()->v(2), 3);
  EXPECT_EQ(p, q);
  EXPECT_NE(p, make_payload(vec(1.5, {1, 2, 4})));
}

TEST(Payload, UnknownTypeAndBadBytesAreInputErrors) {
  EXPECT_THROW(payload_from_bytes("cog.msg.NoSuchThing", ""), InputError);
  EXPECT_THROW(payload_from_bytes("cog.msg.Vector", std::string("\xff\xff\xff", 3)), InputError);
  EXPECT_THROW(payload_from_bytes("", "xx"), InputError);
  EXPECT_TRUE(payload_from_bytes("", "").empty());
}

TEST(Payload, ValuesViewOfVectorLikeTypes) {
  double t;
  std::vector<double> v;
  msg::Activation a;
  a.set_t(2);
  a.set_a(0.5);
  ASSERT_TRUE(payload_values(make_payload(a), t, v));
  EXPECT_EQ(t, 2);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], 0.5);
  msg::Text text;
  EXPECT_FALSE(payload_values(make_payload(text), t, v));
  auto p = payload_with_values("cog.msg.VelocityDrive", 3, {1, 2});
  ASSERT_NE(p.as<msg::VelocityDrive>(), nullptr);
  EXPECT_EQ(p.as<msg::VelocityDrive>()->v(1), 2);
  EXPECT_THROW(payload_with_values("cog.msg.Text", 0, {}), InputError);
  EXPECT_EQ(payload_time(p), 3);
  EXPECT_NE(payload_to_text(p).find("VelocityDrive"), std::string::npos);
}

}  // namespace
}  // namespace cog::actors
