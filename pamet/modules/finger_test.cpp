// The one-finger toy robot of thesis §5.1 through the real modules, in virtual time:
// pamet/finger-body, its movers, the proto-mover-modeller, proto-controller,
// proto-action-modeller and proto-trigger-modeller, emo/happy, and a trainer that
// squeezes when the finger points, then taps the outer finger at each action's onset
// and squeezes after it. The modules learn mover models (on θ, none on touch), a
// controller, a pointing action model with its actor, and a trigger on the tap; then a
// tap makes the curled finger point within 2 s while without a tap it rarely does.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "pamet/modules/finger_body.hpp"
#include "pamet/modules/test_support.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;
using testing::vec;

constexpr std::size_t kThumbInner = 0, kFingerInner = 2, kFingerOuter = 3;
constexpr double kPoint = 0.0;     // the posture the trainer rewards (rad)
constexpr double kNear = 0.1;      // "pointing": |θ − kPoint| below this (rad)
constexpr double kTestEvery = 12;  // test phase: one trial each 12 s
constexpr double kCurled = -0.8;   // where the trainer curls the finger before a trial (rad)
constexpr double kSettle = 300;    // rest between the trigger's appearance and the first trial (s)

// What the trainer did and saw.
struct FingerLog {
  struct Row { double t, theta; };
  std::vector<Row> rows;              // 50 Hz
  std::vector<double> taps_test;      // test phase: tap onsets
  std::vector<double> quiet_test;     // test phase: starts of tap-free control windows
  int rewards = 0, cue_taps = 0;
  double test_from = -1;
  std::string phase;
};

// The trainer's four phases follow what the registry holds: nothing until a controller
// exists; squeezes at the pointing posture until an actor exists; then (movers at half
// rate) a tap on the outer finger 0.1 s after an actor's onset and a squeeze 1 s after
// its end, until a trigger exists; then the test: movers still, no rewards; each 12 s
// the trainer curls the finger (its hand, 3 s), lets go and taps 1 s later (trial: does
// it point within 2 s?), curls it again and leaves it alone for a 2 s control window.
// The trials begin after a 300 s rest, when the actor's random self-activation (e-folding
// 300 s here, as in the scenarios) has decayed.
class FingerTrainerBody : public Body {
 public:
  void start(BodyContext& ctx) override {
    finger_ = ctx.port("STATE.finger");
    touch_ = ctx.port("CTL.touch");
    scale_ = ctx.port("CTL.rate_scale");
    guide_ = ctx.port("CTL.guide");
  }
  // The registry as sok space holds it, read at each step: the controllers, and the
  // actors and triggers (not the mover modellers' large records).
  void on_reply(BodyContext&, int tag, const msg::ControlReply& r) override {
    if (!r.ok()) return;
    auto now = registry_of(r);
    if (tag == 0) reg_.controllers = std::move(now.controllers);
    else {
      reg_.actors = std::move(now.actors);
      reg_.triggers = std::move(now.triggers);
    }
  }
  void on_tick(BodyContext& ctx) override {
    auto controllers = find_request("_CTRL/");
    controllers.set_with_params(false);
    ctx.control(controllers, 0);
    ctx.control(find_request("_P"), 1);
    const auto& reg = reg_;
    auto& log = *ctx.services().get<FingerLog>("finger");
    const double now = ctx.now();
    double t;
    std::vector<double> q;
    if (!actors::payload_values(ctx.latest(finger_), t, q) || q.size() != 1) q = {NAN};
    log.rows.push_back({now, q[0]});
    bool acting = false;
    for (const auto& [n, a] : reg.actors) acting = acting || a.active;
    if (reg.controllers.empty()) {
      log.phase = "moving";
    } else if (reg.actors.empty()) {
      log.phase = "posture";
      if (std::fabs(q[0] - kPoint) < kNear && now >= next_reward_) squeeze(now, log);
    } else if (reg.triggers.empty()) {
      log.phase = "cue";
      ctx.emit(scale_, vec(now, {0.5}));
      if (acting && !acting_prev_) {
        tap_from_ = now + 0.1;
        tap_until_ = tap_from_ + 1.0;
        ++log.cue_taps;
      }
      if (!acting && acting_prev_) squeeze_at_ = now + 1.0;
      if (squeeze_at_ > 0 && now >= squeeze_at_) {
        squeeze(now, log);
        squeeze_at_ = -1;
      }
    } else {
      log.phase = "test";
      ctx.emit(scale_, vec(now, {0.0}));
      if (log.test_from < 0) {
        log.test_from = now;
        next_trial_ = now + kSettle;
      }
      if (now >= next_trial_) {
        tap_from_ = now;
        tap_until_ = now + 1.0;
        log.taps_test.push_back(now);
        log.quiet_test.push_back(now + 6);  // after the second curl
        next_trial_ = now + kTestEvery;
      }
      // Curl in [trial − 3, trial) and [trial + 3, trial + 6).
      const double since = now - (next_trial_ - kTestEvery);
      const double until = next_trial_ - now;
      if ((until > 0 && until <= 3) || (log.taps_test.size() && since >= 3 && since < 6))
        ctx.emit(guide_, vec(now, {kCurled, 1.0}));
    }
    acting_prev_ = acting;
    std::vector<double> touch(6, 0.0);
    if (now < squeeze_until_) touch[kFingerInner] = touch[kThumbInner] = 1.0;
    if (now >= tap_from_ && now < tap_until_) touch[kFingerOuter] = 0.6;
    ctx.emit(touch_, vec(now, touch));
  }

