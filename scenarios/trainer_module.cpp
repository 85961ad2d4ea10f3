#include "scenarios/trainer_module.hpp"

#include <cmath>
#include <memory>
#include <set>

#include "actors/payload.hpp"
#include "actors/requests.hpp"
#include "common/check.hpp"
#include "devices/modules/sim_world.hpp"
#include "messages/payloads.pb.h"
#include "scenarios/lesson.hpp"
#include "scenarios/robot_plan.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::pamet {
namespace {

using actors::Body;
using actors::BodyContext;
using actors::ModuleDecl;
using actors::param_string;

constexpr int kReadEvery = 25;  // ticks (50 Hz) between readings of sok space: twice a second
constexpr int kProgressEvery = 250;  // ticks between progress notes in parameter memory (5 s)
constexpr int kRead = 1, kFinalRead = 2, kConnect = 3;

actors::Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return actors::make_payload(std::move(m));
}

std::vector<double> values(BodyContext& ctx, std::size_t port) {
  double t;
  std::vector<double> v;
  if (!actors::payload_values(ctx.latest(port), t, v)) v.clear();
  return v;
}

struct TrainerConfig {
  scenario::Scenario lesson;
  std::string body;
  bool fast;
  std::uint64_t seed;
};

TrainerConfig config(const msg::ModuleSpec& s) {
  TrainerConfig c;
  c.lesson = parse_scenario(param_string(s, "lesson", ""), s.name() + "'s lesson");
  c.body = param_string(s, "body", kCogBody);
  COG_REQUIRE(c.body == kCogBody || c.body == kKinematicBody, s.name() << ": body is cog or kinematic, got '" << c.body << "'");
  const auto fast = actors::param_int(s, "fast", 0);
  COG_REQUIRE(fast == 0 || fast == 1, s.name() << ": fast is 0 or 1");
  c.fast = fast == 1;
  const auto seed = actors::param_int(s, "seed", 1);
  COG_REQUIRE(seed >= 0, s.name() << ": seed must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  for (const char* port : {"arm", "hand"}) actors::split_port_ref(param_string(s, port, ""));
  return c;
}

class TrainerBody : public Body {
 public:
  explicit TrainerBody(const msg::ModuleSpec& s) : c_(config(s)) {}

  void start(BodyContext& ctx) override {
    arm_ = ctx.port("STATE.arm");
    hand_ = ctx.port("STATE.hand");
    actors_ = ctx.port("ACT.actors");
    touch_ = ctx.port("CTL.touch");
    show_ = ctx.port("CTL.show");
    guide_ = ctx.port("CTL.guide");
    scale_ = ctx.port("CTL.rate_scale");
    cameras_ = ctx.port("CTL.cameras");
    report_ = ctx.port("STATE.report");
    if (!ctx.params().empty()) {
      const auto j = nlohmann::json::parse(ctx.params(), nullptr, false);
      if (j.is_object() && j.contains("result")) {
        done_ = true;
        ctx.set_status("lesson " + c_.lesson.name() + " done");
        return;
      }
    }
    lesson_ = std::make_unique<Lesson>(c_.lesson, c_.body, c_.fast, c_.seed, param_string(ctx.spec(), "arm", ""),
                                       param_string(ctx.spec(), "hand", ""));
    for (const char* k : {"squeeze_n", "distance_m", "tilt", "tap_s"}) {
      const auto v = param_string(ctx.spec(), k, "");
      if (!v.empty()) hands_[k] = v;
    }
    effector_params(hands_);  // bad settings: the body fails at start, saying why
    ctx.set_status(ctx.params().empty() ? "lesson " + c_.lesson.name() + " begins"
                                        : "lesson " + c_.lesson.name() + " begun again (the trainer was restarted)");
  }

  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != actors_ || !lesson_) return;
    const auto* a = ctx.take(port).as<msg::Activation>();
    if (a && !a->source().empty() && std::isfinite(a->t())) lesson_->heard(a->source(), a->t());
  }

  void on_tick(BodyContext& ctx) override {
    if (done_ || !lesson_ || finishing_ || !in_the_room(ctx)) return;
    const double now = ctx.now();
    if (ticks_++ % kReadEvery == 0) {
      ctx.control(find_request("_", cache_), kRead);
      ctx.emit(cameras_, vec(now, {lesson_->shows() || !lesson_->started() ? 1.0 : 0.0}));
    }
    const int phase = lesson_->phase();
    TrainerInput in{now, values(ctx, arm_), values(ctx, hand_)};
    const auto out = lesson_->step(in);
    if (lesson_->done()) {
      finishing_ = true;  // one last reading of sok space, then the result
      ctx.control(find_request("_", cache_), kFinalRead);
      return;
    }
    if (lesson_->phase() != phase || ticks_ % kProgressEvery == 0) {
      ctx.save_params(nlohmann::json{{"progress", lesson_->progress(now)}}.dump());
      ctx.emit(cameras_, vec(now, {lesson_->shows() ? 1.0 : 0.0}));
      ctx.set_status("lesson " + c_.lesson.name() + ": phase " + lesson_->scenario().phases(lesson_->phase()).name() +
                     " (" + std::to_string(lesson_->phase() + 1) + " of " + std::to_string(c_.lesson.phases_size()) + ")");
    }
    if (c_.body == kKinematicBody) {  // the stand-in's senses are what the trainer does and shows
      ctx.emit(touch_, vec(now, out.tactile));
      ctx.emit(show_, vec(now, out.visual));
      if (out.guide_target.size() == 8 && out.guide_weight.size() == 8) {
        auto g = out.guide_target;
        g.insert(g.end(), out.guide_weight.begin(), out.guide_weight.end());
        ctx.emit(guide_, vec(now, g));
      }
    }
    if (out.mover_rate_scale >= 0) ctx.emit(scale_, vec(now, {out.mover_rate_scale}));
  }

  void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& r) override {
    if (tag == kConnect || !lesson_ || done_) return;
    if (!r.ok()) {
      ctx.set_status("cannot read sok space: " + r.error());
      return;
    }
    lesson_->observe(registry_of(r, nullptr, &cache_), ctx.now());
    watch_new_actors(ctx);
    wire_reach_goals(ctx);
    if (tag == kFinalRead) finish(ctx);
  }

 private:
  // On the Cog body the trainer's hands act through the node's SimWorld; a real-time node
  // starts its modules concurrently, so it waits for sim/world to have made it.
  bool in_the_room(BodyContext& ctx) {
    if (c_.body != kCogBody || hands_on_) return true;
    auto world = ctx.services().find<devices::SimWorld>(devices::kSimWorldService);
    if (!world) {
      ctx.set_status("waiting for sim/world to make the simulated body");
      return false;
    }
    auto ep = effector_params(hands_);
    ep.seed = c_.seed;  // the random places in reach
    lesson_->set_effector(std::make_shared<SimEffector>(world, ep));
    hands_on_ = true;
    return true;
  }
  // Every actor's AOUT.active reaches ACT.actors (the trainer cues actions as they begin).
  void watch_new_actors(BodyContext& ctx) {
    for (const auto& [name, a] : lesson_->registry().actors)
      if (!a.expired && watched_.insert(name).second)
        ctx.control(actors::connect_request(name + ":AOUT.active", ctx.spec().name() + ":ACT.actors"), kConnect);
  }
  // Phase.reach_where_looking: each transformer's y (what the robot looks at) is its
  // STATE.goal through the phase; the connections go when such a phase is over.
  void wire_reach_goals(BodyContext& ctx) {
    const int ph = lesson_->phase();
    const bool on = ph >= 0 && !lesson_->done() && lesson_->scenario().phases(ph).reach_where_looking();
    if (on) {
      for (const auto& [name, t] : lesson_->registry().transformers)
        if (!t.y_ref.empty() && goal_wired_.emplace(t.y_ref, name + ":STATE.goal").second)
          ctx.control(actors::connect_request(t.y_ref, name + ":STATE.goal"), kConnect);
      return;
    }
    for (const auto& [src, dst] : goal_wired_) {
      auto req = actors::connect_request(src, dst);
      req.set_op(msg::ControlRequest::DISCONNECT);
      ctx.control(req, kConnect);
    }
    goal_wired_.clear();
  }
  void finish(BodyContext& ctx) {
    auto result = lesson_->result(ctx.now());
    ctx.save_params(nlohmann::json{{"result", result}}.dump());
    msg::Text t;
    t.set_t(ctx.now());
    t.set_text(result.dump());
    ctx.emit(report_, actors::make_payload(std::move(t)));
    done_ = true;
    std::string line = "lesson " + c_.lesson.name() + " done:";
    for (auto it = result["measurements"].begin(); it != result["measurements"].end(); ++it)
      line += " " + it.key() + "=" + it->dump();
    ctx.set_status(line);
  }

  TrainerConfig c_;
  std::unique_ptr<Lesson> lesson_;
  std::set<std::string> watched_;
  std::set<std::pair<std::string, std::string>> goal_wired_;  // (y, transformer:STATE.goal) connected
  RecordCache cache_;
  std::map<std::string, std::string> hands_;  // SimEffector's settings (Cog)
  bool hands_on_ = false;
  std::size_t arm_ = 0, hand_ = 0, actors_ = 0, touch_ = 0, show_ = 0, guide_ = 0, scale_ = 0, cameras_ = 0, report_ = 0;
  long ticks_ = 0;
  bool done_ = false, finishing_ = false;
};

