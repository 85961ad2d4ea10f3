// The perception modules in a deterministic actors::Runtime (virtual time), fed with
// synthetic frames from a test source module: a red disc on grey, moving or still.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "actors/atoms.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "messages/payloads.pb.h"
#include "perception/features.hpp"
#include "perception/head_controller.hpp"
#include "perception/modules/perception_kinds.hpp"
#include "perception/touch.hpp"

namespace cog::perception {
namespace {

using actors::Body;
using actors::BodyContext;
using actors::ModuleDecl;
using actors::Payload;

/// Everything the sinks received, by sink name.
using Recordings = std::map<std::string, std::vector<Payload>>;
/// When it arrived (robot time, s), by sink name.
using Arrivals = std::map<std::string, std::vector<double>>;

/// Where the disc is at time t (pixels): x = cx + ax sin(2 pi f t), y = cy + ay cos(2 pi f t).
cv::Point2d disc_centre(const msg::ModuleSpec& s, double t) {
  const double f = actors::param_double(s, "freq", 0.2);
  return {actors::param_double(s, "cx", 64) + actors::param_double(s, "ax", 30) * std::sin(2 * kPi * f * t),
          actors::param_double(s, "cy", 64) + actors::param_double(s, "ay", 10) * std::cos(2 * kPi * f * t)};
}

// Emits an RGB frame (grey background, red disc of radius 8) at 30 Hz on STATE.frame.
class DiscSourceBody : public Body {
 public:
  explicit DiscSourceBody(const msg::ModuleSpec& s) : spec_(s), size_(static_cast<int>(actors::param_int(s, "size", 128))) {}
  void on_tick(BodyContext& ctx) override {
    const double t = ctx.now();
    cv::Mat f(size_, size_, CV_8UC3, cv::Scalar(128, 128, 128));
    const cv::Point2d c = disc_centre(spec_, t);
    cv::circle(f, cv::Point(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))), 8,
               cv::Scalar(220, 30, 30), cv::FILLED);
    msg::Image im;
    im.set_t(t);
    im.set_camera("right_wide");
    im.set_width(size_);
    im.set_height(size_);
    im.set_channels(3);
    im.set_data(f.data, f.total() * 3);
    ctx.emit("STATE.frame", actors::make_payload(std::move(im)));
  }

 private:
  msg::ModuleSpec spec_;
  int size_;
};

// Emits a fixed vector ("values" = comma-separated, may be "nan") at `rate` Hz, or once at `at` s.
class VectorSourceBody : public Body {
 public:
  explicit VectorSourceBody(const msg::ModuleSpec& s) : at_(actors::param_double(s, "at", -1)) {
    std::stringstream ss(actors::param_string(s, "values", "0"));
    std::string x;
    while (std::getline(ss, x, ',')) v_.push_back(std::stod(x));
  }
  void start(BodyContext& ctx) override {
    if (at_ >= 0) ctx.after(at_ - ctx.now(), 1);
  }
  void on_tick(BodyContext& ctx) override { send(ctx); }
  void on_timer(BodyContext& ctx, int) override { send(ctx); }

 private:
  void send(BodyContext& ctx) {
    msg::Vector m;
    m.set_t(ctx.now());
    m.mutable_v()->Add(v_.begin(), v_.end());
    ctx.emit("STATE.out", actors::make_payload(std::move(m)));
  }
  double at_;
  std::vector<double> v_;
};

class SinkBody : public Body {
 public:
  SinkBody(std::shared_ptr<Recordings> rec, std::shared_ptr<Arrivals> at, std::string name)
      : rec_(std::move(rec)), at_(std::move(at)), name_(std::move(name)) {}
  void on_input(BodyContext& ctx, std::size_t port) override {
    (*rec_)[name_].push_back(ctx.take(port));
    (*at_)[name_].push_back(ctx.now());
  }

 private:
  std::shared_ptr<Recordings> rec_;
  std::shared_ptr<Arrivals> at_;
  std::string name_;
};

