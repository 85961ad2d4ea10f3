// pamet/proto-transform-modeller, pamet/transform-modeller (_XFMMod/), pamet/transformer
// (_XFM/) (thesis §5.3.5, §6.4, Fig. 5-8).
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/hash.hpp"
#include "pamet/comotion.hpp"
#include "pamet/modules/kinds_util.hpp"
#include "pamet/modules/transform_params.hpp"
#include "pamet/names.hpp"
#include "pamet/serialize.hpp"
#include "pamet/transform_controller.hpp"

namespace cog::pamet {
namespace {

using namespace kinds_detail;

constexpr int kSample = 10;  // timer tags
constexpr int kLeave = 11;
constexpr int kFindController = 12;

// The values on an inport and whether they are fresh (sent within stale_s of now, finite).
bool fresh_values(BodyContext& ctx, std::size_t port, double stale_s, std::vector<double>& v) {
  double t;
  if (!actors::payload_values(ctx.latest(port), t, v) || v.empty() || t < ctx.now() - stale_s) return false;
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// --------------------------------------------------- proto-transform-modeller
// xs=MODULE:PORT,... × ys=MODULE:PORT,...: samples every stream at sample_hz on its own
// inports X.<i>, Y.<j> (it connects them itself), judges each pair once a second by the
// co-motion test (comotion.hpp) and spawns a _XFMMod/ for a pair that looks related. The
// pairs it spawned for are kept in parameter memory (one per line): never twice.
class ProtoTransformModellerBody : public ProtoBody {
 public:
  explicit ProtoTransformModellerBody(const msg::ModuleSpec& s)
      : ProtoBody(s, "proto-transform-modeller", "_XFM", false), spec_(s), xs_(param_list(s, "xs", "")),
        ys_(param_list(s, "ys", "")), cp_(comotion_params(s)), period_(1.0 / param_double(s, "sample_hz", 10.0)) {}
  void start(BodyContext& ctx) override {
    ProtoBody::start(ctx);
    for (std::size_t i = 0; i < xs_.size(); ++i) in_x_.push_back(ctx.port("X." + std::to_string(i)));
    for (std::size_t j = 0; j < ys_.size(); ++j) in_y_.push_back(ctx.port("Y." + std::to_string(j)));
    tx_.resize(xs_.size());
    ty_.resize(ys_.size());
    std::istringstream in(ctx.params());
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) spawned_.insert(line);
    ctx.after(period_, kSample);
  }
  void on_timer(BodyContext& ctx, int tag) override {
    if (tag != kSample) return;
    ctx.after(period_, kSample);
    if (!awake(ctx)) return;
    for (std::size_t i = 0; i < xs_.size(); ++i) sample(ctx, in_x_[i], tx_[i]);
    for (std::size_t j = 0; j < ys_.size(); ++j) sample(ctx, in_y_[j], ty_[j]);
  }
  void work(BodyContext& ctx, ModelRegistry& reg) override {
    if (!wired_) {  // (again after a restart: "already connected" is harmless)
      for (std::size_t i = 0; i < xs_.size(); ++i) requests().connect(ctx, xs_[i], ctx.spec().name() + ":X." + std::to_string(i));
      for (std::size_t j = 0; j < ys_.size(); ++j) requests().connect(ctx, ys_[j], ctx.spec().name() + ":Y." + std::to_string(j));
      wired_ = true;
    }
    std::ostringstream rhos;
    for (std::size_t i = 0; i < xs_.size(); ++i)
      for (std::size_t j = 0; j < ys_.size(); ++j) {
        const auto key = xs_[i] + "|" + ys_[j];
        if (xs_[i] == ys_[j] || spawned_.count(key)) continue;
        rhos << "; rho " << key << " = " << comotion(tx_[i], ty_[j]);
        if (reg.transform_modelled.count(key) || !related(cp_, tx_[i], ty_[j])) continue;
        const auto name = hashed_name(prefix::kTransformModeller, transform_modeller_description(xs_[i], ys_[j]));
        auto params = child_params(spec_);
        params["x"] = xs_[i];
        params["y"] = ys_[j];
        requests().spawn(ctx, "pamet/transform-modeller", name, params);
        requests().connect(ctx, xs_[i], name + ":STATE.x");
        requests().connect(ctx, ys_[j], name + ":STATE.y");
        spawned_.insert(key);
        std::string memory;
        for (const auto& k : spawned_) memory += k + "\n";
        ctx.save_params(memory);
      }
    std::ostringstream st;
    st << spawned_.size() << " transform modellers" << rhos.str();
    if (bad_) st << "; " << bad_ << " bad samples";
    ctx.set_status(st.str() + requests().summary());
  }

 private:
  bool awake(BodyContext& ctx) {
    const auto a = values(ctx, age_);
    return !a.empty() && a[0] >= wake_days_;
  }
  // A stream without a usable value this instant repeats its last one (speed 0), so
  // every trace gets one speed per instant and the traces stay aligned.
  void sample(BodyContext& ctx, std::size_t port, SpeedTrace& tr) {
    std::vector<double> v;
    if (!fresh_values(ctx, port, 10 * period_, v) || (!tr.last.empty() && v.size() != tr.last.size())) {
      if (!v.empty()) ++bad_;
      if (!tr.last.empty()) add_value(cp_, tr, tr.last);
      return;
    }
    add_value(cp_, tr, v);
  }
  msg::ModuleSpec spec_;
  std::vector<std::string> xs_, ys_;
  ComotionParams cp_;
  double period_;
  std::vector<std::size_t> in_x_, in_y_;
  std::vector<SpeedTrace> tx_, ty_;
  std::set<std::string> spawned_;
  bool wired_ = false;
  long bad_ = 0;
};

ModuleDecl declare_proto_transform_modeller(const msg::ModuleSpec& s) {
  auto d = declare_proto(s, "proto-transform-modeller");
  const auto xs = param_list(s, "xs", ""), ys = param_list(s, "ys", "");
  COG_REQUIRE(!xs.empty() && !ys.empty(), s.name() << ": needs xs=MODULE:PORT,... and ys=MODULE:PORT,...");
  for (const auto& r : xs) actors::split_port_ref(r);
  for (const auto& r : ys) actors::split_port_ref(r);
  comotion_params(s);
  COG_REQUIRE(param_double(s, "sample_hz", 10.0) > 0 && param_double(s, "sample_hz", 10.0) <= 100,
              s.name() << ": sample_hz must be in (0, 100]");
  for (std::size_t i = 0; i < xs.size(); ++i) d.ports.push_back(inport("X." + std::to_string(i), vector_type(0)));
  for (std::size_t j = 0; j < ys.size(); ++j) d.ports.push_back(inport("Y." + std::to_string(j), vector_type(0)));
  return d;
}

// --------------------------------------------------------- transform modeller
// Collects (x, y) pairs at sample_hz while both are fresh; every batch new pairs runs the
// transform EM (unsupervised) on the newest ≤ max_samples, every hold_out-th held out;
// when good_enough on the held-out ones it spawns a _XFM/ transformer with the model and
// wires x and y into it. Afterwards each batch refines the model (EM steps from it on the
// newest pairs, to convergence or refine_steps) and, when it is still good enough, sends
// it to the transformer on CTL.model. Its
// record (TransformModellerRecord: the EM state and where it stands) is in parameter
// memory; after max_batches without a model it gives up and leaves sok space.
class TransformModellerBody : public Body {
 public:
  explicit TransformModellerBody(const msg::ModuleSpec& s)
      : spec_(s), x_(param_string(s, "x", "")), y_(param_string(s, "y", "")), mp_(transform_modeller_params(s)),
        ep_(transform_em_params(s)), proto_(approximator_of(s)) {}
  void start(BodyContext& ctx) override {
    in_x_ = ctx.port("STATE.x");
    in_y_ = ctx.port("STATE.y");
    model_out_ = ctx.port("CTL.model");
    if (!ctx.params().empty()) load_into(rec_, ctx.params(), transform_modeller_record_from_bytes);
    if (rec_.gave_up) ctx.after(mp_.linger_s, kLeave);
    ctx.after(mp_.period_s, kSample);
    ctx.set_status(rec_.found ? "transformer " + rec_.transformer : rec_.gave_up ? "gave up" : "collecting");
  }
  void on_timer(BodyContext& ctx, int tag) override {
    if (tag == kLeave) return req_.exit(ctx, ctx.spec().name());
    if (tag != kSample || rec_.gave_up) return;
    ctx.after(mp_.period_s, kSample);
    double tx, ty;
    std::vector<double> x, y;
    const double since = ctx.now() - mp_.stale_s;
    if (!actors::payload_values(ctx.latest(in_x_), tx, x) || !actors::payload_values(ctx.latest(in_y_), ty, y) ||
        tx < since || ty < since)
      return;  // nothing fresh of one of them
    if (x == last_x_ && y == last_y_) return;  // nothing moved: no news about f (and rests would weigh more)
    last_x_ = x;
    last_y_ = y;
    try {
      add_sample(samples_, x, y);
    } catch (const InputError& e) {  // not finite, empty, or of other dimensions than the first: refused
      ++refused_;
      ctx.set_status(std::string("refused a sample: ") + e.what());
      return;
    }
    if (++new_ >= mp_.batch) analyse(ctx);
  }
  void on_reply(BodyContext&, int, const msg::ControlReply& r) override { req_.reply(r); }

