#include "devices/cog_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "common/check.hpp"

#ifndef COG_DEVICES_MODEL_DIR
#define COG_DEVICES_MODEL_DIR "devices/models"
#endif

namespace cog::devices {
namespace {

int find_id(const mjModel* m, int type, std::string_view name) {
  return mj_name2id(m, type, std::string(name).c_str());
}

// Joint id among the 24 robot joints, or InputError.
int robot_joint_id(const CogSim& sim, std::string_view name) {
  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i)
    if (kTorqueJoints[i] == name) return sim.torque_joint_id[i];
  for (std::size_t i = 0; i < kHeadJoints.size(); ++i)
    if (kHeadJoints[i] == name) return sim.head_joint_id[i];
  COG_REQUIRE(false, "unknown robot joint '" << std::string(name) << "'");
  return -1;
}

double clamp_to_range(const mjModel* m, int jid, double q) {
  return std::clamp(q, m->jnt_range[2 * jid], m->jnt_range[2 * jid + 1]);
}

void require_finite(double v, const char* what, std::string_view joint) {
  COG_REQUIRE(std::isfinite(v), what << " for '" << std::string(joint) << "' is not finite");
}

// cog.xml's collision bits: the room's (a sleeping toy stops touching what it lies on)
// and the toys' own (an awake toy still touches a sleeping one).
constexpr int kRoomBit = 1, kToyBit = 8;

void set_sleep_bits(mjModel* m, const ToySleep& t) {
  for (std::size_t i = 0; i < t.geoms.size(); ++i) {
    m->geom_contype[t.geoms[i]] = t.asleep ? 0 : t.contype[i];
    m->geom_conaffinity[t.geoms[i]] = t.asleep ? (t.conaffinity[i] & ~kRoomBit) | kToyBit : t.conaffinity[i];
  }
}

ToySleep toy_sleep_of(const mjModel* m, std::string_view name) {
  ToySleep t;
  t.body = find_id(m, mjOBJ_BODY, name);
  const int jnt = find_id(m, mjOBJ_JOINT, name);
  COG_REQUIRE(t.body >= 0 && jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE && m->jnt_bodyid[jnt] == t.body,
              "model lacks toy '" << std::string(name) << "' (a body with a free joint of that name)");
  t.qpos_adr = m->jnt_qposadr[jnt];
  t.dof_adr = m->jnt_dofadr[jnt];
  for (int g = m->body_geomadr[t.body]; g < m->body_geomadr[t.body] + m->body_geomnum[t.body]; ++g) {
    t.geoms.push_back(g);
    t.contype.push_back(m->geom_contype[g]);
    t.conaffinity.push_back(m->geom_conaffinity[g]);
  }
  for (int e = 0; e < m->neq; ++e)
    if (m->eq_obj1id[e] == t.body || m->eq_obj2id[e] == t.body) t.holding_eqs.push_back(e);
  return t;
}

bool held(const mjModel* m, const ToySleep& t) {
  for (int e : t.holding_eqs)
    if (m->eq_active[e]) return true;
  return false;
}

bool has_geom(const ToySleep& t, int g) { return std::find(t.geoms.begin(), t.geoms.end(), g) != t.geoms.end(); }

// Whether anything touches sleeping toy t but an awake toy that has itself stayed put for
// half the sleep time (toys lying on each other settle together, and would otherwise
// wake each other in turn for ever).
bool touched(const CogSim& sim, const ToySleep& t) {
  const mjData* d = sim.data.get();
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    if (!has_geom(t, g1) && !has_geom(t, g2)) continue;
    const int other = has_geom(t, g1) ? g2 : g1;
    bool settled = false;
    for (const auto& o : sim.toys)
      settled = settled || (has_geom(o, other) && !o.asleep && o.still_s >= 0.5 * sim.params.sleep_after_s);
    if (!settled) return true;
  }
  return false;
}

// Whether awake toy t holds nothing up: each of its contacts is with something fixed to
// the world (the table, the floor), a sleeping toy, or an awake toy lower than it (which
// it lies on). Only then may it sleep: asleep, a toy no longer holds up what lies on it
// (MuJoCo moves it in the step, and only afterwards is it put back).
bool holds_nothing_up(const CogSim& sim, const ToySleep& t) {
  const mjModel* m = sim.model.get();
  const mjData* d = sim.data.get();
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    if (!has_geom(t, g1) && !has_geom(t, g2)) continue;
    const int other = has_geom(t, g1) ? g2 : g1;
    const int body = m->geom_bodyid[other];
    if (m->body_weldid[body] == 0) continue;
    bool below = false;
    for (const auto& o : sim.toys)
      below = below || (has_geom(o, other) && (o.asleep || d->xpos[3 * body + 2] < d->xpos[3 * t.body + 2]));
    if (!below) return false;
  }
  return true;
}

