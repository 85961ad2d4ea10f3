// sim/world: physics at 1 kHz and the cameras at 30 fps, on the SimWorld service. The
// cameras' views are taken on the world's thread at each frame's moment and drawn on a
// RenderThread of the world's own while the physics steps on; the frames are delivered
// frame_latency later (robot time), after the thread has drawn them.
#include <cmath>
#include <cstdio>

#include "common/check.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "devices/modules/sim_world.hpp"
#include "devices/render_thread.hpp"
#include "devices/trainer.hpp"
#include "messages/payloads.pb.h"

namespace cog::devices {
namespace {
using namespace cog::actors;

struct WorldConfig {
  bool render;
  double fps;
  double latency_s;  // from a frame's moment to its delivery (robot time)
  long max_catchup;
  std::vector<std::size_t> cameras;  // kCameras indices rendered
  CogSimParams sim;                  // the world it makes when the node has none
  double table_x;                    // where the table stands (m; NaN: the model's place)
  bool person_aside;                 // the walking person stands aside, out of view
};

WorldConfig config(const msg::ModuleSpec& s) {
  WorldConfig c;
  const long r = param_int(s, "render", 0);
  COG_REQUIRE(r == 0 || r == 1, s.name() << ": render is 0 or 1");
  c.render = r == 1;
  c.fps = param_double(s, "fps", kFramesPerSecond);
  COG_REQUIRE(c.fps > 0 && c.fps <= 200, s.name() << ": fps must be in (0, 200]");
  c.latency_s = param_double(s, "frame_latency", 0.0);
  COG_REQUIRE(c.latency_s >= 0 && c.latency_s < 1.0 / c.fps,
              s.name() << ": frame_latency must be in [0, 1/fps) s, got " << c.latency_s);
  for (const auto& cam : param_list(s, "cameras", "left_wide,right_wide,left_narrow,right_narrow"))
    c.cameras.push_back(camera_index(cam));  // throws cog::InputError naming an unknown camera
  COG_REQUIRE(!c.cameras.empty(), s.name() << ": cameras names none of " << kCameras.size() << " cameras");
  c.max_catchup = param_int(s, "max_catchup", 50);
  COG_REQUIRE(c.max_catchup >= 1 && c.max_catchup <= 10000, s.name() << ": max_catchup must be in [1, 10000]");
  const long seed = param_int(s, "seed", 1);
  COG_REQUIRE(seed >= 0, s.name() << ": seed must be >= 0");
  c.sim.seed = static_cast<std::uint64_t>(seed);
  c.sim.model_path = param_string(s, "model", "");
  c.table_x = param_double(s, "table_x", std::nan(""));
  COG_REQUIRE(std::isnan(c.table_x) || (c.table_x > 0.3 && c.table_x < 3.0), s.name() << ": table_x must be in (0.3, 3) m");
  const auto person = param_string(s, "person", "walking");
  COG_REQUIRE(person == "walking" || person == "aside", s.name() << ": person is walking or aside, got '" << person << "'");
  c.person_aside = person == "aside";
  return c;
}

ModuleDecl declare(const msg::ModuleSpec& s) {
  config(s);
  const long det = param_int(s, "detached", 0);
  COG_REQUIRE(det == 0 || det == 1, s.name() << ": detached is 0 or 1");
  ModuleDecl d;
  d.ports.push_back(outport("STATE.frame", vector_type(1, {"frame"})));
  d.ports.push_back(inport("CTL.cameras", vector_type(1, {"on"})));
  d.rate_hz = 1000;
  d.detached = det == 1;  // real mode: its own thread, which owns the renderer's GL context
  return d;
}

class WorldBody : public Body {
 public:
  explicit WorldBody(const msg::ModuleSpec& s) : c_(config(s)) {}

  void start(BodyContext& ctx) override {
    // The simulated robot and room live as long as the node: a restarted world module
    // steps the one it made before; the first one makes it (at rest, sim time 0 now).
    world_ = ctx.services().find<SimWorld>(kSimWorldService);
    if (!world_) {
      world_ = std::make_shared<SimWorld>(c_.sim, ctx.now());
      {
        auto lk = world_->lock();
        if (std::isfinite(c_.table_x)) move_table(world_->trainer(), world_->sim(), c_.table_x);
        if (c_.person_aside) walk_person(world_->trainer(), {{0.0, -2.5, 0.0}});
      }
      ctx.services().put(kSimWorldService, world_);
    }
    frame_port_ = ctx.port("STATE.frame");
    cameras_port_ = ctx.port("CTL.cameras");
    status_ = "stepping";
    if (c_.render) {
      try {
        std::vector<std::string> names;
        for (std::size_t c : c_.cameras) names.emplace_back(kCameras[c]);
        auto lk = world_->lock();  // the thread builds its renderer from the sim's model
        render_ = std::make_unique<RenderThread>(world_->sim(), names);
        status_ = "stepping, rendering " + std::to_string(c_.cameras.size()) + " cameras at " +
                  std::to_string(static_cast<int>(c_.fps)) + " fps";
      } catch (const std::exception& e) {
        render_.reset();
        status_ = std::string("stepping, rendering off: ") + e.what();
      }
    }
    ctx.set_status(status_);
  }

