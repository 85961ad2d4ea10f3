#pragma once
// SimWorld: the simulated robot as a node service (Services name "cog.sim"): the CogSim,
// its Trainer, the device adapters the glue modules drive (TorqueBoard, AdBoard,
// HeadBoard, Gyro) and the latest camera frames the world module rendered (as Camera
// objects for the framegrabbers). No CAF.
//
// Threading: in real mode the world module steps on its own thread while glue bodies run
// on the scheduler's threads, so every use of sim(), trainer() or a board must hold
// lock(). In deterministic mode all bodies share one thread and the lock is uncontended.
// Time: sim time 0 is robot time robot_t0(); the world module steps the sim so that
// sim_time == robot time − robot_t0 (Trainer schedules are in sim time).
#include <array>
#include <memory>
#include <mutex>
#include <string_view>

#include "devices/cog_sim.hpp"
#include "devices/sim_devices.hpp"
#include "devices/trainer.hpp"

namespace cog::devices {

/// The Services name under which boot_body puts the SimWorld.
inline constexpr const char* kSimWorldService = "cog.sim";

class SimWorld {
 public:
  /// Builds the sim (make_cog_sim; throws cog::InputError on bad params) and its trainer;
  /// robot_t0 (s) is the robot time of sim time 0.
  explicit SimWorld(const CogSimParams& params, double robot_t0 = 0.0);
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Hold while touching the sim, the trainer or a board.
  std::unique_lock<std::recursive_mutex> lock() const { return std::unique_lock<std::recursive_mutex>(m_); }
  CogSim& sim() { return *sim_; }
  const CogSim& sim() const { return *sim_; }
  Trainer& trainer() { return trainer_; }
  const CogSimParams& params() const { return sim_->params; }

  TorqueBoard& torque_board() { return mei_; }
  AdBoard& ad_board() { return uei_; }
  HeadBoard& head_board() { return head_; }
  Gyro& gyro() { return gyro_; }
  /// The framegrabber channel of a camera (kCameras name, else cog::InputError): grab()
  /// returns the latest frame the world module rendered (empty Image before the first).
  Camera& camera(std::string_view name);

  /// Robot time (s) of sim time 0; the world module may move it forward when it cannot
  /// keep up (real mode), so sim time slips rather than the sim running in bursts.
  double robot_t0() const { return robot_t0_; }
  void slip(double seconds) { robot_t0_ += seconds; }

  /// Whether the world module renders its cameras (on by default). A scenario closes the
  /// eyes while nothing is shown to them: each frame costs ~0.4 ms. Call under lock().
  void set_cameras_on(bool on) { cameras_on_ = on; }
  bool cameras_on() const { return cameras_on_; }

  /// Stores a rendered frame of camera index c (world module), img.t its exposure time.
  /// Frames have their own lock, so grabbing never waits on physics.
  void store_frame(std::size_t c, Image img, long frame_number);
  /// Number of the last stored frame of camera c (−1 before the first).
  long frame_number(std::size_t c) const;

 private:
  class StoredCamera final : public Camera {
   public:
    StoredCamera(SimWorld& w, std::size_t c) : w_(w), c_(c) {}
    std::string_view name() const override { return kCameras[c_]; }
    Image grab() override;

   private:
    SimWorld& w_;
    std::size_t c_;
  };

  mutable std::recursive_mutex m_;
  std::unique_ptr<CogSim> sim_;
  Trainer trainer_;
  SimTorqueBoard mei_;
  SimAdBoard uei_;
  SimHeadBoard head_;
  SimGyro gyro_;
  double robot_t0_;
  mutable std::mutex frames_m_;
  std::array<Image, kCameras.size()> frames_;
  std::array<long, kCameras.size()> frame_no_;
  std::array<std::unique_ptr<StoredCamera>, kCameras.size()> cameras_;
  bool cameras_on_ = true;
};

}  // namespace cog::devices
