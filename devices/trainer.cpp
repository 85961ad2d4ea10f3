#include "devices/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/check.hpp"

namespace cog::devices {
namespace {

constexpr std::array<std::string_view, 6> kRightArm = {"r_sh_a", "r_sh_b", "r_sh_c", "r_elbow", "r_wr_a", "r_wr_b"};
constexpr std::array<std::string_view, 6> kLeftArm = {"l_sh_a", "l_sh_b", "l_sh_c", "l_elbow", "l_wr_a", "l_wr_b"};

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

bool overlaps(double a0, double a1, double b0, double b1) { return a0 < b1 && b0 < a1; }

void require_schedule(const CogSim& sim, double t_start, const char* what) {
  COG_REQUIRE(std::isfinite(t_start), what << ": start time is not finite");
  // Half a physics step of slack: summed timesteps are not exact decimals.
  COG_REQUIRE(t_start >= sim_time(sim) - 0.5 * sim.model->opt.timestep, what << ": start time " << t_start << " s is before the sim's time "
                                              << sim_time(sim) << " s");
}

void require_duration(double d, bool allow_zero, const char* what, const char* name) {
  COG_REQUIRE(std::isfinite(d) && (allow_zero ? d >= 0 : d > 0),
              what << ": " << name << " must be " << (allow_zero ? ">= 0" : "> 0") << " s, got " << d);
}

void set_mocap(CogSim& sim, int mocap, const double* pos, const double* quat) {
  std::memcpy(sim.data->mocap_pos + 3 * mocap, pos, 3 * sizeof(mjtNum));
  std::memcpy(sim.data->mocap_quat + 4 * mocap, quat, 4 * sizeof(mjtNum));
}

// Park a mocap body at its model position (out of view).
void park_mocap(CogSim& sim, int mocap_body) {
  const mjModel* m = sim.model.get();
  set_mocap(sim, m->body_mocapid[mocap_body], m->body_pos + 3 * mocap_body, m->body_quat + 4 * mocap_body);
}

const std::array<std::string_view, 6>& arm_joints(bool right) { return right ? kRightArm : kLeftArm; }

int present_eq(const CogSim& sim, const std::string& object) {
  return require_id(sim, mjOBJ_EQUALITY, "present_" + object);
}

// Picks a toy up out of collision (remembering its geoms' bits), or puts it back in.
void carry(CogSim& sim, PresentAction& a, bool picked_up) {
  mjModel* m = sim.model.get();
  const int body = require_id(sim, mjOBJ_BODY, a.object);
  const int g0 = m->body_geomadr[body], n = m->body_geomnum[body];
  if (picked_up) a.collision.clear();
  for (int g = g0; g < g0 + n; ++g) {
    if (picked_up) a.collision.push_back({m->geom_contype[g], m->geom_conaffinity[g]});
    m->geom_contype[g] = picked_up ? 0 : a.collision[g - g0][0];
    m->geom_conaffinity[g] = picked_up ? 0 : a.collision[g - g0][1];
  }
}

// Gravity compensation always: a finger floats where the trainer holds it.
void float_finger(const CogSim& sim, const TrainerFinger& f) {
  const mjModel* m = sim.model.get();
  double* xfrc = sim.data->xfrc_applied + 6 * f.body;
  for (int k = 0; k < 3; ++k) xfrc[k] = -m->body_mass[f.body] * m->opt.gravity[k];
  for (int k = 3; k < 6; ++k) xfrc[k] = 0;
}

// An idle finger is parked at the model's initial place, at rest.
void park_finger(CogSim& sim, const TrainerFinger& f) {
  std::memcpy(sim.data->qpos + f.qpos, sim.model->qpos0 + f.qpos, 7 * sizeof(mjtNum));
  std::fill(sim.data->qvel + f.dof, sim.data->qvel + f.dof + 6, 0.0);
}

// Pushes a finger onto its touch's pad: force_n along the pad's inward normal, damped
// along it, and a lateral spring-damper toward the pad's centre. On the touch's first
// step the finger is put approach_gap_m off the pad, at rest.
void press_finger(const Trainer& tr, CogSim& sim, const TrainerFinger& f, TouchAction& a) {
  const mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  double* qpos = d->qpos + f.qpos;
  double* qvel = d->qvel + f.dof;
  double* xfrc = d->xfrc_applied + 6 * f.body;
  const int site = tr.channel_pad_sites[a.channel][0];
  const double sign = tr.channel_pad_sites[a.channel][1];
  const double* P = d->site_xpos + 3 * site;
  const double* R = d->site_xmat + 9 * site;
  const double n[3] = {sign * R[1], sign * R[4], sign * R[7]};  // outward normal of the pad
  if (!a.started) {
    const double gap = m->geom_size[3 * m->body_geomadr[f.body]] + tr.params.approach_gap_m;
    for (int k = 0; k < 3; ++k) qpos[k] = P[k] + gap * n[k];
    qpos[3] = 1, qpos[4] = qpos[5] = qpos[6] = 0;
    std::fill(qvel, qvel + 6, 0.0);
    a.started = true;
  }
  double pad_vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, pad_vel, 0);  // [angular, linear], world frame
  double rel[3], vrel[3], rn = 0, vn = 0;
  for (int k = 0; k < 3; ++k) {
    rel[k] = qpos[k] - P[k];
    vrel[k] = qvel[k] - pad_vel[3 + k];
    rn += rel[k] * n[k];
    vn += vrel[k] * n[k];
  }
  const TrainerParams& p = tr.params;
  for (int k = 0; k < 3; ++k) {
    const double e = rel[k] - rn * n[k], ve = vrel[k] - vn * n[k];
    xfrc[k] += -a.force_n * n[k] - p.approach_damping_n_s_m * vn * n[k] - p.press_stiffness_n_m * e -
               p.press_damping_n_s_m * ve;
  }
  for (int k = 0; k < 3; ++k) xfrc[3 + k] = -1e-4 * qvel[3 + k];  // keep it from spinning
}

void apply_touch(Trainer& tr, CogSim& sim, double t) {
  tr.touches.erase(std::remove_if(tr.touches.begin(), tr.touches.end(), [&](const TouchAction& a) { return t >= a.t_end; }),
                   tr.touches.end());
  for (std::size_t i = 0; i < tr.fingers.size(); ++i) {
    const TrainerFinger& f = tr.fingers[i];
    float_finger(sim, f);
    auto active = std::find_if(tr.touches.begin(), tr.touches.end(),
                               [&](const TouchAction& a) { return a.finger == i && t >= a.t_start; });
    if (active == tr.touches.end()) park_finger(sim, f);
    else press_finger(tr, sim, f, *active);
  }
}

// The trainer's hands take (on) or let go of (off) an arm at the hand and the forearm.
void set_grab_welds(const Trainer& tr, CogSim& sim, bool right, bool on) {
  sim.model->eq_active[right ? tr.grab_eq_right : tr.grab_eq_left] = on;
  sim.model->eq_active[right ? tr.grab_forearm_eq_right : tr.grab_forearm_eq_left] = on;
}

void apply_grab(Trainer& tr, CogSim& sim, double t) {
  mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  auto end = [](const GrabAction& a) { return a.t_start + a.move_s + a.hold_s; };
  for (auto it = tr.grabs.begin(); it != tr.grabs.end();) {
    if (it->started && t >= end(*it)) {
      set_grab_welds(tr, sim, it->right, false);
      park_mocap(sim, require_id(sim, mjOBJ_BODY, "trainer_grip"));
      park_mocap(sim, require_id(sim, mjOBJ_BODY, "trainer_forearm_grip"));
      it = tr.grabs.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& a : tr.grabs) {
    if (t < a.t_start || t >= end(a)) continue;
    const auto& joints = arm_joints(a.right);
    if (!a.started) {
      for (std::size_t j = 0; j < 6; ++j) a.start[j] = joint_angle(sim, joints[j]);
      set_grab_welds(tr, sim, a.right, true);
      a.started = true;
    }
    // The grips follow the hand's and the forearm's poses in the interpolated posture,
    // given the robot's other joints as they are now.
    const double s = smoothstep((t - a.t_start) / a.move_s);
    mjData* k = tr.scratch.get();
    std::memcpy(k->qpos, d->qpos, m->nq * sizeof(mjtNum));
    std::memcpy(k->mocap_pos, d->mocap_pos, 3 * m->nmocap * sizeof(mjtNum));
    std::memcpy(k->mocap_quat, d->mocap_quat, 4 * m->nmocap * sizeof(mjtNum));
    for (std::size_t j = 0; j < 6; ++j) {
      const int jid = require_id(sim, mjOBJ_JOINT, joints[j]);
      k->qpos[m->jnt_qposadr[jid]] = a.start[j] + s * (a.posture[j] - a.start[j]);
    }
    mj_kinematics(m, k);
    const int hand = require_id(sim, mjOBJ_BODY, a.right ? "r_hand" : "l_hand");
    const int forearm = require_id(sim, mjOBJ_BODY, a.right ? "r_forearm" : "l_forearm");
    set_mocap(sim, tr.grip_mocap, k->xpos + 3 * hand, k->xquat + 4 * hand);
    set_mocap(sim, tr.forearm_grip_mocap, k->xpos + 3 * forearm, k->xquat + 4 * forearm);
  }
}

void apply_present(Trainer& tr, CogSim& sim, double t) {
  mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  auto end = [](const PresentAction& a) { return a.t_start + 2 * a.move_s + a.hold_s; };
  for (auto it = tr.presents.begin(); it != tr.presents.end();) {
    if (it->started && t >= end(*it)) {
      m->eq_active[present_eq(sim, it->object)] = 0;
      carry(sim, *it, false);
      // Put down where it lay, at rest: released on its lagging weld it kept the carry's
      // velocity, rolled off the table, and each later carry flung it further.
      const int jnt = require_id(sim, mjOBJ_JOINT, it->object);
      std::memcpy(d->qpos + m->jnt_qposadr[jnt], it->from.data(), 3 * sizeof(double));
      std::memcpy(d->qpos + m->jnt_qposadr[jnt] + 3, it->quat.data(), 4 * sizeof(double));
      std::fill(d->qvel + m->jnt_dofadr[jnt], d->qvel + m->jnt_dofadr[jnt] + 6, 0.0);
      park_mocap(sim, require_id(sim, mjOBJ_BODY, "trainer_present"));
      it = tr.presents.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& a : tr.presents) {
    if (t < a.t_start || t >= end(a)) continue;
    if (!a.started) {
      const int body = require_id(sim, mjOBJ_BODY, a.object);
      std::memcpy(a.from.data(), d->xpos + 3 * body, 3 * sizeof(double));
      std::memcpy(a.quat.data(), d->xquat + 4 * body, 4 * sizeof(double));
      const double* c = d->site_xpos + 3 * sim.head_center_site_id;
      const double* R = d->site_xmat + 9 * sim.head_center_site_id;
      const double local[3] = {a.distance * std::cos(a.tilt) * std::cos(a.pan),
                               a.distance * std::cos(a.tilt) * std::sin(a.pan), a.distance * std::sin(a.tilt)};
      for (int r = 0; r < 3; ++r) a.to[r] = c[r] + R[3 * r] * local[0] + R[3 * r + 1] * local[1] + R[3 * r + 2] * local[2];
      if (a.fixed) a.to = a.place;
      wake_toy(sim, a.object);  // before carry keeps its bits: a sleeping toy's are not its own
      m->eq_active[present_eq(sim, a.object)] = 1;
      carry(sim, a, true);
      a.started = true;
    }
    const double u = t - a.t_start;
    double s;  // 0 = where it lay, 1 = presented
    if (u < a.move_s) s = smoothstep(u / a.move_s);
    else if (u < a.move_s + a.hold_s) s = 1;
    else s = 1 - smoothstep((u - a.move_s - a.hold_s) / a.move_s);
    double pos[3];
    for (int k = 0; k < 3; ++k) pos[k] = a.from[k] + s * (a.to[k] - a.from[k]);
    set_mocap(sim, tr.present_mocap, pos, a.quat.data());
  }
}

void apply_walk(Trainer& tr, CogSim& sim, double t) {
  if (tr.walk.empty()) return;
  const auto& w = tr.walk;
  double x = w.front().x, y = w.front().y;
  if (t >= w.back().t) {
    x = w.back().x, y = w.back().y;
  } else if (t > w.front().t) {
    std::size_t i = 1;
    while (w[i].t <= t) ++i;
    const double s = (t - w[i - 1].t) / (w[i].t - w[i - 1].t);
    x = w[i - 1].x + s * (w[i].x - w[i - 1].x);
    y = w[i - 1].y + s * (w[i].y - w[i - 1].y);
  }
  const double yaw = std::atan2(-y, -x);  // face the robot
  const double pos[3] = {x, y, 0.0};
  const double quat[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  set_mocap(sim, tr.person_mocap, pos, quat);
}

// Schedules pressing channels[i] with finger i (1 or 2 channels, all different): all
// or nothing.
void schedule_touches(Trainer& tr, const CogSim& sim, const std::vector<std::string_view>& channels, double t_start,
                      double force_n, double duration_s) {
  COG_REQUIRE(!channels.empty() && channels.size() <= tr.fingers.size(), "squeeze: 1 or 2 channels, got " << channels.size());
  std::vector<std::size_t> index;
  for (auto ch : channels) index.push_back(tactile_channel_index(ch));
  if (index.size() == 2)
    COG_REQUIRE(index[0] != index[1], "squeeze: the finger and the thumb cannot press the same channel '"
                                          << std::string(channels[0]) << "'");
  require_schedule(sim, t_start, "squeeze");
  require_duration(duration_s, false, "squeeze", "duration");
  COG_REQUIRE(std::isfinite(force_n) && force_n > 0 && force_n <= tr.params.max_force_n,
              "squeeze force must be in (0, " << tr.params.max_force_n << "] N, got " << force_n);
  const double t_end = t_start + duration_s;
  for (const auto& a : tr.touches)
    COG_REQUIRE(a.finger >= index.size() || !overlaps(t_start, t_end, a.t_start, a.t_end),
                "squeeze at " << t_start << " s overlaps another touch of the trainer's "
                              << (a.finger == 0 ? "finger" : "thumb"));
  for (std::size_t i = 0; i < index.size(); ++i) {
    TouchAction a;
    a.channel = index[i];
    a.finger = i;
    a.t_start = t_start;
    a.t_end = t_end;
    a.force_n = force_n;
    tr.touches.push_back(a);
  }
}

}  // namespace

Trainer make_trainer(const CogSim& sim, const TrainerParams& params) {
  COG_REQUIRE(params.press_stiffness_n_m > 0 && params.press_damping_n_s_m > 0 && params.approach_damping_n_s_m > 0 &&
                  params.approach_gap_m > 0 && params.tap_duration_s > 0 && params.max_force_n > 0,
              "trainer parameters must all be positive");
  const mjModel* m = sim.model.get();
  Trainer tr;
  tr.params = params;
  for (std::size_t i = 0; i < kTrainerFingers.size(); ++i) {
    const std::string name(kTrainerFingers[i]);
    const int fj = require_id(sim, mjOBJ_JOINT, name);
    COG_REQUIRE(m->jnt_type[fj] == mjJNT_FREE, name << " must have a free joint");
    tr.fingers[i] = {require_id(sim, mjOBJ_BODY, name), m->jnt_qposadr[fj], m->jnt_dofadr[fj]};
  }
  for (auto [name, out] : {std::pair{"trainer_grip", &tr.grip_mocap}, std::pair{"trainer_forearm_grip", &tr.forearm_grip_mocap},
                           std::pair{"trainer_present", &tr.present_mocap}, std::pair{"person", &tr.person_mocap}}) {
    *out = m->body_mocapid[require_id(sim, mjOBJ_BODY, name)];
    COG_REQUIRE(*out >= 0, "body '" << name << "' must be a mocap body");
  }
  tr.grab_eq_right = require_id(sim, mjOBJ_EQUALITY, "grab_r_hand");
  tr.grab_eq_left = require_id(sim, mjOBJ_EQUALITY, "grab_l_hand");
  tr.grab_forearm_eq_right = require_id(sim, mjOBJ_EQUALITY, "grab_r_forearm");
  tr.grab_forearm_eq_left = require_id(sim, mjOBJ_EQUALITY, "grab_l_forearm");
  for (auto toy : kToys) present_eq(sim, std::string(toy));
  for (std::size_t c = 0; c < kTactileChannels.size(); ++c) {
    const int site = require_id(sim, mjOBJ_SITE, "pad_" + std::string(kTactileChannels[c]) + "_1");
    tr.channel_pad_sites[c] = {site, m->site_pos[3 * site + 1] > 0 ? 1 : -1};
  }
  tr.scratch.reset(mj_makeData(m));
  return tr;
}

void squeeze(Trainer& tr, const CogSim& sim, std::string_view channel, double t_start, double force_n,
             double duration_s) {
  schedule_touches(tr, sim, {channel}, t_start, force_n, duration_s);
}

void squeeze(Trainer& tr, const CogSim& sim, std::string_view finger_channel, std::string_view thumb_channel,
             double t_start, double force_n, double duration_s) {
  schedule_touches(tr, sim, {finger_channel, thumb_channel}, t_start, force_n, duration_s);
}

void tap(Trainer& tr, const CogSim& sim, std::string_view channel, double t_start, double force_n) {
  squeeze(tr, sim, channel, t_start, force_n, tr.params.tap_duration_s);
}

void grab_arm(Trainer& tr, const CogSim& sim, std::string_view arm, double t_start,
              const std::array<double, 6>& posture, double move_s, double hold_s) {
  COG_REQUIRE(arm == "right" || arm == "left", "arm must be 'right' or 'left', got '" << std::string(arm) << "'");
  const bool right = arm == "right";
  require_schedule(sim, t_start, "grab_arm");
  require_duration(move_s, false, "grab_arm", "move time");
  require_duration(hold_s, true, "grab_arm", "hold time");
  const auto& joints = arm_joints(right);
  for (std::size_t j = 0; j < 6; ++j) {
    const auto r = joint_range(sim, joints[j]);
    COG_REQUIRE(std::isfinite(posture[j]) && posture[j] >= r[0] && posture[j] <= r[1],
                "grab_arm: posture angle " << posture[j] << " for '" << std::string(joints[j]) << "' is outside ["
                                           << r[0] << ", " << r[1] << "]");
  }
  const double t_end = t_start + move_s + hold_s;
  for (const auto& a : tr.grabs)
    COG_REQUIRE(!overlaps(t_start, t_end, a.t_start, a.t_start + a.move_s + a.hold_s),
                "grab_arm at " << t_start << " s overlaps another grab");
  GrabAction a;
  a.right = right;
  a.t_start = t_start;
  a.move_s = move_s;
  a.hold_s = hold_s;
  a.posture = posture;
  tr.grabs.push_back(a);
}

void present_object_at(Trainer& tr, const CogSim& sim, std::string_view object, double t_start,
                       const std::array<double, 3>& place, double move_s, double hold_s) {
  COG_REQUIRE(std::isfinite(place[0]) && std::isfinite(place[1]) && std::isfinite(place[2]),
              "present_object_at: the place is not finite");
  const auto s = right_shoulder(sim);
  const double d = std::sqrt(std::pow(place[0] - s[0], 2) + std::pow(place[1] - s[1], 2) + std::pow(place[2] - s[2], 2));
  COG_REQUIRE(d <= kArmReachM + 1e-9, "present_object_at: the place is out of the right arm's reach ("
                                          << d << " m from the shoulder, reach " << kArmReachM << " m)");
  present_object(tr, sim, object, t_start, 0.0, 0.0, 0.5, move_s, hold_s);  // validates and schedules
  tr.presents.back().fixed = true;
  tr.presents.back().place = place;
}

std::array<double, 3> right_shoulder(const CogSim& sim) {
  const double* p = sim.data->xpos + 3 * require_id(sim, mjOBJ_BODY, "r_upper_arm");
  return {p[0], p[1], p[2]};
}

std::array<double, 3> palm_at(Trainer& tr, const CogSim& sim, const std::array<double, 6>& posture) {
  const mjModel* m = sim.model.get();
  for (std::size_t j = 0; j < 6; ++j) {
    const auto r = joint_range(sim, kRightArm[j]);
    COG_REQUIRE(std::isfinite(posture[j]) && posture[j] >= r[0] && posture[j] <= r[1],
                "palm_at: angle " << posture[j] << " for '" << std::string(kRightArm[j]) << "' is outside [" << r[0]
                                  << ", " << r[1] << "]");
  }
  mjData* k = tr.scratch.get();
  std::memcpy(k->qpos, sim.data->qpos, m->nq * sizeof(mjtNum));
  std::memcpy(k->mocap_pos, sim.data->mocap_pos, 3 * m->nmocap * sizeof(mjtNum));
  std::memcpy(k->mocap_quat, sim.data->mocap_quat, 4 * m->nmocap * sizeof(mjtNum));
  for (std::size_t j = 0; j < 6; ++j) k->qpos[m->jnt_qposadr[require_id(sim, mjOBJ_JOINT, kRightArm[j])]] = posture[j];
  mj_kinematics(m, k);
  const double* c = k->geom_xpos + 3 * require_id(sim, mjOBJ_GEOM, "r_palm");
  return {c[0], c[1], c[2]};
}

double palm_distance(const CogSim& sim, std::string_view object) {
  COG_REQUIRE(std::find(kToys.begin(), kToys.end(), object) != kToys.end(),
              "unknown toy '" << std::string(object) << "' (red_ball, green_tube, yellow_block, purple_cube)");
  const double* c = sim.data->geom_xpos + 3 * require_id(sim, mjOBJ_GEOM, "r_palm");
  const double* t = sim.data->xpos + 3 * require_id(sim, mjOBJ_BODY, std::string(object));
  return std::sqrt(std::pow(c[0] - t[0], 2) + std::pow(c[1] - t[1], 2) + std::pow(c[2] - t[2], 2));
}

void present_object(Trainer& tr, const CogSim& sim, std::string_view object, double t_start, double pan,
                    double tilt, double distance, double move_s, double hold_s) {
  COG_REQUIRE(std::find(kToys.begin(), kToys.end(), object) != kToys.end(),
              "unknown toy '" << std::string(object) << "' (red_ball, green_tube, yellow_block, purple_cube)");
  require_schedule(sim, t_start, "present_object");
  require_duration(move_s, false, "present_object", "move time");
  require_duration(hold_s, true, "present_object", "hold time");
  COG_REQUIRE(std::isfinite(pan) && std::fabs(pan) <= M_PI, "present_object: pan must be in [-pi, pi] rad");
  COG_REQUIRE(std::isfinite(tilt) && std::fabs(tilt) <= M_PI / 2, "present_object: tilt must be in [-pi/2, pi/2] rad");
  COG_REQUIRE(std::isfinite(distance) && distance >= 0.1 && distance <= 3.0,
              "present_object: distance must be in [0.1, 3] m, got " << distance);
  const double t_end = t_start + 2 * move_s + hold_s;
  for (const auto& a : tr.presents)
    COG_REQUIRE(!overlaps(t_start, t_end, a.t_start, a.t_start + 2 * a.move_s + a.hold_s),
                "present_object at " << t_start << " s overlaps another presentation");
  PresentAction a;
  a.object = std::string(object);
  a.t_start = t_start;
  a.move_s = move_s;
  a.hold_s = hold_s;
  a.pan = pan;
  a.tilt = tilt;
  a.distance = distance;
  tr.presents.push_back(a);
}

void walk_person(Trainer& tr, const std::vector<PersonWaypoint>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    COG_REQUIRE(std::isfinite(path[i].t) && std::isfinite(path[i].x) && std::isfinite(path[i].y),
                "walk_person: waypoint " << i << " is not finite");
    COG_REQUIRE(std::hypot(path[i].x, path[i].y) >= 0.4, "walk_person: waypoint " << i << " is inside the robot");
    if (i > 0) COG_REQUIRE(path[i].t > path[i - 1].t, "walk_person: waypoint times must increase strictly");
  }
  tr.walk = path;
}

void move_table(Trainer& tr, CogSim& sim, double x_m) {
  COG_REQUIRE(std::isfinite(x_m) && x_m >= 0.5 && x_m <= 3.0, "move_table: x must be in [0.5, 3] m, got " << x_m);
  COG_REQUIRE(tr.presents.empty(), "move_table: a presentation is scheduled or running");
  mjModel* m = sim.model.get();
  const int table = require_id(sim, mjOBJ_BODY, "table");
  const double dx = x_m - m->body_pos[3 * table];
  m->body_pos[3 * table] = x_m;
  for (auto toy : kToys) {  // qpos0 too: a reset puts the toys back on the moved table
    const int adr = m->jnt_qposadr[require_id(sim, mjOBJ_JOINT, std::string(toy))];
    sim.data->qpos[adr] += dx;
    m->qpos0[adr] += dx;
  }
  mj_forward(m, sim.data.get());
}

void trainer_step(Trainer& tr, CogSim& sim, int n_steps) {
  COG_REQUIRE(n_steps >= 0, "step count must be >= 0, got " << n_steps);
  for (int i = 0; i < n_steps; ++i) {
    const double t = sim_time(sim);
    apply_touch(tr, sim, t);
    apply_grab(tr, sim, t);
    apply_present(tr, sim, t);
    apply_walk(tr, sim, t);
    step(sim, 1);
  }
}

bool trainer_busy(const Trainer& tr, double t) {
  for (const auto& a : tr.touches)
    if (a.t_end > t) return true;
  for (const auto& a : tr.grabs)
    if (a.t_start + a.move_s + a.hold_s > t) return true;
  for (const auto& a : tr.presents)
    if (a.t_start + 2 * a.move_s + a.hold_s > t) return true;
  return false;
}

}  // namespace cog::devices
