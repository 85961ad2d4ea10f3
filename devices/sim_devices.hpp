#pragma once
// The device interfaces implemented on a CogSim (and a Renderer for the cameras), so a
// module written against TorqueBoard, AdBoard, HeadBoard, Gyro and Camera runs on the
// simulation unchanged. Each adapter holds a reference to the sim; the sim (and
// renderer) must outlive it, and all of them are used on the sim's one thread.
#include <string>

#include "devices/cog_sim.hpp"
#include "devices/interfaces.hpp"
#include "devices/renderer.hpp"

namespace cog::devices {

/// TorqueBoard on the sim: commands go through the SEA lag; encoders on the torso.
class SimTorqueBoard final : public TorqueBoard {
 public:
  explicit SimTorqueBoard(CogSim& sim) : sim_(sim) {}
  void command_torque(std::string_view joint, double torque_nm) override;
  void command_torques(const std::vector<double>& torques_nm) override;
  double torque_limit(std::string_view joint) const override;
  double encoder(std::string_view joint) const override;

 private:
  CogSim& sim_;
};

/// AdBoard on the sim: noisy potentiometers and FSR channel voltages.
class SimAdBoard final : public AdBoard {
 public:
  explicit SimAdBoard(CogSim& sim) : sim_(sim) {}
  double pot(std::string_view joint) override;
  std::vector<double> pots() override;
  std::array<double, 6> tactile() override;

 private:
  CogSim& sim_;
};

/// HeadBoard on the sim: position servos and quantized encoders.
class SimHeadBoard final : public HeadBoard {
 public:
  explicit SimHeadBoard(CogSim& sim) : sim_(sim) {}
  void command_position(std::string_view joint, double angle_rad) override;
  void command_velocity(std::string_view joint, double velocity_rad_s) override;
  double encoder(std::string_view joint) const override;
  double encoder_velocity(std::string_view joint) const override;

 private:
  CogSim& sim_;
};

/// Gyro on the sim.
class SimGyro final : public Gyro {
 public:
  explicit SimGyro(CogSim& sim) : sim_(sim) {}
  GyroReading read() override { return read_gyro(sim_); }

 private:
  CogSim& sim_;
};

/// One eye camera on the sim, rendered by a Renderer of the calling thread.
class SimCamera final : public Camera {
 public:
  /// camera must be one of kCameras (else cog::InputError).
  SimCamera(const CogSim& sim, Renderer& renderer, std::string_view camera);
  std::string_view name() const override { return name_; }
  Image grab() override { return renderer_.render(sim_, name_); }

 private:
  const CogSim& sim_;
  Renderer& renderer_;
  std::string name_;
};

}  // namespace cog::devices
