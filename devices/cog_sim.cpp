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
    mj_step1(m, d);
    for (std::size_t i = 0; i < kTorqueJoints.size(); ++i) d->ctrl[sim.torque_actuator_id[i]] = sim.delivered_nm[i];
    for (std::size_t i = 0; i < kHeadJoints.size(); ++i) d->ctrl[sim.head_actuator_id[i]] = sim.head_target_rad[i];
    mj_step2(m, d);
  }
}

double sim_time(const CogSim& sim) { return sim.data->time; }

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
}

int require_id(const CogSim& sim, int mjobj_type, std::string_view name) {
  const int id = find_id(sim.model.get(), mjobj_type, name);
  COG_REQUIRE(id >= 0, "model has no object '" << std::string(name) << "' of that type");
  return id;
}

}  // namespace cog::devices