struct Fixture {
  std::shared_ptr<Recordings> rec = std::make_shared<Recordings>();
  std::shared_ptr<Arrivals> at = std::make_shared<Arrivals>();
  actors::KindRegistry reg;
  Fixture() {
    actors::register_generic_kinds(reg);
    register_perception_kinds(reg);
    reg.add(actors::ModuleKind{"test/disc", "a red disc on grey",
                               [](const msg::ModuleSpec&) {
                                 ModuleDecl d;
                                 d.ports.push_back(actors::outport("STATE.frame", actors::type_of("cog.msg.Image")));
                                 d.rate_hz = 30;
                                 return d;
                               },
                               [](const msg::ModuleSpec& s) { return std::make_unique<DiscSourceBody>(s); }});
    reg.add(actors::ModuleKind{"test/vector", "a fixed vector",
                               [](const msg::ModuleSpec& s) {
                                 ModuleDecl d;
                                 d.ports.push_back(actors::outport("STATE.out", actors::vector_type(0)));
                                 d.rate_hz = actors::param_double(s, "rate", 0);
                                 return d;
                               },
                               [](const msg::ModuleSpec& s) { return std::make_unique<VectorSourceBody>(s); }});
    auto r = rec;
    auto a = at;
    reg.add(actors::ModuleKind{"test/sink", "records what arrives",
                               [](const msg::ModuleSpec& s) {
                                 ModuleDecl d;
                                 d.ports.push_back(actors::inport(
                                     "STATE.in", actors::type_of(actors::param_string(s, "type", "cog.msg.Vector"))));
                                 return d;
                               },
                               [r, a](const msg::ModuleSpec& s) { return std::make_unique<SinkBody>(r, a, s.name()); }});
  }
  std::unique_ptr<actors::Runtime> runtime() {
    actors::RuntimeOptions o;
    o.node_name = "test";
    o.seed = 7;
    o.deterministic = true;
    return std::make_unique<actors::Runtime>(o, reg);
  }
  const std::vector<Payload>& got(const std::string& sink) { return (*rec)[sink]; }
};

void ok(const msg::ControlReply& r) { ASSERT_TRUE(r.ok()) << r.error(); }

std::vector<double> values(const Payload& p, double& t) {
  std::vector<double> v;
  EXPECT_TRUE(actors::payload_values(p, t, v));
  return v;
}

msg::ModuleInfo info(actors::Runtime& rt, const std::string& name) {
  const auto ls = rt.ls();
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return m;
  ADD_FAILURE() << "no module " << name;
  return {};
}

// A vision network: disc source -> eye/vision -> sinks on tracker, features, vividness saliency.
void wire_vision(actors::Runtime& rt, const std::map<std::string, std::string>& disc,
                 const std::map<std::string, std::string>& vision) {
  ok(rt.spawn("test/disc", "disc", disc));
  ok(rt.spawn("eye/vision", "eye/vision", vision));
  ok(rt.spawn("signal", "head", {{"shape", "constant"}, {"amp", "0"}, {"dim", "7"}, {"rate", "50"}}));
  ok(rt.spawn("test/sink", "tracker"));
  ok(rt.spawn("test/sink", "features"));
  ok(rt.spawn("test/sink", "vivid", {{"type", "cog.msg.Regions"}}));
  ok(rt.connect("disc:STATE.frame", "eye/vision:STATE.right_wide"));
  ok(rt.connect("head:STATE.out", "eye/vision:STATE.head"));
  ok(rt.connect("eye/vision:STATE.tracker", "tracker:STATE.in"));
  ok(rt.connect("eye/vision:STATE.features", "features:STATE.in"));
  ok(rt.connect("eye/vision:STATE.saliency.vividness", "vivid:STATE.in"));
}

