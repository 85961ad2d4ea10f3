// The transform pathway through the modules, in a deterministic Runtime (virtual time):
// a two-joint arm babbles, a tracker sees its hand half the time and junk the rest; the
// proto-transform-modeller finds the (arm, tracker) pair related and not (arm, another
// process); its _XFMMod/ learns the hand's image position from the joints without labels
// and spawns a _XFM/ whose predictor, classifier and controller work, and which comes
// back from a sok-space checkpoint. Bad input is refused and changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "common/hash.hpp"
#include "common/rng.hpp"
#include "pamet/modules/test_support.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"
#include "persistence/checkpoint_store.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;
using testing::vec;

// The hand of a planar arm (links 1 and 0.7) in pixels of a fixed camera.
std::vector<double> hand_px(const std::vector<double>& q) {
  const double px = std::sin(q[0]) + 0.7 * std::sin(q[0] + q[1]);
  const double py = std::cos(q[0]) + 0.7 * std::cos(q[0] + q[1]);
  return {64 + 30 * px, 10 + 40 * py};
}
constexpr double kLo[2] = {-1.0, 0.3}, kHi[2] = {1.0, 1.8};  // the joints' ranges (rad)

// A two-joint arm: STATE.x (rad) and STATE.hand (its hand in px, the ground truth) at
// 50 Hz. A VelocityDrive on VEL.in within 0.1 s moves it (rad/s); else it babbles:
// minimum-jerk moves to random targets (0.6 s + 1.25 s/rad), 0.2–1 s rests between them.
class ArmBody : public Body {
 public:
  void on_tick(BodyContext& ctx) override {
    const double dt = 0.02, now = ctx.now();
    double t;
    std::vector<double> v;
    if (actors::payload_values(ctx.latest(ctx.port("VEL.in")), t, v) && t >= now - 0.1 && v.size() == 2) {
      for (int j = 0; j < 2; ++j) q_[j] += dt * v[j];
      start_t_ = -1;
    } else if (start_t_ < 0 || now >= start_t_ + duration_ + rest_) {  // a new move
      auto& r = ctx.rng();
      from_ = q_;
      for (int j = 0; j < 2; ++j) to_[j] = r.uniform(kLo[j], kHi[j]);
      start_t_ = now;
      duration_ = 0.6 + std::hypot(to_[0] - from_[0], to_[1] - from_[1]) / 0.8;  // peak speed ≤ 1.5 rad/s
      rest_ = r.uniform(0.2, 1.0);
    } else {
      const double s = std::min(1.0, (now - start_t_) / duration_);
      const double m = s * s * s * (10 - 15 * s + 6 * s * s);
      for (int j = 0; j < 2; ++j) q_[j] = from_[j] + m * (to_[j] - from_[j]);
    }
    for (int j = 0; j < 2; ++j) q_[j] = std::clamp(q_[j], kLo[j], kHi[j]);
    ctx.emit("STATE.x", vec(now, q_));
    ctx.emit("STATE.hand", vec(now, hand_px(q_)));
  }

 private:
  std::vector<double> q_{0.0, 1.0}, from_{0, 0}, to_{0, 0};
  double start_t_ = -1, duration_ = 1, rest_ = 0;
};

// The tracker: on the hand (HAND, + 0.3 px noise) for exponential 1.5 s stretches,
// elsewhere (a random place, held for exponential 0.5 s) for as long on average.
class TrackerBody : public Body {
 public:
  void on_tick(BodyContext& ctx) override {
    auto& r = ctx.rng();
    const double now = ctx.now();
    if (now >= switch_) {
      on_hand_ = !on_hand_;
      switch_ = now - 1.5 * std::log(1 - r.uniform(0, 0.999));
    }
    double t;
    std::vector<double> h;
    if (!actors::payload_values(ctx.latest(ctx.port("HAND")), t, h)) return;
    if (on_hand_) {
      for (auto& v : h) v += 0.3 * (r.uniform(-1, 1) + r.uniform(-1, 1));
    } else {
      if (now >= junk_until_) {
        junk_ = {r.uniform(0, 128), r.uniform(0, 128)};
        junk_until_ = now - 0.5 * std::log(1 - r.uniform(0, 0.999));
      }
      h = junk_;
    }
    ctx.emit("STATE.track", vec(now, h));
  }

