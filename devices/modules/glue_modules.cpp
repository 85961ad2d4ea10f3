// glue/mei, glue/uei, glue/head, glue/gyro, glue/framegrabber: Cog's boards as ports.
// Each talks only to a device interface (TorqueBoard, AdBoard, HeadBoard, Gyro, Camera)
// taken from the SimWorld service, under its lock.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/check.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "devices/modules/sim_world.hpp"
#include "meso/modules/meso_kinds.hpp"
#include "messages/payloads.pb.h"

namespace cog::devices {
namespace {
using namespace cog::actors;

template <std::size_t N>
std::vector<std::string> labels(const std::array<std::string_view, N>& names, std::size_t from = 0,
                                std::size_t count = N) {
  return {names.begin() + from, names.begin() + from + count};
}

Payload vec(double t, const std::vector<double>& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.begin(), v.end());
  return make_payload(std::move(m));
}

// The values of a Vector payload if it has n finite entries.
bool finite_vector(const Payload& p, std::size_t n, std::vector<double>& out) {
  const auto* v = p.as<msg::Vector>();
  if (!v || static_cast<std::size_t>(v->v_size()) != n) return false;
  out.assign(v->v().begin(), v->v().end());
  for (double x : out)
    if (!std::isfinite(x)) return false;
  return true;
}

double rate_param(const msg::ModuleSpec& s, const char* key, double dflt, double hi) {
  const double r = param_double(s, key, dflt);
  COG_REQUIRE(r > 0 && r <= hi, s.name() << ": " << key << " must be in (0, " << hi << "] Hz, got " << r);
  return r;
}

// A glue kind: it drives the node's SimWorld, so it runs only beside sim/world (the
// node-local MuJoCo instance; the node checks this placement rule at spawn).
template <class B>
ModuleKind kind(std::string name, std::string desc, ModuleDecl (*declare)(const msg::ModuleSpec&)) {
  ModuleKind k{std::move(name), std::move(desc), declare,
               [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<B>(s); }};
  k.needs = [](const msg::ModuleSpec&) { return std::string(kSimWorldService); };
  return k;
}

// The glue's way to its device: the node's SimWorld, once sim/world has made it. A real-time
// node starts its modules concurrently, so a glue body may start first: it then waits,
// saying so, instead of crashing (the placement rule at spawn ensures sim/world is coming).
class GlueBody : public Body {
 protected:
  bool attached(BodyContext& ctx) {
    if (world_) return true;
    world_ = ctx.services().find<SimWorld>(kSimWorldService);
    ctx.set_status(world_ ? "" : "waiting for sim/world to make the simulated body");
    return world_ != nullptr;
  }
  std::shared_ptr<SimWorld> world_;
};

// ------------------------------------------------------------------ glue/mei
ModuleDecl declare_mei(const msg::ModuleSpec& s) {
  rate_param(s, "rate", 500, 5000);
  const double timeout = param_double(s, "timeout", 0.015);
  COG_REQUIRE(timeout > 0 && timeout <= 0.018, s.name() << ": timeout must be in (0, 0.018] s, got " << timeout);
  ModuleDecl d;
  d.ports.push_back(inport("CTL.torque", vector_type(kTorqueJoints.size(), labels(kTorqueJoints))));
  d.ports.push_back(outport("STATE.encoders", vector_type(3, labels(kTorqueJoints, kFirstEncoderJoint, 3))));
  d.rate_hz = param_double(s, "rate", 500);
  return d;
}

class MeiBody : public GlueBody {
 public:
  explicit MeiBody(const msg::ModuleSpec& s) : timeout_(param_double(s, "timeout", 0.015)) {}
  void start(BodyContext& ctx) override {
    attached(ctx);
    in_ = ctx.port("CTL.torque");
    out_ = ctx.port("STATE.encoders");
    zero(ctx);  // a (re)started board drives nothing until it hears a command
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (!attached(ctx)) return;
    if (!finite_vector(ctx.take(port), kTorqueJoints.size(), v_)) {
      ++refused_;
      report(ctx);
      return;
    }
    auto lk = world_->lock();
    world_->torque_board().command_torques(v_);  // saturates at the limits
    ++applied_;
    last_ok_ = ctx.now();
    if (zeroed_) {
      zeroed_ = false;
      report(ctx);
    }
  }
  void on_tick(BodyContext& ctx) override {
    if (!attached(ctx)) return;
    if (!zeroed_ && ctx.now() - last_ok_ > timeout_ + 1e-9) {
      ++timeouts_;
      zero(ctx);
    }
    std::vector<double> enc(3);
    {
      auto lk = world_->lock();
      for (std::size_t i = 0; i < 3; ++i) enc[i] = world_->torque_board().encoder(kTorqueJoints[kFirstEncoderJoint + i]);
    }
    ctx.emit(out_, vec(ctx.now(), enc));
  }