TEST(VisionModule, TracksAMovingRedDiscInGazeAngles) {
  Fixture fx;
  auto rt = fx.runtime();
  const std::map<std::string, std::string> disc = {{"freq", "0.2"}, {"ax", "30"}, {"ay", "10"}};
  wire_vision(*rt, disc, {});
  rt->advance(6.0, 1.0 / 600);
  const auto& tr = fx.got("tracker");
  // 30 frames/s for 6 s: the tracker holds the disc on nearly every frame after the first.
  ASSERT_GT(tr.size(), 170u);
  msg::ModuleSpec spec;
  for (auto& [k, v] : disc) (*spec.mutable_params())[k] = v;
  const CameraModel cam;
  HeadPose zero;
  zero.fill(0);
  int near = 0;
  double worst = 0;
  for (const Payload& p : tr) {
    double t;
    const auto v = values(p, t);
    ASSERT_EQ(v.size(), 3u);
    // Back to the pixel the gaze angles name: on the disc (radius 8 px) means on target.
    cv::Point2d px;
    ASSERT_TRUE(gaze_to_pixel(cam, zero, Eye::kRight, {v[0], v[1]}, px));
    const cv::Point2d c = disc_centre(spec, t);
    const double err = std::hypot(px.x - c.x, px.y - c.y);
    worst = std::max(worst, err);
    if (err <= 8.5) ++near;
    EXPECT_EQ(v[2], 0.0);  // no left frame: distance unknown
  }
  EXPECT_GT(near, static_cast<int>(0.95 * tr.size())) << "worst error " << worst << " px";
  // The target's features: red, not green or blue; vivid; no skin.
  const auto& fe = fx.got("features");
  ASSERT_EQ(fe.size(), tr.size());
  double t;
  const auto f = values(fe.back(), t);
  ASSERT_EQ(f.size(), kFeatureCount);
  // (The window may straddle the disc's edge: the grey background dilutes it.)
  EXPECT_GT(f[0], f[1] + 0.3);
  EXPECT_NEAR(f[1], f[2], 1e-9);
  EXPECT_GT(f[3], 0.3);
  EXPECT_EQ(f[4], 0.0);
  // Vividness saliency: one region, in gaze angles near the disc.
  const auto* reg = fx.got("vivid").back().as<msg::Regions>();
  ASSERT_NE(reg, nullptr);
  EXPECT_EQ(reg->filter(), "vividness");
  ASSERT_EQ(reg->regions_size(), 1);
  const GazeAngles truth = pixel_to_gaze(cam, zero, Eye::kRight, disc_centre(spec, reg->t()));
  EXPECT_NEAR(reg->regions(0).pan(), truth.pan, 0.03);
  EXPECT_NEAR(reg->regions(0).tilt(), truth.tilt, 0.03);
  EXPECT_GT(reg->regions(0).size(), 0.15);  // 17 px of a 120-degree, 128-px view
  EXPECT_LT(reg->regions(0).size(), 0.4);
}

// With a latency the pipeline runs on the module's own thread: the same outputs, stamped
// with their frame's time, each arriving `latency` after its frame.
TEST(VisionModule, ALatencyDelaysTheSameOutputs) {
  const std::map<std::string, std::string> disc = {{"freq", "0.3"}, {"ax", "30"}, {"ay", "10"}};
  Fixture now_fx, late_fx;
  auto now = now_fx.runtime();
  wire_vision(*now, disc, {});
  now->advance(2.0, 0.001);
  auto late = late_fx.runtime();
  wire_vision(*late, disc, {{"latency", "0.012"}});
  late->advance(2.0, 0.001);
  for (const char* sink : {"tracker", "features", "vivid"}) {
    const auto& a = now_fx.got(sink);
    const auto& b = late_fx.got(sink);
    ASSERT_GT(a.size(), 40u) << sink;
    ASSERT_GE(b.size(), a.size() - 1) << sink;  // the last frame's may still be in flight
    for (std::size_t i = 0; i < b.size(); ++i) {
      EXPECT_EQ(a[i].msg->SerializeAsString(), b[i].msg->SerializeAsString()) << sink << " " << i;
      EXPECT_NEAR((*late_fx.at)[sink][i] - (*now_fx.at)[sink][i], 0.012, 1e-6) << sink << " " << i;
    }
  }
  EXPECT_FALSE(late->spawn("eye/vision", "v2", {{"latency", "-0.1"}}).ok());
}