 private:
  bool on_hand_ = false;
  double switch_ = 0, junk_until_ = 0;
  std::vector<double> junk_{0, 0};
};

// Another process: a point that babbles on its own in 2-d.
class WalkerBody : public Body {
 public:
  void on_tick(BodyContext& ctx) override {
    if (ctx.now() >= next_) {
      v_ = {ctx.rng().uniform(-20, 20), ctx.rng().uniform(-20, 20)};
      next_ = ctx.now() + ctx.rng().uniform(0.3, 1.5);
    }
    for (int j = 0; j < 2; ++j) p_[j] = std::clamp(p_[j] + 0.02 * v_[j], 0.0, 128.0);
    ctx.emit("STATE.p", vec(ctx.now(), p_));
  }

 private:
  std::vector<double> p_{64, 64}, v_{0, 0};
  double next_ = 0;
};

// Emits the Vector v=a,b,... (NaN allowed) on OUT at 50 Hz while from <= t < until.
class EmitBody : public Body {
 public:
  explicit EmitBody(const msg::ModuleSpec& s)
      : from_(actors::param_double(s, "from", 0)), until_(actors::param_double(s, "until", 1e9)) {
    for (const auto& x : actors::param_list(s, "v", "")) v_.push_back(std::stod(x));
  }
  void on_tick(BodyContext& ctx) override {
    if (ctx.now() >= from_ - 1e-9 && ctx.now() < until_ - 1e-9) ctx.emit("OUT", vec(ctx.now(), v_));
  }

 private:
  double from_, until_;
  std::vector<double> v_;
};

// What the probe saw on each inport: count and last values.
struct Seen {
  std::map<std::string, int> count;
  std::map<std::string, std::vector<double>> last;
};
class ProbeBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    const auto& p = ctx.take(port);
    double t;
    std::vector<double> v;
    if (const auto* a = p.as<msg::Activation>()) v = {a->a()};
    else actors::payload_values(p, t, v);
    auto& seen = *ctx.services().get<Seen>("seen");
    const auto key = ctx.spec().name() + ":" + std::to_string(port);
    ++seen.count[key];
    seen.last[key] = v;
  }
};

actors::ModuleDecl ports(std::vector<msg::PortDecl> p, double hz) {
  actors::ModuleDecl d;
  d.ports = std::move(p);
  d.rate_hz = hz;
  return d;
}

const actors::KindRegistry& kinds() {
  using actors::inport;
  using actors::outport;
  using actors::type_of;
  using actors::vector_type;
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    testing::add_source_kind(r);
    r.add({"test/arm", "two-joint arm",
           [](const msg::ModuleSpec&) {
             return ports({outport("STATE.x", vector_type(2)), outport("STATE.hand", vector_type(2)),
                           inport("VEL.in", type_of("cog.msg.VelocityDrive", 2))},
                          50);
           },
           [](const msg::ModuleSpec&) { return std::make_unique<ArmBody>(); }});
    r.add({"test/tracker", "hand tracker with junk",
           [](const msg::ModuleSpec&) { return ports({inport("HAND", vector_type(2)), outport("STATE.track", vector_type(2))}, 50); },
           [](const msg::ModuleSpec&) { return std::make_unique<TrackerBody>(); }});
    r.add({"test/walker", "another process",
           [](const msg::ModuleSpec&) { return ports({outport("STATE.p", vector_type(2))}, 50); },
           [](const msg::ModuleSpec&) { return std::make_unique<WalkerBody>(); }});
    r.add({"test/emit", "emits a vector",
           [](const msg::ModuleSpec&) { return ports({outport("OUT", vector_type(0))}, 50); },
           [](const msg::ModuleSpec& s) { return std::make_unique<EmitBody>(s); }});
    r.add({"test/probe", "records what arrives",
           [](const msg::ModuleSpec&) {
             return ports({inport("VEC", vector_type(0)), inport("ACT", type_of("cog.msg.Activation")),
                           inport("VEL.in", type_of("cog.msg.VelocityDrive"))},
                          0);
           },
           [](const msg::ModuleSpec&) { return std::make_unique<ProbeBody>(); }});
    return r;
  }();
  return reg;
}