 private:
  void analyse(BodyContext& ctx) {
    new_ = 0;
    if (samples_.size() > mp_.max_samples) {  // keep the newest
      std::vector<std::size_t> keep;
      for (std::size_t i = samples_.size() - mp_.max_samples; i < samples_.size(); ++i) keep.push_back(i);
      samples_ = subset(samples_, keep);
    }
    std::vector<std::size_t> train, held;
    for (std::size_t i = 0; i < samples_.size(); ++i) (i % mp_.hold_out == mp_.hold_out - 1 ? held : train).push_back(i);
    const auto tr = subset(samples_, train), ho = subset(samples_, held);
    ++rec_.batches;
    if (!rec_.found) {
      rec_.em = run_em(ep_, proto_, tr);
      rec_.held_out_gain = log_lik_gain(*rec_.em, ho);
      if (good_enough(ep_, *rec_.em, ho)) {
        spawn_transformer(ctx);
      } else if (rec_.batches >= mp_.max_batches) {
        rec_.gave_up = true;
        ctx.after(mp_.linger_s, kLeave);
      }
    } else {
      auto em = *rec_.em;
      const bool same_dims = input_dim(em.f) == tr.dx && output_dim(em.f) == tr.dy;
      if (same_dims) {
        // EM from the model as it is, over the new window, to convergence (as run_em's last phase).
        em.converged = false;
        em.lik_annealed = true;
        em.best_log_lik = -1e300;
        em.stalled = 0;
        for (int k = 0; k < mp_.refine_steps && !em.converged; ++k) em_step(ep_, em, tr);
        rec_.held_out_gain = log_lik_gain(em, ho);
        if (good_enough(ep_, em, ho)) {
          rec_.em = em;
          ++rec_.version;
          ctx.emit(model_out_, model_payload(ctx.now(), rec_.transformer, to_bytes(em), rec_.version));
        }
      }
    }
    ctx.save_params(to_bytes(rec_));
    std::ostringstream st;
    st << (rec_.found ? "transformer " + rec_.transformer + " v" + std::to_string(rec_.version)
                      : rec_.gave_up ? std::string("gave up") : std::string("no model yet"))
       << " after " << rec_.batches << " batches of " << samples_.size() << " samples; share " << rec_.em->share
       << ", held-out gain " << rec_.held_out_gain << " nats";
    if (refused_) st << "; " << refused_ << " samples refused";
    ctx.set_status(st.str() + req_.summary());
  }
  void spawn_transformer(BodyContext& ctx) {
    rec_.found = true;
    rec_.found_t = ctx.now();
    rec_.version = 1;
    rec_.transformer = hashed_name(prefix::kTransformer, transformer_description(x_, y_));
    auto params = child_params(spec_);
    params["model"] = to_hex(to_bytes(*rec_.em));
    params["x"] = x_;
    params["y"] = y_;
    params["found_t"] = std::to_string(rec_.found_t);
    req_.spawn(ctx, "pamet/transformer", rec_.transformer, params);
    req_.connect(ctx, x_, rec_.transformer + ":STATE.x");
    req_.connect(ctx, y_, rec_.transformer + ":STATE.y");
    req_.connect(ctx, ctx.spec().name() + ":CTL.model", rec_.transformer + ":CTL.model");
  }
  msg::ModuleSpec spec_;
  std::string x_, y_;
  TransformModellerParams mp_;
  TransformEmParams ep_;
  Approximator proto_;
  TransformModellerRecord rec_;
  SampleSet samples_;
  std::vector<double> last_x_, last_y_;
  std::size_t new_ = 0;
  long refused_ = 0;
  Requests req_;
  std::size_t in_x_ = 0, in_y_ = 0, model_out_ = 0;
};

ModuleDecl declare_transform_modeller(const msg::ModuleSpec& s) {
  COG_REQUIRE(!param_string(s, "x", "").empty() && !param_string(s, "y", "").empty(), s.name() << ": needs x= and y=");
  transform_modeller_params(s);
  transform_em_params(s);
  approximator_of(s);
  ModuleDecl d;
  d.ports.push_back(inport("STATE.x", vector_type(0)));
  d.ports.push_back(inport("STATE.y", vector_type(0)));
  d.ports.push_back(outport("CTL.model", type_of("cog.msg.Model")));  // refined models, to its transformer
  d.detached = true;  // an EM batch takes a while: off the shared scheduler in real time
  return d;
}

// ---------------------------------------------------------------- transformer
// Fig. 5-8: STATE.x → STATE.yhat = f(x) (predictor); with STATE.y, AOUT.xy = P(T | x, y)
// (classifier); VEL.in ẏ → VEL.out ẋ, the least-norm joint velocity through J's SVD, to
// the controller of x (controller); STATE.goal y* (while fresh) → VEL.out driving f(x)
// to y* (f⁻¹ as a reach). It finds the _CTRL/ of its x in sok space (FIND, every
// find_s) and connects VEL.out to it, unless controller= names one. Its record
// (TransformerRecord) is in parameter memory; refined models arrive on CTL.model.
class TransformerBody : public Body {
 public:
  explicit TransformerBody(const msg::ModuleSpec& s)
      : x_ref_(param_string(s, "x", "")), controller_(param_string(s, "controller", "")), cp_(transform_control_params(s)),
        goal_s_(param_double(s, "goal_s", 0.1)), find_s_(param_double(s, "find_s", 5.0)) {
    rec_.model = transform_em_state_from_bytes(from_hex(param_string(s, "model", "")));
    rec_.found_t = param_double(s, "found_t", -1);
  }
  void start(BodyContext& ctx) override {
    in_x_ = ctx.port("STATE.x");
    in_y_ = ctx.port("STATE.y");
    vel_in_ = ctx.port("VEL.in");
    goal_ = ctx.port("STATE.goal");
    model_in_ = ctx.port("CTL.model");
    yhat_ = ctx.port("STATE.yhat");
    axy_ = ctx.port("AOUT.xy");
    vel_out_ = ctx.port("VEL.out");
    if (ctx.params().empty()) ctx.save_params(to_bytes(rec_));
    else load_into(rec_, ctx.params(), transformer_record_from_bytes);
    dx_ = input_dim(rec_.model.f);
    dy_ = output_dim(rec_.model.f);
    if (controller_.empty()) find_controller(ctx);
    else req_.connect(ctx, ctx.spec().name() + ":VEL.out", controller_ + ":VEL.in");
  }
  void on_timer(BodyContext& ctx, int tag) override {
    if (tag == kFindController) find_controller(ctx);
  }
  void on_reply(BodyContext& ctx, int tag, const msg::ControlReply& r) override {
    if (tag != kFindTag) return req_.reply(r);
    ctx.after(find_s_, kFindController);
    if (!r.ok()) return;
    for (const auto& [cn, c] : registry_of(r).controllers)
      if (c.state_ref == x_ref_ && cn != found_controller_ && c.axes.size() == dx_) {
        found_controller_ = cn;
        req_.connect(ctx, ctx.spec().name() + ":VEL.out", cn + ":VEL.in");
      }
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port == in_x_) return take_x(ctx);
    if (port == vel_in_) return take_velocity(ctx);
    if (port == model_in_) return take_model(ctx);
    if (port != in_y_) ctx.take(port);
  }
  void on_tick(BodyContext& ctx) override {
    std::vector<double> g;
    double tg = 0;
    const bool fresh = actors::payload_values(ctx.latest(goal_), tg, g) && !g.empty() && tg >= ctx.now() - goal_s_;
    if (have_x_ && fresh) {
      const bool finite = std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v); });
      if (g.size() != dy_ || !finite) {
        if (tg != refused_goal_t_)  // once per goal sent
          refuse(ctx, "a goal of " + std::to_string(g.size()) + " values (or not finite), y has " + std::to_string(dy_));
        refused_goal_t_ = tg;
      } else {
        ctx.emit(vel_out_, velocity_drive(ctx.now(), velocity_toward(cp_, rec_.model.f, x_, g)));
        ++commands_;
      }
    }
    if (++ticks_ % 50 == 0) status(ctx);
  }

 private:
  void take_x(BodyContext& ctx) {
    std::vector<double> x = values(ctx, in_x_);
    ctx.take(in_x_);
    if (x.size() != dx_ || !std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }))
      return refuse(ctx, "an x of " + std::to_string(x.size()) + " values (or not finite), the model takes " +
                             std::to_string(dx_));
    x_ = std::move(x);
    have_x_ = true;
    const auto yhat = predict(rec_.model.f, x_);
    ctx.emit(yhat_, vec(ctx.now(), yhat));
    std::vector<double> y;
    if (fresh_values(ctx, in_y_, goal_s_, y) && y.size() == dy_) {
      tracking_ = tracking_probability(rec_.model, x_, y);
      ctx.emit(axy_, activation(ctx.now(), tracking_, ctx.spec().name()));
    }
  }
  void take_velocity(BodyContext& ctx) {
    double t;
    std::vector<double> ydot;
    const bool ok = actors::payload_values(ctx.take(vel_in_), t, ydot);
    if (!ok || ydot.size() != dy_ || !std::all_of(ydot.begin(), ydot.end(), [](double v) { return std::isfinite(v); }))
      return refuse(ctx, "a y velocity of " + std::to_string(ydot.size()) + " values (or not finite), y has " +
                             std::to_string(dy_));
    if (!have_x_) return refuse(ctx, "a y velocity before any x");
    ctx.emit(vel_out_, velocity_drive(ctx.now(), joint_velocity(cp_, rec_.model.f, x_, ydot)));
    ++commands_;
  }
  void take_model(BodyContext& ctx) {
    const auto* m = ctx.take(model_in_).as<msg::Model>();
    if (!m || m->module() != ctx.spec().name() || m->version() <= rec_.version) return;
    try {
      auto model = transform_em_state_from_bytes(m->data());
      COG_REQUIRE(input_dim(model.f) == dx_ && output_dim(model.f) == dy_, "a model of other dimensions");
      rec_.model = std::move(model);
      rec_.version = m->version();
      ctx.save_params(to_bytes(rec_));
    } catch (const InputError& e) {
      refuse(ctx, std::string("a model: ") + e.what());
    }
  }
  void refuse(BodyContext& ctx, const std::string& what) {
    ++refused_;
    last_refusal_ = what;
    status(ctx);
  }
  void status(BodyContext& ctx) {
    std::ostringstream st;
    st << "v" << rec_.version << ", P(T)=" << tracking_ << ", " << commands_ << " velocity commands";
    if (!found_controller_.empty() || !controller_.empty())
      st << " to " << (controller_.empty() ? found_controller_ : controller_);
    if (refused_) st << "; refused " << refused_ << " (last: " << last_refusal_ << ")";
    ctx.set_status(st.str() + req_.summary());
  }
  void find_controller(BodyContext& ctx) {
    auto r = find_request("_CTRL/");
    r.set_with_params(false);
    ctx.control(r, kFindTag);
  }
  std::string x_ref_, controller_, found_controller_;
  TransformControlParams cp_;
  double goal_s_, find_s_;
  TransformerRecord rec_;
  std::size_t dx_ = 0, dy_ = 0;
  std::vector<double> x_;
  bool have_x_ = false;
  double tracking_ = 0, refused_goal_t_ = -1;
  long commands_ = 0, refused_ = 0, ticks_ = 0;
  std::string last_refusal_;
  Requests req_;
  std::size_t in_x_ = 0, in_y_ = 0, vel_in_ = 0, goal_ = 0, model_in_ = 0, yhat_ = 0, axy_ = 0, vel_out_ = 0;
};