TEST(VisionModule, ZeroVividnessWeightLesionsTheColourFilter) {
  // A still red disc is salient only through the vividness filter.
  const std::map<std::string, std::string> still = {{"ax", "0"}, {"ay", "0"}};
  Fixture intact_fx, lesion_fx;
  auto intact = intact_fx.runtime();
  wire_vision(*intact, still, {});
  intact->advance(2.0, 1.0 / 600);
  EXPECT_GT(intact_fx.got("tracker").size(), 50u);
  auto lesioned = lesion_fx.runtime();
  wire_vision(*lesioned, still, {{"w_vividness", "0"}});
  lesioned->advance(2.0, 1.0 / 600);
  EXPECT_EQ(lesion_fx.got("tracker").size(), 0u);
  // The filter itself still runs and reports; only attention ignores it.
  ASSERT_FALSE(lesion_fx.got("vivid").empty());
  EXPECT_EQ(lesion_fx.got("vivid").back().as<msg::Regions>()->regions_size(), 1);
  EXPECT_NE(info(*lesioned, "eye/vision").status().find("weights=0,1,2"), std::string::npos)
      << info(*lesioned, "eye/vision").status();
}

TEST(VisionModule, WeightsSetAtRunTimeSurviveABodyRestart) {
  Fixture fx;
  auto rt = fx.runtime();
  wire_vision(*rt, {{"ax", "0"}, {"ay", "0"}}, {});
  ok(rt->spawn("test/vector", "lesion", {{"values", "0,1,2"}, {"at", "1.0"}}));
  ok(rt->connect("lesion:STATE.out", "eye/vision:CTL.weights"));
  rt->advance(2.0, 1.0 / 600);
  EXPECT_NE(info(*rt, "eye/vision").status().find("weights=0,1,2"), std::string::npos);
  msg::ControlRequest kill;
  kill.set_op(msg::ControlRequest::KILL);
  kill.set_module("eye/vision");
  ok(rt->control(kill));
  rt->run();
  const auto after = info(*rt, "eye/vision");
  EXPECT_EQ(after.restarts(), 1u);
  EXPECT_NE(after.status().find("weights=0,1,2"), std::string::npos) << after.status();
  // The restarted body starts a fresh saliency map with vividness lesioned: the still disc
  // is never attended again.
  const std::size_t before = fx.got("tracker").size();
  rt->advance(2.0, 1.0 / 600);
  EXPECT_EQ(fx.got("tracker").size(), before);
}

TEST(VisionModule, BadFramesAndParametersAreRefused) {
  Fixture fx;
  auto rt = fx.runtime();
  auto bad = rt->spawn("eye/vision", "v1", {{"w_motion", "-1"}});
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("motion"), std::string::npos) << bad.error();
  EXPECT_FALSE(rt->spawn("eye/vision", "v2", {{"fov_deg", "200"}}).ok());
  // A 64x64 frame is refused with a clear status, the body keeps running.
  ok(rt->spawn("test/disc", "small", {{"size", "64"}}));
  ok(rt->spawn("eye/vision", "eye/vision"));
  ok(rt->spawn("test/sink", "tracker"));
  ok(rt->connect("small:STATE.frame", "eye/vision:STATE.right_wide"));
  ok(rt->connect("eye/vision:STATE.tracker", "tracker:STATE.in"));
  rt->advance(0.5, 1.0 / 600);
  const auto m = info(*rt, "eye/vision");
  EXPECT_EQ(m.restarts(), 0u);
  EXPECT_NE(m.status().find("expected 128x128, got 64x64"), std::string::npos) << m.status();
  EXPECT_TRUE(fx.got("tracker").empty());
  // Good frames afterwards are processed as if the bad ones never came.
  ok(rt->spawn("test/disc", "good"));
  ok(rt->connect("good:STATE.frame", "eye/vision:STATE.right_wide"));
  rt->advance(1.0, 1.0 / 600);
  EXPECT_FALSE(fx.got("tracker").empty());
}

