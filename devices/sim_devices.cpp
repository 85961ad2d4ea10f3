#include "devices/sim_devices.hpp"

#include "common/check.hpp"

namespace cog::devices {

void SimTorqueBoard::command_torque(std::string_view joint, double torque_nm) { set_torque(sim_, joint, torque_nm); }
void SimTorqueBoard::command_torques(const std::vector<double>& torques_nm) { set_torques(sim_, torques_nm); }
double SimTorqueBoard::torque_limit(std::string_view joint) const { return devices::torque_limit(sim_, joint); }
double SimTorqueBoard::encoder(std::string_view joint) const {
  COG_REQUIRE(torque_joint_index(joint) >= kFirstEncoderJoint,
              "torque board has no encoder on '" << std::string(joint) << "' (arm joints are read by pots)");
  return encoder_angle(sim_, joint);
}

double SimAdBoard::pot(std::string_view joint) { return pot_angle(sim_, joint); }
std::vector<double> SimAdBoard::pots() {
  std::vector<double> out(kNumPotJoints);
  for (std::size_t i = 0; i < kNumPotJoints; ++i) out[i] = pot_angle(sim_, kTorqueJoints[i]);
  return out;
}
std::array<double, 6> SimAdBoard::tactile() {
  std::array<double, 6> out;
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = tactile_voltage(sim_, c);
  return out;
}

void SimHeadBoard::command_position(std::string_view joint, double angle_rad) {
  set_head_position(sim_, joint, angle_rad);
}
void SimHeadBoard::command_velocity(std::string_view joint, double velocity_rad_s) {
  set_head_velocity(sim_, joint, velocity_rad_s);
}
double SimHeadBoard::encoder(std::string_view joint) const {
  head_joint_index(joint);  // only head joints
  return encoder_angle(sim_, joint);
}
double SimHeadBoard::encoder_velocity(std::string_view joint) const {
  head_joint_index(joint);
  return joint_velocity(sim_, joint);
}

SimCamera::SimCamera(const CogSim& sim, Renderer& renderer, std::string_view camera)
    : sim_(sim), renderer_(renderer), name_(camera) {
  camera_index(camera);
}

}  // namespace cog::devices