 private:
  void squeeze(double now, FingerLog& log) {
    squeeze_until_ = now + 0.5;
    next_reward_ = now + 5.0;
    ++log.rewards;
  }
  std::size_t finger_ = 0, touch_ = 0, scale_ = 0, guide_ = 0;
  double next_reward_ = 0, squeeze_until_ = -1, squeeze_at_ = -1, tap_from_ = -1, tap_until_ = -1, next_trial_ = 0;
  bool acting_prev_ = false;
  ModelRegistry reg_;
};

const actors::KindRegistry& kinds() {
  static actors::KindRegistry reg = [] {
    actors::KindRegistry r;
    actors::register_generic_kinds(r);
    register_pamet_kinds(r);
    r.add({"test/finger-trainer", "the §5.1 trainer",
           [](const msg::ModuleSpec&) {
             actors::ModuleDecl d;
             d.ports.push_back(actors::inport("STATE.finger", actors::vector_type(1)));
             d.ports.push_back(actors::outport("CTL.touch", actors::vector_type(6)));
             d.ports.push_back(actors::outport("CTL.rate_scale", actors::vector_type(1)));
             d.ports.push_back(actors::outport("CTL.guide", actors::vector_type(2)));
             d.rate_hz = 50;
             return d;
           },
           [](const msg::ModuleSpec&) { return std::make_unique<FingerTrainerBody>(); }});
    return r;
  }();
  return reg;
}

// One run: boot, learn until a trigger exists (at most 4000 s), then 20 test trials.
struct FingerRun : testing::Fixture {
  std::shared_ptr<FingerLog> log = std::make_shared<FingerLog>();
  explicit FingerRun(std::uint64_t seed) : testing::Fixture(seed, kinds()) {
    rt.services().put("finger", log);
    ok(rt.spawn("age", "age", {{"rate", "20"}}));  // proto-modules wake at 0.05 d: after 216 s
    ok(rt.spawn("pamet/finger-body", "finger"));
    ok(rt.spawn("pamet/movers", "movers/finger", {{"group", "finger"}, {"base_rate", "0.3"}}));
    ok(rt.spawn("test/finger-trainer", "trainer"));
    ok(rt.spawn("emo/happy", "emo/happy"));
    ok(rt.spawn("pamet/proto-mover-modeller", "proto-mover-modeller",
                {{"movers", "movers/finger:finger"},
                 {"states", "finger:STATE.finger,finger:STATE.tactile"},
                 {"child.batch_s", "120"},
                 {"child.max_batches", "2"}}));
    ok(rt.spawn("pamet/proto-controller", "proto-controller", {{"settle_s", "60"}}));
    ok(rt.spawn("pamet/proto-action-modeller", "proto-action-modeller", {{"child.child.rate_decay_s", "300"}}));
    ok(rt.spawn("pamet/proto-trigger-modeller", "proto-trigger-modeller",
                {{"stimuli", "finger:STATE.tactile"}, {"child.lag_max_s", "0.5"}}));
    for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
             {"movers/finger:CMD.muscles", "finger:CMD.muscles"},
             {"trainer:CTL.touch", "finger:CTL.touch"},
             {"trainer:CTL.guide", "finger:CTL.guide"},
             {"trainer:CTL.rate_scale", "movers/finger:CTL.rate_scale"},
             {"finger:STATE.finger", "trainer:STATE.finger"},
             {"finger:STATE.tactile", "emo/happy:STATE.tactile"},
             {"age:STATE.age", "proto-mover-modeller:STATE.age"},
             {"age:STATE.age", "proto-controller:STATE.age"},
             {"age:STATE.age", "proto-action-modeller:STATE.age"},
             {"age:STATE.age", "proto-trigger-modeller:STATE.age"}})
      ok(rt.connect(a, b));
    while (log->test_from < 0 && rt.now() < 4000) advance(10);
    // 20 trials: the first kSettle after the trainer saw the trigger; the last one's
    // control window ends 8 s after it, before a 21st.
    if (log->test_from >= 0)
      advance(log->test_from + kSettle + 19 * kTestEvery + 8.5 - rt.now());
  }
  // When θ first comes within kNear of `goal` in [from, from + 2 s) (s after from; NaN: not).
  double points(double from, double goal) const {
    for (const auto& r : log->rows)
      if (r.t >= from && r.t < from + 2.0 && std::fabs(r.theta - goal) < kNear) return r.t - from;
    return NAN;
  }
  double rate(const std::vector<double>& starts, double goal) const {
    int n = 0;
    for (double t : starts) n += std::isfinite(points(t, goal));
    return starts.empty() ? NAN : static_cast<double>(n) / starts.size();
  }
  // Every learning event and the θ trace, for comparing runs.
  std::string fingerprint() const {
    std::ostringstream o;
    o.precision(17);
    for (const auto& e : reg.events) o << e.t << ' ' << e.what << ' ' << e.name << ' ' << e.detail << '\n';
    for (const auto& r : log->rows) o << r.theta << '\n';
    return o.str();
  }
};