TEST(TouchModule, MatchesTouchStepAndRefusesBadSamples) {
  Fixture fx;
  auto rt = fx.runtime();
  ok(rt->spawn("signal", "raw", {{"shape", "square"}, {"freq", "0.5"}, {"amp", "1"}, {"offset", "1.5"}, {"dim", "6"}, {"rate", "50"}}));
  ok(rt->spawn("touch", "touch"));
  ok(rt->spawn("test/sink", "in"));
  ok(rt->spawn("test/sink", "tactile"));
  ok(rt->spawn("test/vector", "nan", {{"values", "1,1,nan,1,1,1"}, {"at", "1.01"}}));
  ok(rt->connect("raw:STATE.out", "touch:STATE.raw"));
  ok(rt->connect("raw:STATE.out", "in:STATE.in"));
  ok(rt->connect("nan:STATE.out", "touch:STATE.raw"));
  ok(rt->connect("touch:STATE.tactile", "tactile:STATE.in"));
  EXPECT_FALSE(rt->connect("touch:STATE.tactile", "eye/vision:STATE.head").ok());
  rt->advance(4.0);
  const auto& in = fx.got("in");
  const auto& out = fx.got("tactile");
  ASSERT_EQ(in.size(), out.size());
  ASSERT_GT(in.size(), 190u);
  // The module's output is touch_step over the same samples; the NaN sample changed nothing.
  TouchParams p;
  TouchState s;
  bool saw_one = false, saw_habituation = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    double t, to;
    const auto raw = values(in[i], t);
    TouchSample x;
    std::copy(raw.begin(), raw.end(), x.begin());
    const TouchSample want = touch_step(p, s, x);
    const auto got = values(out[i], to);
    ASSERT_EQ(got.size(), kTactileChannels);
    EXPECT_EQ(to, t);
    for (std::size_t c = 0; c < kTactileChannels; ++c) ASSERT_DOUBLE_EQ(got[c], want[c]) << i << " " << c;
    if (got[0] > 0.99) saw_one = true;
    if (saw_one && got[0] > 0.05 && got[0] < 0.6 && raw[0] > 2) saw_habituation = true;
  }
  EXPECT_TRUE(saw_one);
  EXPECT_TRUE(saw_habituation);  // a steady press fades with the 1 s adaptive minimum
  EXPECT_NE(info(*rt, "touch").status().find("value 2 is not finite"), std::string::npos)
      << info(*rt, "touch").status();
  EXPECT_EQ(info(*rt, "touch").restarts(), 0u);
}

TEST(HeadControlModule, TurnsTheEyesTowardTheTargetAndStopsWhenItGoes) {
  Fixture fx;
  auto rt = fx.runtime();
  // eye/tracker says: target 0.3 rad left, 0.2 rad up, for the first second only.
  ok(rt->spawn("test/vector", "target", {{"values", "0.3,0.2,0"}, {"rate", "30"}}));
  ok(rt->spawn("head/control", "head/control"));
  ok(rt->spawn("test/sink", "vel"));
  ok(rt->connect("target:STATE.out", "head/control:STATE.target"));
  ok(rt->connect("head/control:STATE.velocity", "vel:STATE.in"));
  rt->advance(0.2);
  ASSERT_FALSE(fx.got("vel").empty());
  double t;
  auto v = values(fx.got("vel").back(), t);
  ASSERT_EQ(v.size(), kHeadJoints);
  // Against the pure controller at the same input (pose 0, the reflex still within its delay).
  HeadControllerParams hp;
  HeadControllerState hs;
  HeadControllerInput in;
  in.pose.fill(0);
  in.target_valid = gaze_to_pixel(CameraModel{}, in.pose, Eye::kRight, {0.3, 0.2}, in.target_pixel);
  const HeadVelocities want = head_controller_step(hp, hs, CameraModel{}, in);
  for (std::size_t j = 0; j < kHeadJoints; ++j) EXPECT_NEAR(v[j], want[j], 1e-9) << kHeadJointNames[j];
  EXPECT_GT(v[static_cast<std::size_t>(HeadJoint::kEyeRightPan)], 0.5);
  EXPECT_GT(v[static_cast<std::size_t>(HeadJoint::kEyeTilt)], 0.3);
  msg::ControlRequest kill;
  kill.set_op(msg::ControlRequest::KILL);
  kill.set_module("target");
  kill.set_hold(true);
  ok(rt->control(kill));
  rt->advance(0.5);
  v = values(fx.got("vel").back(), t);
  EXPECT_EQ(v[static_cast<std::size_t>(HeadJoint::kEyeRightPan)], 0.0);
  EXPECT_EQ(v[static_cast<std::size_t>(HeadJoint::kEyeTilt)], 0.0);
  EXPECT_FALSE(rt->spawn("head/control", "bad", {{"rate", "0"}}).ok());
}

}  // namespace
}  // namespace cog::perception