const std::string kModeller = hashed_name(prefix::kTransformModeller, transform_modeller_description("arm:STATE.x", "tracker:STATE.track"));
const std::string kTransformer = hashed_name(prefix::kTransformer, transformer_description("arm:STATE.x", "tracker:STATE.track"));

std::string status_of(actors::Runtime& rt, const std::string& name) {
  const auto ls = rt.ls();
  for (const auto& m : ls.modules())
    if (m.spec().name() == name) return m.status();
  return "(not running)";
}

// The robot of the tests: arm, tracker, walker, age, the proto-transform-modeller; the
// transformer it makes drives the arm directly (controller=arm).
struct Robot : testing::Fixture {
  std::shared_ptr<Seen> seen = std::make_shared<Seen>();
  explicit Robot(std::uint64_t seed) : testing::Fixture(seed, kinds()) { rt.services().put("seen", seen); }
  void boot() {
    ok(rt.spawn("age", "age", {{"rate", "1"}}));
    ok(rt.spawn("test/arm", "arm"));
    ok(rt.spawn("test/tracker", "tracker"));
    ok(rt.spawn("test/walker", "walker"));
    ok(rt.connect("arm:STATE.hand", "tracker:HAND"));
    ok(rt.spawn("pamet/proto-transform-modeller", "proto-transform-modeller",
                {{"xs", "arm:STATE.x"}, {"ys", "tracker:STATE.track,walker:STATE.p"}, {"wake_days", "0"},
                 {"child.batch", "600"}, {"child.restarts", "3"}, {"child.child.controller", "arm"}}));
    ok(rt.connect("age:STATE.age", "proto-transform-modeller:STATE.age"));
  }
  // RMS of the transformer's prediction against the true hand over a grid of poses
  // inside the joints' ranges (px; the babble seldom reaches the corners).
  double rms_against_truth(const TransformEmState& m) {
    double s = 0;
    int n = 0;
    for (double a = -0.75; a <= 0.751; a += 0.25)
      for (double b = 0.5; b <= 1.61; b += 0.22) {
        const auto y = predict(m.f, {a, b}), h = hand_px({a, b});
        s += std::pow(y[0] - h[0], 2) + std::pow(y[1] - h[1], 2);
        n += 2;
      }
    return std::sqrt(s / n);
  }
};

