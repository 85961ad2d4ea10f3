// sim/world: physics at 1 kHz and the cameras at 30 fps, on the SimWorld service.
#include <cmath>
#include <cstdio>

#include "common/check.hpp"
#include "devices/modules/devices_kinds.hpp"
#include "devices/modules/sim_world.hpp"
#include "devices/renderer.hpp"
#include "devices/trainer.hpp"
#include "messages/payloads.pb.h"

namespace cog::devices {
namespace {
using namespace cog::actors;

struct WorldConfig {
  bool render;
  double fps;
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
        mirror_ = make_cog_sim(world_->params());  // rendered from a copy, so physics never waits on GL
        renderer_ = std::make_unique<Renderer>(*mirror_);
        status_ = "stepping, rendering " + std::to_string(c_.cameras.size()) + " cameras at " +
                  std::to_string(static_cast<int>(c_.fps)) + " fps";
      } catch (const std::exception& e) {
        renderer_.reset();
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
    long f = -1;
    {
      auto lk = world_->lock();
      CogSim& sim = world_->sim();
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
      if (renderer_ && world_->cameras_on()) {
        const long fi = frame_index(sim_time(sim), c_.fps);
        if (fi != last_frame_) {
          last_frame_ = f = fi;
          mj_copyData(mirror_->data.get(), sim.model.get(), sim.data.get());
        }
      }
    }
    if (f >= 0) {
      for (std::size_t c : c_.cameras) {
        renderer_->render_into(*mirror_, kCameras[c], img_);
        world_->store_frame(c, img_, f);
      }
      msg::Vector v;
      v.set_t(now);
      v.add_v(static_cast<double>(f));
      ctx.emit(frame_port_, make_payload(std::move(v)));
    }
    if (slipped_ > 0 && ++ticks_ % 1000 == 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, ", sim time slipped %.3f s", slipped_);
      ctx.set_status(status_ + buf);
    }
  }

 private:
  WorldConfig c_;
  std::shared_ptr<SimWorld> world_;
  std::unique_ptr<CogSim> mirror_;
  std::unique_ptr<Renderer> renderer_;
  Image img_;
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
