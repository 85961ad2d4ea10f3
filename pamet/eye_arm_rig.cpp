#include "pamet/eye_arm_rig.hpp"

#include <algorithm>
#include <string_view>

#include "devices/renderer.hpp"

namespace cog::pamet::eye_arm {

namespace {

/// PD gains holding a torque joint (N·m/rad, N·m·s/rad), on top of gravity compensation.
std::array<double, 2> gains(std::string_view joint) {
  if (joint == "hip_a" || joint == "hip_b") return {400, 40};
  if (joint == "yoke") return {100, 10};
  if (joint == "r_thumb" || joint == "r_paddle") return {0.5, 0.02};
  if (joint.find("wr_") != std::string_view::npos) return {6, 0.3};
  if (joint.find("elbow") != std::string_view::npos || joint.find("sh_c") != std::string_view::npos) return {20, 1.5};
  return {50, 4};
}


}  // namespace

double min_jerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

Rig::Rig(const EyeArmParams& p) {
  devices::CogSimParams sp;
  sp.seed = p.seed;
  sp.timestep_s = p.timestep_s;
  sim = devices::make_cog_sim(sp);
  for (std::size_t i = 0; i < target.size(); ++i) {
    target[i] = devices::joint_angle(*sim, devices::kTorqueJoints[i]);
    dof[i] = sim->model->jnt_dofadr[sim->torque_joint_id[i]];
  }
  for (std::size_t k = 0; k < 4; ++k) {
    arm[k] = devices::torque_joint_index(p.joints[k]);
    target[arm[k]] = std::clamp(0.5 * (p.lo[k] + p.hi[k]), p.lo[k], p.hi[k]);
  }
  palm = devices::require_id(*sim, mjOBJ_GEOM, "r_palm");
  devices::set_head_position(*sim, "neck_pan", p.neck_pan);
  devices::set_head_position(*sim, "neck_tilt", p.neck_tilt);
  devices::set_head_position(*sim, "eye_tilt", p.eye_tilt);
}

void Rig::step() {
  std::vector<double> tau(target.size());
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const auto j = devices::kTorqueJoints[i];
    const auto [kp, kd] = gains(j);
    tau[i] = kp * (target[i] - devices::joint_angle(*sim, j)) - kd * devices::joint_velocity(*sim, j) +
             sim->data->qfrc_bias[dof[i]];
    const double lim = devices::torque_limit(*sim, j);
    tau[i] = std::clamp(tau[i], -lim, lim);
  }
  devices::set_torques(*sim, tau);
  devices::step(*sim, 1);
}

std::array<double, 3> Rig::spot(const std::array<double, 3>& off) {
  mj_kinematics(sim->model.get(), sim->data.get());
  mj_camlight(sim->model.get(), sim->data.get());
  const double* c = sim->data->geom_xpos + 3 * palm;
  const double* r = sim->data->geom_xmat + 9 * palm;
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) w[i] = c[i] + r[3 * i] * off[0] + r[3 * i + 1] * off[1] + r[3 * i + 2] * off[2];
  return w;
}

std::array<double, 3> eye_frame_point(const devices::CogSim& sim, std::string_view camera, const std::array<double, 3>& p) {
  const int cid = devices::require_id(sim, mjOBJ_CAMERA, camera);
  const double* c = sim.data->cam_xpos + 3 * cid;
  const double* R = sim.data->cam_xmat + 9 * cid;  // columns: camera x (right), y (up), z (back)
  const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  return {R[0] * d[0] + R[3] * d[1] + R[6] * d[2], R[1] * d[0] + R[4] * d[1] + R[7] * d[2],
          -(R[2] * d[0] + R[5] * d[1] + R[8] * d[2])};
}

}  // namespace cog::pamet::eye_arm