bool moved_from_outside(const mjData* d, const ToySleep& t) {
  for (int k = 0; k < 7; ++k)
    if (d->qpos[t.qpos_adr + k] != t.pose[k]) return true;
  for (int k = 0; k < 6; ++k)
    if (d->qvel[t.dof_adr + k] != 0) return true;
  return false;
}

// Whether a toy at qpos q is still near where its stay began (t.pose).
bool stayed(const CogSimParams& p, const ToySleep& t, const double* q) {
  const double dx = q[0] - t.pose[0], dy = q[1] - t.pose[1], dz = q[2] - t.pose[2];
  const double dot = std::fabs(q[3] * t.pose[3] + q[4] * t.pose[4] + q[5] * t.pose[5] + q[6] * t.pose[6]);
  return dx * dx + dy * dy + dz * dz < p.sleep_drift_m * p.sleep_drift_m &&
         2.0 * std::acos(std::min(1.0, dot)) < p.sleep_turn_rad;
}

void fall_asleep(mjModel* m, mjData* d, ToySleep& t) {
  t.asleep = true;
  std::copy(d->qpos + t.qpos_adr, d->qpos + t.qpos_adr + 7, t.pose.begin());
  std::fill(d->qvel + t.dof_adr, d->qvel + t.dof_adr + 6, 0.0);
  set_sleep_bits(m, t);
}

void wake(mjModel* m, ToySleep& t) {
  t.asleep = false;
  t.still_s = 0;
  set_sleep_bits(m, t);
}

// Before a step: a sleeping toy moved from outside wakes.
void wake_moved_toys(CogSim& sim) {
  for (auto& t : sim.toys)
    if (t.asleep && (moved_from_outside(sim.data.get(), t) || held(sim.model.get(), t))) wake(sim.model.get(), t);
}

// After a step: a sleeping toy that was touched wakes (keeping the step's motion), one
// that was not keeps its pose; an awake toy that stayed put long enough, free, sleeps.
void sleep_or_wake_toys(CogSim& sim) {
  mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  const CogSimParams& p = sim.params;
  for (auto& t : sim.toys) {
    if (t.asleep) {
      if (touched(sim, t) || held(m, t)) {
        wake(m, t);
      } else {
        std::copy(t.pose.begin(), t.pose.end(), d->qpos + t.qpos_adr);
        std::fill(d->qvel + t.dof_adr, d->qvel + t.dof_adr + 6, 0.0);
      }
      continue;
    }
    const double* q = d->qpos + t.qpos_adr;
    if (held(m, t) || !stayed(p, t, q)) {  // a new stay begins here
      std::copy(q, q + 7, t.pose.begin());
      t.still_s = 0;
    } else {
      t.still_s += m->opt.timestep;
    }
    if (p.toys_sleep && t.still_s >= p.sleep_after_s - 1e-9 && holds_nothing_up(sim, t)) fall_asleep(m, d, t);
  }
}

const ToySleep& toy_of(const CogSim& sim, std::string_view toy) {
  for (std::size_t i = 0; i < kToys.size(); ++i)
    if (kToys[i] == toy) return sim.toys[i];
  COG_REQUIRE(false, "unknown toy '" << std::string(toy) << "'");
  return sim.toys[0];
}

}  // namespace

std::string default_model_path() {
  if (const char* src = std::getenv("COG_SOURCE_DIR"); src && *src)
    return std::string(src) + "/devices/models/cog.xml";
  return std::string(COG_DEVICES_MODEL_DIR) + "/cog.xml";
}