TEST(TransformModules, TheHandToImageTransformIsFoundWithoutLabelsAndReaches) {
  Robot f(5);
  f.boot();
  f.advance(150);  // the pair is judged related after ≈ 45 s; 600 pairs take ≈ 90 s more
  for (const auto& e : f.refusals()) ADD_FAILURE() << e;
  EXPECT_EQ(kModeller.substr(0, 10), "_XFMMod/0x");
  ASSERT_TRUE(f.reg.transform_diag.count(kModeller)) << status_of(f.rt, "proto-transform-modeller");
  EXPECT_EQ(f.reg.transform_diag.size(), 1u) << "the walker is another process: "
                                              << status_of(f.rt, "proto-transform-modeller");
  ASSERT_TRUE(f.reg.transformers.count(kTransformer)) << status_of(f.rt, kModeller);
  const auto& t = f.reg.transformers.at(kTransformer);
  EXPECT_EQ(t.x_ref, "arm:STATE.x");
  EXPECT_EQ(t.y_ref, "tracker:STATE.track");
  EXPECT_EQ(t.controller, "arm");
  const double rms = f.rms_against_truth(*t.model);
  std::cout << "[ measure  ] share " << t.model->share << ", sd " << std::sqrt(t.model->noise_var[0]) << " px, rms "
            << rms << " px against the truth; " << status_of(f.rt, kModeller) << "\n";
  EXPECT_NEAR(t.model->share, 0.5, 0.2);
  EXPECT_LT(rms, 3.0);
  bool logged = false;
  for (const auto& e : f.reg.events) logged = logged || (e.what == "transform-model" && e.name == kTransformer);
  EXPECT_TRUE(logged);

  // Predictor and classifier: STATE.yhat follows the hand; P(T | x, y) is high while the
  // tracker is on the hand, low on junk.
  f.ok(f.rt.spawn("test/probe", "probe"));
  f.ok(f.rt.spawn("test/probe", "truth"));
  f.ok(f.rt.spawn("test/probe", "track"));
  f.ok(f.rt.connect(kTransformer + ":STATE.yhat", "probe:VEC"));
  f.ok(f.rt.connect(kTransformer + ":AOUT.xy", "probe:ACT"));
  f.ok(f.rt.connect("arm:STATE.hand", "truth:VEC"));
  f.ok(f.rt.connect("tracker:STATE.track", "track:VEC"));
  int on = 0, off = 0, right_on = 0, right_off = 0;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    f.rt.advance(0.05, 0.005);
    const auto& yhat = f.seen->last["probe:0"];
    const auto& hand = f.seen->last["truth:0"];
    const auto& track = f.seen->last["track:0"];
    ASSERT_EQ(yhat.size(), 2u);
    ASSERT_TRUE(f.seen->last.count("probe:1")) << "no P(T|x,y)";
    worst = std::max(worst, std::hypot(yhat[0] - hand[0], yhat[1] - hand[1]));
    const bool tracking = std::hypot(track[0] - hand[0], track[1] - hand[1]) < 2;
    const double p = f.seen->last["probe:1"][0];
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    if (tracking) right_on += p > 0.5, ++on;
    else right_off += p < 0.5, ++off;
  }
  std::cout << "[ measure  ] predictor worst " << worst << " px over 10 s; classifier right " << right_on << "/" << on
            << " on the hand, " << right_off << "/" << off << " on junk\n";
  EXPECT_LT(worst, 8.0);  // one 20 ms message of lag at 0.8 rad/s is ≈ 1 px
  ASSERT_GT(on, 20);
  ASSERT_GT(off, 20);
  EXPECT_GE(right_on, 0.9 * on);
  EXPECT_GE(right_off, 0.9 * off);

  // Controller: a goal in the image (where the robot looks) on STATE.goal takes the hand there.
  auto reach = [](Robot& r, const std::vector<double>& goal) {
    std::ostringstream g;
    g << goal[0] << "," << goal[1];
    r.ok(r.rt.spawn("test/emit", "goal", {{"v", g.str()}}));
    r.ok(r.rt.connect("goal:OUT", kTransformer + ":STATE.goal"));
    r.rt.advance(3, 0.005);
    const auto hand = r.seen->last["truth:0"];
    r.ok(r.rt.control(actors::module_request(msg::ControlRequest::EXIT, "goal")));
    r.rt.advance(0.05, 0.005);
    return std::hypot(hand[0] - goal[0], hand[1] - goal[1]);
  };
  for (const auto& goal : {hand_px({-0.5, 0.7}), hand_px({0.6, 1.4}), hand_px({0.1, 0.6})}) {
    const double miss = reach(f, goal);
    std::cout << "[ measure  ] reach to (" << goal[0] << ", " << goal[1] << "): " << miss << " px off\n";
    EXPECT_LT(miss, 2.0);
  }
  EXPECT_NE(status_of(f.rt, kTransformer).find("velocity commands to arm"), std::string::npos) << status_of(f.rt, kTransformer);

  // The modeller goes on: its next batch refines the model (EM steps on the new pairs)
  // and sends it to the transformer on CTL.model, which takes it (version 2).
  f.advance(80);
  ASSERT_GE(f.reg.transformers.at(kTransformer).version, 2u) << status_of(f.rt, kModeller);
  bool refined = false;
  for (const auto& e : f.reg.events) refined = refined || (e.what == "transform-refined" && e.name == kTransformer);
  EXPECT_TRUE(refined);
  EXPECT_LT(f.rms_against_truth(*f.reg.transformers.at(kTransformer).model), 3.0);

  // A sok-space checkpoint holds the transformer's model (and the modeller's record);
  // restored into a fresh node, the registry read from sok space has the same model and
  // the transformer reaches again.
  const auto db = ::testing::TempDir() + "cog_xfm_" + std::to_string(::getpid());
  std::filesystem::remove_all(db);
  msg::ControlRequest dump;
  dump.set_op(msg::ControlRequest::DUMP);
  dump.set_db(db);
  f.ok(f.rt.control(dump));
  const auto before = read_registry(f.rt);
  Robot back(6);
  msg::ControlRequest restore;
  restore.set_op(msg::ControlRequest::RESTORE);
  restore.set_db(db);
  back.ok(back.rt.control(restore));
  const auto restored = read_registry(back.rt);
  ASSERT_TRUE(restored.transformers.count(kTransformer));
  EXPECT_EQ(to_bytes(*restored.transformers.at(kTransformer).model), to_bytes(*before.transformers.at(kTransformer).model));
  EXPECT_EQ(restored.transformers.at(kTransformer).version, before.transformers.at(kTransformer).version);
  ASSERT_TRUE(restored.transform_diag.count(kModeller));
  EXPECT_TRUE(restored.transform_diag.at(kModeller).found);
  const double miss = reach(back, hand_px({-0.2, 1.2}));  // (its probes came back too)
  std::cout << "[ measure  ] after restore, reach to the hand at (-0.2, 1.2): " << miss << " px off\n";
  EXPECT_LT(miss, 2.0);
  std::filesystem::remove_all(db);
}