ModuleDecl declare_transformer(const msg::ModuleSpec& s) {
  COG_REQUIRE(!param_string(s, "model", "").empty(),
              s.name() << ": a transformer needs model=HEX (a transform EM state; it cannot predict before data)");
  const auto m = transform_em_state_from_bytes(from_hex(param_string(s, "model", "")));
  transform_control_params(s);
  COG_REQUIRE(param_double(s, "goal_s", 0.1) > 0 && param_double(s, "find_s", 5.0) > 0,
              s.name() << ": goal_s and find_s must be > 0");
  const auto dx = static_cast<std::uint32_t>(input_dim(m.f)), dy = static_cast<std::uint32_t>(output_dim(m.f));
  ModuleDecl d;
  d.ports.push_back(inport("STATE.x", vector_type(dx)));
  d.ports.push_back(inport("STATE.y", vector_type(dy)));
  d.ports.push_back(inport("VEL.in", type_of("cog.msg.VelocityDrive", dy)));
  d.ports.push_back(inport("STATE.goal", vector_type(dy)));
  d.ports.push_back(inport("CTL.model", type_of("cog.msg.Model")));
  d.ports.push_back(outport("STATE.yhat", vector_type(dy)));
  d.ports.push_back(outport("AOUT.xy", type_of("cog.msg.Activation")));
  d.ports.push_back(outport("VEL.out", type_of("cog.msg.VelocityDrive", dx)));
  d.rate_hz = 50;
  return d;
}

}  // namespace

void register_transform_kinds(actors::KindRegistry& reg) {
  reg.add(kind<ProtoTransformModellerBody>("pamet/proto-transform-modeller",
                                           "spawns a transform modeller per related pair of state parameters (xs x ys)",
                                           declare_proto_transform_modeller));
  reg.add(kind<TransformModellerBody>("pamet/transform-modeller", "learns y = f(x) without labels by EM (§6.4)",
                                      declare_transform_modeller));
  reg.add(kind<TransformerBody>("pamet/transformer", "predictor, classifier and controller of a transform (§5.3.5)",
                                declare_transformer));
}

}  // namespace cog::pamet