 private:
  void zero(BodyContext& ctx) {
    if (!attached(ctx)) return;
    auto lk = world_->lock();
    world_->torque_board().command_torques(std::vector<double>(kTorqueJoints.size(), 0.0));
    zeroed_ = true;
    report(ctx);
  }
  void report(BodyContext& ctx) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s refused=%llu timeouts=%llu", zeroed_ ? "zero torque" : "driving",
                  static_cast<unsigned long long>(refused_), static_cast<unsigned long long>(timeouts_));
    ctx.set_status(buf);
  }
  double timeout_;
  std::size_t in_ = 0, out_ = 0;
  std::vector<double> v_;
  double last_ok_ = -1e9;
  bool zeroed_ = true;
  std::uint64_t applied_ = 0, refused_ = 0, timeouts_ = 0;
};

// ------------------------------------------------------------------ glue/uei
ModuleDecl declare_uei(const msg::ModuleSpec& s) {
  const double rate = rate_param(s, "rate", 500, 5000);
  rate_param(s, "tactile_rate", 50, rate);
  ModuleDecl d;
  d.ports.push_back(outport("STATE.theta", vector_type(kNumPotJoints, labels(kTorqueJoints, 0, kNumPotJoints))));
  d.ports.push_back(outport("STATE.tactile", vector_type(kTactileChannels.size(), labels(kTactileChannels))));
  d.rate_hz = rate;
  return d;
}

class UeiBody : public GlueBody {
 public:
  explicit UeiBody(const msg::ModuleSpec& s) : tactile_rate_(param_double(s, "tactile_rate", 50)) {}
  void start(BodyContext& ctx) override {
    attached(ctx);
    theta_ = ctx.port("STATE.theta");
    tactile_ = ctx.port("STATE.tactile");
    next_tactile_ = ctx.now();
  }
  void on_tick(BodyContext& ctx) override {
    if (!attached(ctx)) return;
    const double now = ctx.now();
    const bool touch = now + 1e-9 >= next_tactile_;
    std::vector<double> pots, tac;
    {
      auto lk = world_->lock();
      pots = world_->ad_board().pots();
      if (touch) {
        const auto a = world_->ad_board().tactile();
        tac.assign(a.begin(), a.end());
      }
    }
    ctx.emit(theta_, vec(now, pots));
    if (touch) {
      next_tactile_ = std::max(next_tactile_ + 1.0 / tactile_rate_, now);
      ctx.emit(tactile_, vec(now, tac));
    }
  }

 private:
  double tactile_rate_;
  std::size_t theta_ = 0, tactile_ = 0;
  double next_tactile_ = 0;
};

// ----------------------------------------------------------------- glue/head
ModuleDecl declare_head(const msg::ModuleSpec& s) {
  const double timeout = param_double(s, "timeout", 0.1);
  COG_REQUIRE(timeout > 0 && timeout <= 10, s.name() << ": timeout must be in (0, 10] s");
  ModuleDecl d;
  const auto l = labels(kHeadJoints);
  d.ports.push_back(inport("CTL.position", vector_type(kHeadJoints.size(), l)));
  d.ports.push_back(inport("VEL.head", vector_type(kHeadJoints.size(), l)));
  d.ports.push_back(outport("STATE.head", vector_type(kHeadJoints.size(), l)));
  d.ports.push_back(outport("STATE.head_velocity", vector_type(kHeadJoints.size(), l)));
  d.rate_hz = rate_param(s, "rate", 100, 5000);
  return d;
}

class HeadBody : public GlueBody {
 public:
  explicit HeadBody(const msg::ModuleSpec& s) : timeout_(param_double(s, "timeout", 0.1)) {}
  void start(BodyContext& ctx) override {
    attached(ctx);
    pos_ = ctx.port("CTL.position");
    vel_ = ctx.port("VEL.head");
    enc_ = ctx.port("STATE.head");
    encv_ = ctx.port("STATE.head_velocity");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (!attached(ctx)) return;
    std::vector<double> v;
    if (!finite_vector(ctx.take(port), kHeadJoints.size(), v)) {
      ++refused_;
      ctx.set_status("refused=" + std::to_string(refused_));
      return;
    }
    auto lk = world_->lock();
    auto& board = world_->head_board();
    for (std::size_t j = 0; j < kHeadJoints.size(); ++j) {
      if (port == pos_) board.command_position(kHeadJoints[j], v[j]);
      else board.command_velocity(kHeadJoints[j], v[j]);
    }
    if (port == vel_) {
      last_vel_ = ctx.now();
      moving_ = true;
    } else {
      moving_ = false;
    }
  }
  void on_tick(BodyContext& ctx) override {
    if (!attached(ctx)) return;
    std::vector<double> e(kHeadJoints.size()), ev(kHeadJoints.size());
    {
      auto lk = world_->lock();
      auto& board = world_->head_board();
      if (moving_ && ctx.now() - last_vel_ > timeout_) {  // the velocity stream stopped: hold
        for (auto j : kHeadJoints) board.command_velocity(j, 0.0);
        moving_ = false;
      }
      for (std::size_t j = 0; j < kHeadJoints.size(); ++j) {
        e[j] = board.encoder(kHeadJoints[j]);
        ev[j] = board.encoder_velocity(kHeadJoints[j]);
      }
    }
    ctx.emit(enc_, vec(ctx.now(), e));
    ctx.emit(encv_, vec(ctx.now(), ev));
  }

