// The page's access rules (web/access.hpp), without HTTP.
#include "web/access.hpp"

#include <gtest/gtest.h>

namespace cog::web {
namespace {

RequestFacts local(const std::string& auth = "") {
  return {"127.0.0.1", auth, "http://127.0.0.1:8080", "127.0.0.1:8080", "application/json"};
}

TEST(Access, LoopbackNamesAndAddresses) {
  for (const char* h : {"127.0.0.1", "127.3.2.1", "::1", "localhost", "LocalHost", "::ffff:127.0.0.1"}) EXPECT_TRUE(is_loopback(h)) << h;
  for (const char* h : {"0.0.0.0", "10.0.0.1", "::", "128.0.0.1", "localhost.evil", "", "::ffff:10.0.0.1"})
    EXPECT_FALSE(is_loopback(h)) << h;
}

TEST(Access, LoopbackWithoutTokenLetsLoopbackChange) {
  const AccessRules r{"127.0.0.1", 8080, ""};
  EXPECT_EQ(refuse_change(r, local()), "");
  EXPECT_EQ(start_warning(r), "");
  auto off = local();
  off.remote_addr = "10.1.2.3";
  EXPECT_NE(refuse_change(r, off).find("needs an access token"), std::string::npos);
}

TEST(Access, OffLoopbackWithoutTokenRefusesEveryChange) {
  const AccessRules r{"0.0.0.0", 8080, ""};
  EXPECT_NE(start_warning(r), "");
  EXPECT_NE(refuse_change(r, local()).find("refuses every change"), std::string::npos);
  auto off = local();
  off.remote_addr = "10.1.2.3";
  EXPECT_NE(refuse_change(r, off), "");
}

TEST(Access, ATokenIsNeededWhenConfigured) {
  const AccessRules r{"0.0.0.0", 8080, "0123456789abcdef"};
  EXPECT_EQ(start_warning(r), "");
  auto f = local();
  f.remote_addr = "10.1.2.3";
  f.host = "10.0.0.5:8080";
  f.origin = "http://10.0.0.5:8080";
  EXPECT_NE(refuse_change(r, f).find("access token"), std::string::npos);
  f.authorization = "Bearer 0123456789abcdeX";
  EXPECT_NE(refuse_change(r, f), "");
  f.authorization = "Basic 0123456789abcdef";
  EXPECT_NE(refuse_change(r, f), "");
  f.authorization = "Bearer 0123456789abcdef";
  EXPECT_EQ(refuse_change(r, f), "");
  // Loopback needs it too once there is one.
  EXPECT_NE(refuse_change(r, local()), "");
}

TEST(Access, TheClustersMutualTlsIsEnough) {
  AccessRules r{"0.0.0.0", 8443, ""};
  r.mutual_tls = true;
  EXPECT_EQ(start_warning(r), "");
  auto f = local();
  f.remote_addr = "10.1.2.3";
  f.host = "10.0.0.5:8443";
  f.origin = "https://10.0.0.5:8443";
  EXPECT_EQ(refuse_change(r, f), "");
  f.content_type = "text/plain";  // still a JSON body only
  EXPECT_NE(refuse_change(r, f), "");
}

TEST(Access, WhatAnotherSitesPageCouldSendIsRefused) {
  const AccessRules r{"127.0.0.1", 8080, ""};
  auto form = local();
  form.content_type = "application/x-www-form-urlencoded";
  EXPECT_NE(refuse_change(r, form).find("JSON"), std::string::npos);
  auto foreign = local();
  foreign.origin = "http://evil.example";
  EXPECT_NE(refuse_change(r, foreign).find("Origin"), std::string::npos);
  auto rebound = local();  // DNS rebinding: a foreign name resolved to 127.0.0.1
  rebound.host = "evil.example:8080";
  rebound.origin = "http://evil.example:8080";
  EXPECT_NE(refuse_change(r, rebound).find("Host"), std::string::npos);
  auto no_origin = local();  // a tool (curl) sends none
  no_origin.origin = "";
  EXPECT_EQ(refuse_change(r, no_origin), "");
}

}  // namespace
}  // namespace cog::web