std::unique_ptr<CogSim> make_cog_sim(const CogSimParams& params) {
  COG_REQUIRE(std::isfinite(params.timestep_s) && params.timestep_s > 0 && params.timestep_s <= 0.01,
              "CogSim timestep must be in (0, 0.01] s, got " << params.timestep_s);
  COG_REQUIRE(params.pot_noise_rad >= 0 && params.tactile_noise_v >= 0 &&
                  params.gyro_rate_noise_rad_s >= 0 && params.gyro_incl_noise_rad >= 0 &&
                  params.encoder_resolution_rad >= 0,
              "CogSim noise levels and encoder resolution must be >= 0 (and not NaN)");
  sea_time_constant(params.sea);  // validates
  fsr_voltage(params.fsr, 0.0);   // validates
  const std::string path = params.model_path.empty() ? default_model_path() : params.model_path;
  COG_REQUIRE(std::ifstream(path).good(), "cannot open Cog model file '" << path << "'");
  char err[1000] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  COG_REQUIRE(raw != nullptr, "MuJoCo cannot load '" << path << "': " << err);

  auto sim = std::make_unique<CogSim>();
  sim->params = params;
  sim->params.model_path = path;
  sim->model.reset(raw);
  mjModel* m = sim->model.get();
  m->opt.timestep = params.timestep_s;
  sim->rng = Rng::for_module(params.seed, "devices.cog_sim");

  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) {
    const std::string n(kTorqueJoints[i]);
    sim->torque_joint_id[i] = find_id(m, mjOBJ_JOINT, n);
    sim->torque_actuator_id[i] = find_id(m, mjOBJ_ACTUATOR, n);
    COG_REQUIRE(sim->torque_joint_id[i] >= 0 && sim->torque_actuator_id[i] >= 0,
                "model '" << path << "' lacks joint or actuator '" << n << "'");
    COG_REQUIRE(m->actuator_ctrllimited[sim->torque_actuator_id[i]],
                "actuator '" << n << "' must have a ctrlrange (its torque limit)");
  }
  for (std::size_t i = 0; i < kHeadJoints.size(); ++i) {
    const std::string n(kHeadJoints[i]);
    sim->head_joint_id[i] = find_id(m, mjOBJ_JOINT, n);
    sim->head_actuator_id[i] = find_id(m, mjOBJ_ACTUATOR, n);
    COG_REQUIRE(sim->head_joint_id[i] >= 0 && sim->head_actuator_id[i] >= 0,
                "model '" << path << "' lacks head joint or actuator '" << n << "'");
  }
  // Group the touch pads, named pad_<digit>_<surface>_<k>, into the six channels.
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] != mjSENS_TOUCH) continue;
    const char* nm = mj_id2name(m, mjOBJ_SENSOR, s);
    const std::string name = nm ? nm : "";
    bool placed = false;
    for (std::size_t c = 0; c < kTactileChannels.size(); ++c) {
      const std::string prefix = "pad_" + std::string(kTactileChannels[c]) + "_";
      if (name.rfind(prefix, 0) == 0) {
        sim->pad_sensor_adr[c].push_back(m->sensor_adr[s]);
        placed = true;
      }
    }
    COG_REQUIRE(placed, "touch sensor '" << name << "' is not a pad of a tactile channel");
  }
  for (std::size_t c = 0; c < kTactileChannels.size(); ++c)
    COG_REQUIRE(!sim->pad_sensor_adr[c].empty(),
                "model has no pads for tactile channel '" << kTactileChannels[c] << "'");
  const int gyro = find_id(m, mjOBJ_SENSOR, "head_gyro");
  COG_REQUIRE(gyro >= 0 && m->sensor_type[gyro] == mjSENS_GYRO, "model lacks gyro 'head_gyro'");
  sim->gyro_sensor_adr = m->sensor_adr[gyro];
  sim->gyro_site_id = m->sensor_objid[gyro];
  sim->head_center_site_id = find_id(m, mjOBJ_SITE, "head_center");
  COG_REQUIRE(sim->head_center_site_id >= 0, "model lacks site 'head_center'");

  for (std::size_t i = 0; i < kToys.size(); ++i) sim->toys[i] = toy_sleep_of(m, kToys[i]);
  COG_REQUIRE(params.sleep_after_s > 0 && params.sleep_drift_m > 0 && params.sleep_turn_rad > 0,
              "CogSim sleep_after_s, sleep_drift_m and sleep_turn_rad must be > 0");

  sim->data.reset(mj_makeData(m));
  COG_CHECK(sim->data != nullptr, "mj_makeData failed");
  for (std::size_t i = 0; i < kHeadJoints.size(); ++i)
    sim->head_target_rad[i] = sim->data->qpos[m->jnt_qposadr[sim->head_joint_id[i]]];
  mj_forward(m, sim->data.get());
  return sim;
}