 private:
  double timeout_;
  std::size_t pos_ = 0, vel_ = 0, enc_ = 0, encv_ = 0;
  double last_vel_ = 0;
  bool moving_ = false;
  std::uint64_t refused_ = 0;
};

// ----------------------------------------------------------------- glue/gyro
ModuleDecl declare_gyro(const msg::ModuleSpec& s) {
  ModuleDecl d;
  d.ports.push_back(outport("STATE.gyro", vector_type(5, {"pitch", "roll", "wx", "wy", "wz"})));
  d.rate_hz = rate_param(s, "rate", 100, 5000);
  return d;
}

class GyroBody : public GlueBody {
 public:
  explicit GyroBody(const msg::ModuleSpec&) {}
  void start(BodyContext& ctx) override {
    attached(ctx);
    out_ = ctx.port("STATE.gyro");
  }
  void on_tick(BodyContext& ctx) override {
    if (!attached(ctx)) return;
    GyroReading r;
    {
      auto lk = world_->lock();
      r = world_->gyro().read();
    }
    ctx.emit(out_, vec(ctx.now(), {r.pitch, r.roll, r.angular_velocity[0], r.angular_velocity[1],
                                   r.angular_velocity[2]}));
  }

 private:
  std::size_t out_ = 0;
};

// --------------------------------------------------------- glue/framegrabber
ModuleDecl declare_framegrabber(const msg::ModuleSpec& s) {
  const auto cam = param_string(s, "camera", "");
  camera_index(cam);  // throws cog::InputError naming the camera
  const long sync = param_int(s, "sync", 0);
  COG_REQUIRE(sync == 0 || sync == 1, s.name() << ": sync is 0 or 1");
  ModuleDecl d;
  d.ports.push_back(inport("CTL.sync", vector_type(1, {"frame"})));
  d.ports.push_back(outport("STATE.image", type_of("cog.msg.Image")));
  d.rate_hz = sync ? 0.0 : kFramesPerSecond;
  return d;
}

class FramegrabberBody : public GlueBody {
 public:
  explicit FramegrabberBody(const msg::ModuleSpec& s) : camera_(param_string(s, "camera", "")) {}
  void start(BodyContext& ctx) override {
    attached(ctx);
    out_ = ctx.port("STATE.image");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    ctx.take(port);
    grab(ctx);
  }
  void on_tick(BodyContext& ctx) override { grab(ctx); }

 private:
  void grab(BodyContext& ctx) {
    if (!attached(ctx)) return;
    const Image img = world_->camera(camera_).grab();
    if (img.rgb.empty()) return;  // nothing rendered yet
    msg::Image m;
    m.set_t(img.t >= 0 ? img.t : ctx.now());  // the moment it shows, when the camera says
    m.set_camera(camera_);
    m.set_width(img.width);
    m.set_height(img.height);
    m.set_channels(3);
    m.set_data(img.rgb.data(), img.rgb.size());
    ctx.emit(out_, make_payload(std::move(m)));
    ctx.set_status("frames=" + std::to_string(++frames_));
  }
  std::string camera_;
  std::size_t out_ = 0;
  long frames_ = 0;
};

}  // namespace

ModuleKind world_kind();  // world_module.cpp

void register_devices_kinds(actors::KindRegistry& reg) {
  reg.add(world_kind());
  reg.add(kind<MeiBody>("glue/mei", "MEI torque boards: torque commands in (zero on silence), torso encoders out",
                        declare_mei));
  reg.add(kind<UeiBody>("glue/uei", "UEI A/D board: arm/hand pots at 500 Hz, tactile channels at 50 Hz", declare_uei));
  reg.add(kind<HeadBody>("glue/head", "head board: position/velocity targets in, encoders out", declare_head));
  reg.add(kind<GyroBody>("glue/gyro", "head gyroscope: inclination and angular velocity", declare_gyro));
  reg.add(kind<FramegrabberBody>("glue/framegrabber", "one camera's frames (cog.msg.Image, 30 Hz)",
                                 declare_framegrabber));
}

void register_body_kinds(actors::KindRegistry& reg) {
  register_devices_kinds(reg);
  meso::register_meso_kinds(reg);
}

}  // namespace cog::devices