  // CTL.cameras: 0 closes the eyes (no frame is rendered while nothing is shown: a lesson
  // says so), anything else opens them.
  void on_input(BodyContext& ctx, std::size_t port) override {
    if (port != cameras_port_) return;
    double t;
    std::vector<double> v;
    if (!payload_values(ctx.take(port), t, v) || v.size() != 1 || !std::isfinite(v[0])) return;
    auto lk = world_->lock();
    world_->set_cameras_on(v[0] != 0);
  }

  void on_tick(BodyContext& ctx) override {
    const double now = ctx.now();
    bool due = false;
    {
      auto lk = world_->lock();
      CogSim& sim = world_->sim();
      step_to(ctx, sim, now);
      if (render_ && world_->cameras_on()) {
        const long fi = frame_index(sim_time(sim), c_.fps);
        if (fi != last_frame_) {
          if (render_->pending()) deliver(ctx, now);  // real mode, sim time jumped: the last one first
          last_frame_ = fi;
          render_->submit(sim);  // the views of this moment; drawn while the physics goes on
          shown_ = {fi, now, sim_time(sim) + c_.latency_s};
        }
      }
      due = render_ && render_->pending() && sim_time(sim) >= shown_.deliver_at - 1e-9;
    }
    if (due) deliver(ctx, now);
    if (slipped_ > 0 && ++ticks_ % 1000 == 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, ", sim time slipped %.3f s", slipped_);
      ctx.set_status(status_ + buf);
    }
  }

 private:
  // Steps the sim (under the world's lock) so that sim time = now − robot_t0.
  void step_to(BodyContext& ctx, CogSim& sim, double now) {
    const double dt = sim.params.timestep_s;
    const long long target = std::llround((now - world_->robot_t0()) / dt);
    const long long done = std::llround(sim_time(sim) / dt);
    long long n = target - done;
    if (n > c_.max_catchup) {  // cannot keep up: let sim time slip
      world_->slip((n - c_.max_catchup) * dt);
      slipped_ += (n - c_.max_catchup) * dt;
      n = c_.max_catchup;
    }
    if (n > 0) trainer_step(world_->trainer(), sim, static_cast<int>(n));
    const int resets = sim.data->warning[mjWARN_BADQACC].number + sim.data->warning[mjWARN_BADQVEL].number +
                       sim.data->warning[mjWARN_BADQPOS].number;
    if (resets != resets_) {  // MuJoCo reset the whole sim: say so loudly, it is not physics
      resets_ = resets;
      char buf[160];
      std::snprintf(buf, sizeof buf, "UNSTABLE: MuJoCo reset the sim %d times (last at sim time %.3f s, dof %d)", resets,
                    sim_time(sim), sim.data->warning[mjWARN_BADQACC].lastinfo);
      status_ = buf;
      ctx.set_status(status_);
    }
  }

  // Waits for the frames in flight, stores them stamped with their moment and says so.
  void deliver(BodyContext& ctx, double now) {
    const auto& frames = render_->collect();
    for (std::size_t i = 0; i < c_.cameras.size(); ++i) {
      Image img = frames[i];
      img.t = shown_.t;
      world_->store_frame(c_.cameras[i], std::move(img), shown_.frame);
    }
    msg::Vector v;
    v.set_t(now);
    v.add_v(static_cast<double>(shown_.frame));
    ctx.emit(frame_port_, make_payload(std::move(v)));
  }

  struct Shown {
    long frame = -1;
    double t = 0;           // robot time of the frame's moment
    double deliver_at = 0;  // sim time at which it is delivered
  };

  WorldConfig c_;
  std::shared_ptr<SimWorld> world_;
  std::unique_ptr<RenderThread> render_;
  Shown shown_;
  std::size_t frame_port_ = 0, cameras_port_ = 0;
  long last_frame_ = -1;
  double slipped_ = 0;
  long ticks_ = 0;
  int resets_ = 0;
  std::string status_;
};

}  // namespace

ModuleKind world_kind() {
  ModuleKind k{"sim/world", "the simulated robot and room: 1 kHz physics, cameras at 30 fps", declare,
               [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> { return std::make_unique<WorldBody>(s); }};
  k.provides = kSimWorldService;
  return k;
}

}  // namespace cog::devices