void step(CogSim& sim, int n_steps) {
  COG_REQUIRE(n_steps >= 0, "step count must be >= 0, got " << n_steps);
  const mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  const double dt = m->opt.timestep;
  const double a = 1.0 - std::exp(-dt / sea_time_constant(sim.params.sea));
  for (int k = 0; k < n_steps; ++k) {
    for (std::size_t i = 0; i < kHeadJoints.size(); ++i) {
      const int jid = sim.head_joint_id[i];
      sim.head_target_rad[i] = clamp_to_range(m, jid, sim.head_target_rad[i] + sim.head_velocity_rad_s[i] * dt);
    }
    for (std::size_t i = 0; i < kTorqueJoints.size(); ++i)
      sim.delivered_nm[i] += a * (sim.commanded_nm[i] - sim.delivered_nm[i]);
    wake_moved_toys(sim);
    mj_step1(m, d);
    for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) d->ctrl[sim.torque_actuator_id[i]] = sim.delivered_nm[i];
    for (std::size_t i = 0; i < kHeadJoints.size(); ++i) d->ctrl[sim.head_actuator_id[i]] = sim.head_target_rad[i];
    mj_step2(m, d);
    sleep_or_wake_toys(sim);
  }
}

double sim_time(const CogSim& sim) { return sim.data->time; }

bool toy_asleep(const CogSim& sim, std::string_view toy) { return toy_of(sim, toy).asleep; }

void wake_toy(CogSim& sim, std::string_view toy) {
  auto& t = const_cast<ToySleep&>(toy_of(sim, toy));
  if (t.asleep) wake(sim.model.get(), t);
}

void set_torque(CogSim& sim, std::string_view joint, double torque_nm) {
  const std::size_t i = torque_joint_index(joint);
  require_finite(torque_nm, "torque command", joint);
  const double lim = torque_limit(sim, joint);
  sim.commanded_nm[i] = std::clamp(torque_nm, -lim, lim);
}

void set_torques(CogSim& sim, const std::vector<double>& torques_nm) {
  COG_REQUIRE(torques_nm.size() == kTorqueJoints.size(),
              "expected " << kTorqueJoints.size() << " torques, got " << torques_nm.size());
  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) require_finite(torques_nm[i], "torque command", kTorqueJoints[i]);
  for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) set_torque(sim, kTorqueJoints[i], torques_nm[i]);
}

double torque_limit(const CogSim& sim, std::string_view joint) {
  const int aid = sim.torque_actuator_id[torque_joint_index(joint)];
  const double* r = sim.model->actuator_ctrlrange + 2 * aid;
  return std::min(std::fabs(r[0]), std::fabs(r[1]));
}

double delivered_torque(const CogSim& sim, std::string_view joint) {
  return sim.delivered_nm[torque_joint_index(joint)];
}

double joint_angle(const CogSim& sim, std::string_view joint) {
  return sim.data->qpos[sim.model->jnt_qposadr[robot_joint_id(sim, joint)]];
}

double joint_velocity(const CogSim& sim, std::string_view joint) {
  return sim.data->qvel[sim.model->jnt_dofadr[robot_joint_id(sim, joint)]];
}

std::array<double, 2> joint_range(const CogSim& sim, std::string_view joint) {
  const int jid = robot_joint_id(sim, joint);
  return {sim.model->jnt_range[2 * jid], sim.model->jnt_range[2 * jid + 1]};
}

void set_joint_angle(CogSim& sim, std::string_view joint, double angle_rad) {
  const int jid = robot_joint_id(sim, joint);
  require_finite(angle_rad, "joint angle", joint);
  const auto r = joint_range(sim, joint);
  COG_REQUIRE(angle_rad >= r[0] && angle_rad <= r[1],
              "angle " << angle_rad << " for '" << std::string(joint) << "' is outside its range ["
                       << r[0] << ", " << r[1] << "]");
  const mjModel* m = sim.model.get();
  sim.data->qpos[m->jnt_qposadr[jid]] = angle_rad;
  sim.data->qvel[m->jnt_dofadr[jid]] = 0;
  if (joint == "r_thumb") {  // keep the linked finger with it
    const int fid = find_id(m, mjOBJ_JOINT, "r_finger");
    if (fid >= 0) {
      sim.data->qpos[m->jnt_qposadr[fid]] = angle_rad;
      sim.data->qvel[m->jnt_dofadr[fid]] = 0;
    }
  }
  for (std::size_t i = 0; i < kHeadJoints.size(); ++i)
    if (kHeadJoints[i] == joint) {
      sim.head_target_rad[i] = angle_rad;
      sim.head_velocity_rad_s[i] = 0;
    }
  mj_forward(m, sim.data.get());
}