ModuleDecl declare(const msg::ModuleSpec& s) {
  config(s);
  using actors::inport;
  using actors::outport;
  using actors::type_of;
  using actors::vector_type;
  ModuleDecl d;
  d.ports.push_back(inport("STATE.arm", vector_type(6)));
  d.ports.push_back(inport("STATE.hand", vector_type(2)));
  d.ports.push_back(inport("ACT.actors", type_of("cog.msg.Activation")));
  d.ports.push_back(outport("CTL.touch", vector_type(6)));
  d.ports.push_back(outport("CTL.show", vector_type(4)));
  d.ports.push_back(outport("CTL.guide", vector_type(16)));
  d.ports.push_back(outport("CTL.rate_scale", vector_type(1)));
  d.ports.push_back(outport("CTL.cameras", vector_type(1)));
  d.ports.push_back(outport("STATE.report", type_of("cog.msg.Text")));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_trainer_kind(actors::KindRegistry& reg) {
  actors::ModuleKind k{kTrainerKind, "the person teaching the robot: plays a lesson (a scenario file) on it", declare,
                       [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<TrainerBody>(s); }};
  k.needs = [](const msg::ModuleSpec& s) {
    return param_string(s, "body", kCogBody) == kCogBody ? std::string(devices::kSimWorldService) : std::string{};
  };
  reg.add(k);
}

}  // namespace cog::pamet