// A trained model for the bad-input tests: the EM on clean samples of the arm.
std::string arm_model_hex() {
  Rng rng(2);
  SampleSet s;
  for (int i = 0; i < 300; ++i) {
    const std::vector<double> q{rng.uniform(kLo[0], kHi[0]), rng.uniform(kLo[1], kHi[1])};
    add_sample(s, q, hand_px(q));
  }
  TransformEmParams p;
  p.restarts = 2;
  return to_hex(to_bytes(run_em(p, make_loose_approx(LooseParams{}), s)));
}

TEST(TransformModules, ATransformerRefusesBadInputAndChangesNothing) {
  Robot f(1);
  // No model: it cannot predict before data; refused, nothing spawned.
  auto r = f.rt.spawn("pamet/transformer", "xfm", {{"x", "a:X"}});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("needs model=HEX"), std::string::npos) << r.error();
  EXPECT_FALSE(f.rt.spawn("pamet/transformer", "xfm", {{"model", "abcd"}}).ok()) << "bytes that do not decode";
  EXPECT_FALSE(f.rt.spawn("pamet/transformer", "xfm", {{"model", arm_model_hex()}, {"max_speed", "-1"}}).ok());
  EXPECT_EQ(f.rt.ls().modules_size(), 0);

  const auto hex = arm_model_hex();
  f.ok(f.rt.spawn("pamet/transformer", "_XFM/test", {{"model", hex}, {"controller", "probe"}}));
  f.ok(f.rt.spawn("test/probe", "probe"));
  f.ok(f.rt.connect("_XFM/test:STATE.yhat", "probe:VEC"));
  // A velocity before any x: refused, no joint velocity.
  f.ok(f.rt.spawn("test/source", "ydot", {{"dim", "2"}, {"a", "1"}, {"until", "0.5"}}));
  f.ok(f.rt.connect("ydot:OUT", "_XFM/test:VEL.in"));
  // Mismatched dimensions are refused at the connection, naming both types.
  f.ok(f.rt.spawn("test/emit", "x3", {{"v", "0.1,0.2,0.3"}}));
  r = f.rt.connect("x3:OUT", "_XFM/test:STATE.x");  // Vector (open) into Vector[2]: the port takes it; the body refuses it
  f.rt.advance(1.0, 0.005);
  EXPECT_EQ(f.seen->count["probe:2"], 0) << "no VEL.out before an x";
  EXPECT_EQ(f.seen->count["probe:0"], 0) << "no prediction from a 3-value x";
  auto st = status_of(f.rt, "_XFM/test");
  EXPECT_NE(st.find("refused"), std::string::npos) << st;
  f.ok(f.rt.control(actors::module_request(msg::ControlRequest::EXIT, "x3")));
  // NaN x: refused, no prediction; a good x afterwards is predicted.
  f.ok(f.rt.spawn("test/emit", "xnan", {{"v", "nan,0.5"}, {"until", "2"}}));
  f.ok(f.rt.connect("xnan:OUT", "_XFM/test:STATE.x"));
  f.rt.advance(0.8, 0.005);
  EXPECT_EQ(f.seen->count["probe:0"], 0);
  st = status_of(f.rt, "_XFM/test");
  EXPECT_NE(st.find("not finite"), std::string::npos) << st;
  f.ok(f.rt.spawn("test/emit", "xok", {{"v", "0.2,1.0"}, {"from", "2.5"}}));
  f.ok(f.rt.connect("xok:OUT", "_XFM/test:STATE.x"));
  f.rt.advance(1.0, 0.005);
  ASSERT_GT(f.seen->count["probe:0"], 0);
  const auto want = hand_px({0.2, 1.0});
  EXPECT_NEAR(f.seen->last["probe:0"][0], want[0], 0.5);
  EXPECT_NEAR(f.seen->last["probe:0"][1], want[1], 0.5);
  // A goal that is not finite, or of y's size + 1: refused, counted, no joint velocity.
  const long refused_before = f.seen->count["probe:2"];
  f.ok(f.rt.spawn("test/emit", "gnan", {{"v", "nan,40"}, {"from", "3.6"}, {"until", "4.2"}}));
  f.ok(f.rt.spawn("test/emit", "g3", {{"v", "40,40,1"}, {"from", "4.3"}, {"until", "4.9"}}));
  f.ok(f.rt.connect("gnan:OUT", "_XFM/test:STATE.goal"));
  r = f.rt.connect("g3:OUT", "_XFM/test:STATE.goal");  // Vector (open) into Vector[2]: the body refuses it
  f.rt.advance(2.5, 0.005);
  EXPECT_EQ(f.seen->count["probe:2"], refused_before) << "no VEL.out for a bad goal";
  st = status_of(f.rt, "_XFM/test");
  EXPECT_NE(st.find("a goal of"), std::string::npos) << st;
  // Its model is unchanged by all of it.
  EXPECT_EQ(to_bytes(*read_registry(f.rt).transformers.at("_XFM/test").model), to_bytes(transform_em_state_from_bytes(from_hex(hex))));
}