double pot_angle(CogSim& sim, std::string_view joint) {
  const std::size_t i = torque_joint_index(joint);
  COG_REQUIRE(i < kNumPotJoints, "joint '" << std::string(joint) << "' has no potentiometer (torso joints use encoders)");
  return joint_angle(sim, joint) + sim.params.pot_noise_rad * sim.rng.normal();
}

double encoder_angle(const CogSim& sim, std::string_view joint) {
  bool has_encoder = false;
  for (std::size_t i = kFirstEncoderJoint; i < kTorqueJoints.size(); ++i) has_encoder |= kTorqueJoints[i] == joint;
  for (auto h : kHeadJoints) has_encoder |= h == joint;
  COG_REQUIRE(has_encoder, "joint '" << std::string(joint) << "' has no encoder (arm joints use potentiometers)");
  const double q = joint_angle(sim, joint);
  const double res = sim.params.encoder_resolution_rad;
  return res > 0 ? std::round(q / res) * res : q;
}

double tactile_force(const CogSim& sim, std::size_t channel) {
  COG_REQUIRE(channel < kTactileChannels.size(), "tactile channel index " << channel << " out of range 0..5");
  double f = 0;
  for (int adr : sim.pad_sensor_adr[channel]) f += sim.data->sensordata[adr];
  return f;
}

double tactile_voltage(CogSim& sim, std::size_t channel) {
  const double v = fsr_voltage(sim.params.fsr, tactile_force(sim, channel)) + sim.params.tactile_noise_v * sim.rng.normal();
  return std::clamp(v, 0.0, sim.params.fsr.v_max);
}

GyroReading read_gyro(CogSim& sim) {
  GyroReading g;
  const auto inc = inclination(sim.data->site_xmat + 9 * sim.gyro_site_id);
  g.pitch = inc[0] + sim.params.gyro_incl_noise_rad * sim.rng.normal();
  g.roll = inc[1] + sim.params.gyro_incl_noise_rad * sim.rng.normal();
  for (int k = 0; k < 3; ++k)
    g.angular_velocity[k] = sim.data->sensordata[sim.gyro_sensor_adr + k] + sim.params.gyro_rate_noise_rad_s * sim.rng.normal();
  return g;
}

void set_head_position(CogSim& sim, std::string_view joint, double angle_rad) {
  const std::size_t i = head_joint_index(joint);
  require_finite(angle_rad, "head position", joint);
  sim.head_target_rad[i] = clamp_to_range(sim.model.get(), sim.head_joint_id[i], angle_rad);
  sim.head_velocity_rad_s[i] = 0;
}

void set_head_velocity(CogSim& sim, std::string_view joint, double velocity_rad_s) {
  const std::size_t i = head_joint_index(joint);
  require_finite(velocity_rad_s, "head velocity", joint);
  sim.head_velocity_rad_s[i] = velocity_rad_s;
}

CogSimSnapshot snapshot(const CogSim& sim) {
  const mjModel* m = sim.model.get();
  CogSimSnapshot s;
  s.data.reset(mj_makeData(m));
  COG_CHECK(s.data != nullptr, "mj_makeData failed");
  mj_copyData(s.data.get(), m, sim.data.get());
  s.eq_active.assign(m->eq_active, m->eq_active + m->neq);
  s.commanded_nm = sim.commanded_nm;
  s.delivered_nm = sim.delivered_nm;
  s.head_target_rad = sim.head_target_rad;
  s.head_velocity_rad_s = sim.head_velocity_rad_s;
  s.rng = sim.rng;
  s.toys = sim.toys;
  return s;
}

void restore(CogSim& sim, const CogSimSnapshot& s) {
  mjModel* m = sim.model.get();
  COG_REQUIRE(s.data && s.data->nbuffer == sim.data->nbuffer && static_cast<int>(s.eq_active.size()) == m->neq,
              "snapshot is not of this sim's model");
  mj_copyData(sim.data.get(), m, s.data.get());
  std::copy(s.eq_active.begin(), s.eq_active.end(), m->eq_active);
  sim.commanded_nm = s.commanded_nm;
  sim.delivered_nm = s.delivered_nm;
  sim.head_target_rad = s.head_target_rad;
  sim.head_velocity_rad_s = s.head_velocity_rad_s;
  sim.rng = s.rng;
  sim.toys = s.toys;
  for (const auto& t : sim.toys) set_sleep_bits(m, t);
}

int require_id(const CogSim& sim, int mjobj_type, std::string_view name) {
  const int id = find_id(sim.model.get(), mjobj_type, name);
  COG_REQUIRE(id >= 0, "model has no object '" << std::string(name) << "' of that type");
  return id;
}

}  // namespace cog::devices
