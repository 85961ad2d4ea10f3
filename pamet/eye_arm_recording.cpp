#include "pamet/eye_arm_recording.hpp"

#include <algorithm>
#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "devices/cog_sim.hpp"
#include "devices/renderer.hpp"
#include "devices/vocabulary.hpp"
#include "pamet/eye_arm_rig.hpp"

namespace cog::pamet {

namespace {

// The babble: smooth moves between random targets in the joints' ranges.
struct Babble {
  std::array<double, 4> from{}, to{};
  double t0 = 0, dur = 1;
  std::array<double, 4> at(double t) const {
    const double s = eye_arm::min_jerk(std::clamp((t - t0) / dur, 0.0, 1.0));
    std::array<double, 4> q{};
    for (std::size_t k = 0; k < 4; ++k) q[k] = from[k] + s * (to[k] - from[k]);
    return q;
  }
  void next(const EyeArmParams& p, double t, Rng& rng) {
    from = to;
    for (std::size_t k = 0; k < 4; ++k) to[k] = rng.uniform(p.lo[k], p.hi[k]);
    t0 = t;
    dur = rng.uniform(p.move_min_s, p.move_max_s);
  }
};

using eye_arm::Rig;

}  // namespace

void validate(const EyeArmParams& p) {
  COG_REQUIRE(p.recordings >= 1 && p.samples >= 1, "eye-arm recording: needs >= 1 recording of >= 1 sample");
  COG_REQUIRE(p.frame_stride >= 1, "eye-arm recording: frame_stride must be >= 1");
  COG_REQUIRE(std::isfinite(p.timestep_s) && p.timestep_s > 0 && p.timestep_s <= 0.005,
              "eye-arm recording: timestep must be in (0, 0.005] s");
  for (std::size_t k = 0; k < 4; ++k)
    COG_REQUIRE(std::isfinite(p.lo[k]) && std::isfinite(p.hi[k]) && p.lo[k] <= p.hi[k],
                "eye-arm recording: babbling range of " << p.joints[k] << " must have lo <= hi");
  COG_REQUIRE(std::isfinite(p.move_min_s) && p.move_min_s > 0 && std::isfinite(p.move_max_s) && p.move_max_s >= p.move_min_s,
              "eye-arm recording: move durations must satisfy 0 < min <= max");
  COG_REQUIRE(std::isfinite(p.spot_sd_m) && p.spot_sd_m >= 0 && std::isfinite(p.spot_hold_s) && p.spot_hold_s > 0,
              "eye-arm recording: spot s.d. must be >= 0 and its hold > 0");
  COG_REQUIRE(std::isfinite(p.min_depth_m) && p.min_depth_m >= 0 && std::isfinite(p.settle_s) && p.settle_s >= 0,
              "eye-arm recording: min depth and settle time must be >= 0");
}

EyeArmRecording record_eye_arm(const EyeArmParams& p) {
  validate(p);
  Rig rig(p);
  Rng rng = Rng::for_module(p.seed, "pamet.eye_arm_recording");
  EyeArmRecording rec;
  rec.frame_hz = devices::kFramesPerSecond / static_cast<double>(p.frame_stride);
  for (std::size_t k = 0; k < 4; ++k) {
    const int jid = rig.sim->torque_joint_id[rig.arm[k]];
    const double* a = rig.sim->model->jnt_axis + 3 * jid;
    rec.axes.push_back({a[0], a[1], a[2]});
  }
  // Settle at the middle of the ranges, then babble.
  Babble babble;
  for (std::size_t k = 0; k < 4; ++k) babble.to[k] = rig.target[rig.arm[k]];
  while (devices::sim_time(*rig.sim) < p.settle_s) rig.step();
  babble.next(p, devices::sim_time(*rig.sim), rng);
  std::array<double, 3> off{};
  double spot_until = 0;
  long frame = devices::frame_index(devices::sim_time(*rig.sim));
  long frames = 0;
  const std::size_t want = p.recordings * p.samples;
  while (rec.pairs.size() < want) {
    const double t = devices::sim_time(*rig.sim);
    if (t >= babble.t0 + babble.dur) babble.next(p, t, rng);
    const auto q = babble.at(t);
    for (std::size_t k = 0; k < 4; ++k) rig.target[rig.arm[k]] = q[k];
    rig.step();
    const long f = devices::frame_index(devices::sim_time(*rig.sim));
    if (f == frame) continue;
    frame = f;
    if (f % static_cast<long>(p.frame_stride) != 0) continue;
    ++frames;
    const double now = devices::sim_time(*rig.sim);
    if (now >= spot_until) {
      for (double& o : off) o = p.spot_sd_m * rng.normal();
      spot_until = now + rng.exponential(1.0 / p.spot_hold_s);
    }
    std::vector<double> x(4);
    for (std::size_t k = 0; k < 4; ++k) x[k] = devices::pot_angle(*rig.sim, p.joints[k]);
    const auto px = devices::project_point(*rig.sim, p.camera, rig.spot(off));
    COG_REQUIRE(frames < 200 || rec.pairs.size() * 20 >= static_cast<std::size_t>(frames),
                "eye-arm recording: the hand is in view in fewer than 1 frame in 20");
    if (!px.in_view || px.depth < p.min_depth_m) continue;
    if (p.eye_point) {
      const auto e = eye_arm::eye_frame_point(*rig.sim, p.camera, rig.spot(off));
      add_sample(rec.pairs, x, {e[0], e[1], e[2]});
    } else {
      add_sample(rec.pairs, x, {px.x, px.y});
    }
    rec.t.push_back(now);
  }
  for (std::size_t r = 0; r <= p.recordings; ++r) rec.start.push_back(r * p.samples);
  rec.robot_s = devices::sim_time(*rig.sim);
  return rec;
}

}  // namespace cog::pamet