TEST(TransformModules, AModellerRefusesNonFiniteAndResizedSamples) {
  Robot f(1);
  EXPECT_FALSE(f.rt.spawn("pamet/transform-modeller", "m", {{"x", "a:X"}}).ok()) << "no y=";
  EXPECT_FALSE(f.rt.spawn("pamet/transform-modeller", "m", {{"x", "a:X"}, {"y", "b:Y"}, {"approximator", "spline"}}).ok());
  EXPECT_FALSE(f.rt.spawn("pamet/transform-modeller", "m", {{"x", "a:X"}, {"y", "b:Y"}, {"batch", "5"}}).ok());
  EXPECT_FALSE(f.rt.spawn("pamet/proto-transform-modeller", "p", {{"xs", "a:X"}}).ok()) << "no ys=";
  EXPECT_FALSE(f.rt.spawn("pamet/proto-transform-modeller", "p", {{"xs", "a:X"}, {"ys", "b:Y"}, {"threshold", "2"}}).ok());
  EXPECT_EQ(f.rt.ls().modules_size(), 0);
  f.ok(f.rt.spawn("pamet/transform-modeller", "_XFMMod/test", {{"x", "x:OUT"}, {"y", "y:OUT"}, {"batch", "20"}}));
  f.ok(f.rt.spawn("test/emit", "x", {{"v", "0.1,0.2"}, {"until", "1"}}));
  f.ok(f.rt.spawn("test/emit", "xnan", {{"v", "nan,0.2"}, {"from", "1"}, {"until", "2"}}));
  f.ok(f.rt.spawn("test/emit", "x3", {{"v", "0.1,0.2,0.3"}, {"from", "2"}}));
  f.ok(f.rt.spawn("test/emit", "y", {{"v", "5,6"}}));
  for (const auto* src : {"x", "xnan", "x3"}) f.ok(f.rt.connect(std::string(src) + ":OUT", "_XFMMod/test:STATE.x"));
  f.ok(f.rt.connect("y:OUT", "_XFMMod/test:STATE.y"));
  f.rt.advance(1.5, 0.005);
  auto st = status_of(f.rt, "_XFMMod/test");
  EXPECT_NE(st.find("refused a sample"), std::string::npos) << st;
  EXPECT_NE(st.find("non-finite"), std::string::npos) << st;
  f.rt.advance(1.5, 0.005);
  st = status_of(f.rt, "_XFMMod/test");
  EXPECT_NE(st.find("refused a sample"), std::string::npos) << st;
  // 10 good pairs (1 s at 10 Hz) and no batch: no record, no transformer.
  const auto reg = read_registry(f.rt);
  EXPECT_EQ(reg.transform_diag.at("_XFMMod/test").batches, 0);
  EXPECT_TRUE(reg.transformers.empty());
}