TEST(FingerRobotModules, LearnsToPointAndToPointWhenTapped) {
  FingerRun run(2003);
  for (const auto& e : run.refusals()) ADD_FAILURE() << e;
  auto& reg = run.reg;
  // Mover models on θ for both movers, none on touch.
  int on_theta = 0;
  for (const auto& [n, m] : reg.movers) {
    EXPECT_EQ(m.state_ref, "finger:STATE.finger") << n << " models touch";
    on_theta += m.state_ref == "finger:STATE.finger";
    if (m.model.mover == "curl") EXPECT_LT(m.model.m[0], -0.2);
    if (m.model.mover == "extend") EXPECT_GT(m.model.m[0], 0.2);
  }
  EXPECT_EQ(on_theta, 2);
  EXPECT_EQ(reg.mover_diag.size(), 4u) << "2 movers x {finger, tactile}";
  ASSERT_EQ(reg.controllers.size(), 1u);
  // An action model near pointing, its actor, a trigger on the outer finger.
  ASSERT_FALSE(reg.actors.empty()) << "no action model";
  for (const auto& [n, a] : reg.actors) {
    EXPECT_EQ(n.substr(0, 7), "_PCA/0x");
    EXPECT_NEAR(goal_offset(a.model)[0], kPoint, 0.3) << n;
  }
  ASSERT_FALSE(reg.triggers.empty()) << "no trigger after " << run.rt.now() << " s (phase " << run.log->phase << ", "
                                     << run.log->cue_taps << " cue taps, " << run.log->rewards << " rewards)";
  for (const auto& [n, tr] : reg.triggers) {
    EXPECT_EQ(n.substr(0, 7), "_PTG/0x");
    EXPECT_TRUE(tr.model.axes[kFingerOuter]) << n << " does not claim the tap";
    EXPECT_FALSE(tr.model.axes[kFingerInner]) << n << ": the squeeze is the reward, not the cue";
  }
  // The test: taps make the curled finger point within 2 s; without taps it rarely does.
  ASSERT_EQ(run.log->taps_test.size(), 20u);
  for (double t : run.log->taps_test) {
    double theta = NAN;
    for (const auto& r : run.log->rows)
      if (r.t <= t) theta = r.theta;
    EXPECT_LT(theta, kPoint - 2 * kNear) << "the finger was not curled before the tap at " << t;
  }
  // "Pointing": within kNear of the posture the triggered actor learned (itself near the
  // rewarded one; its pursuit ends within its 0.05 threshold of it).
  const auto& actor = reg.actors.at(reg.triggers.begin()->second.actor);
  const double goal = goal_offset(actor.model)[0];
  EXPECT_NEAR(goal, kPoint, 2 * kNear);
  const double hit = run.rate(run.log->taps_test, goal), quiet = run.rate(run.log->quiet_test, goal);
  double latency = 0;  // mean time from tap onset to pointing, over the hits (s)
  int hits = 0;
  for (double t : run.log->taps_test)
    if (std::isfinite(run.points(t, goal))) {
      latency += run.points(t, goal);
      ++hits;
    }
  std::cout << "[ measure  ] trigger at " << run.log->test_from << " s robot time, " << reg.actors.size() << " actors, "
            << reg.triggers.size() << " triggers, " << run.log->rewards << " rewards, goal " << goal << " rad; pointing within 2 s: after a tap "
            << hit << " (mean " << (hits ? latency / hits : NAN) << " s), without " << quiet << " (20 trials)\n";
  EXPECT_GE(hit, 0.9);
  EXPECT_LE(quiet, 0.1);
}

TEST(FingerRobotModules, SameSeedSameRun) {
  const auto a = FingerRun(7).fingerprint(), b = FingerRun(7).fingerprint();
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, FingerRun(8).fingerprint()) << "another seed, another run";
}

TEST(FingerRobotModules, BadInputIsRefused) {
  testing::Fixture f(1, kinds());
  const auto r = f.rt.spawn("pamet/finger-body", "finger", {{"rest", "2"}});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("lo < rest < hi"), std::string::npos) << r.error();
  EXPECT_FALSE(f.rt.spawn("pamet/finger-body", "finger", {{"guide_rate", "nan"}}).ok());
  EXPECT_EQ(f.rt.ls().modules_size(), 0);
}

}  // namespace
}  // namespace cog::pamet