// Without controller=, a transformer finds the _CTRL/ of its x in sok space and drives
// it: its VEL.out goes to the controller's VEL.in (the path the actors' VEL.out takes).
TEST(TransformModules, ATransformerDrivesTheControllerOfItsX) {
  Robot f(1);
  MoverModel m;
  m.mover = "m0";
  m.state = "arm:STATE.x";
  m.m = {0.1, 0.0};
  m.r2 = {0.9, 0.9};
  m.axes = {true, true};
  auto m1 = m;
  m1.mover = "m1";
  m1.m = {0.0, 0.1};
  f.ok(f.rt.spawn("test/arm", "arm"));
  f.ok(f.rt.spawn("pamet/controller", "_CTRL/test",
                  {{"models", to_hex(to_bytes(m)) + "," + to_hex(to_bytes(m1))}, {"state", "arm:STATE.x"}, {"movers", "mv/m0,mv/m1"}}));
  f.ok(f.rt.spawn("test/probe", "probe"));
  f.ok(f.rt.connect("_CTRL/test:ACT.0", "probe:ACT"));
  f.ok(f.rt.connect("_CTRL/test:ACT.1", "probe:ACT"));
  f.ok(f.rt.spawn("pamet/transformer", "_XFM/test", {{"model", arm_model_hex()}, {"x", "arm:STATE.x"}, {"find_s", "1"}}));
  f.ok(f.rt.connect("arm:STATE.x", "_XFM/test:STATE.x"));
  f.rt.advance(0.5, 0.005);
  const auto reg = read_registry(f.rt);
  ASSERT_TRUE(reg.transformers.count("_XFM/test"));
  EXPECT_EQ(reg.transformers.at("_XFM/test").controller, "_CTRL/test");
  // A y velocity along the image's u axis becomes joint velocities the controller turns
  // into a mover's activation.
  f.ok(f.rt.spawn("test/source", "ydot", {{"dim", "2"}, {"a", "20"}, {"from", "0.6"}, {"until", "1.0"}}));
  f.ok(f.rt.connect("ydot:OUT", "_XFM/test:VEL.in"));
  f.rt.advance(1.0, 0.005);
  EXPECT_GT(f.seen->count["probe:1"], 10) << status_of(f.rt, "_XFM/test");
  EXPECT_NE(status_of(f.rt, "_XFM/test").find("velocity commands to _CTRL/test"), std::string::npos)
      << status_of(f.rt, "_XFM/test");
}

}  // namespace
}  // namespace cog::pamet
