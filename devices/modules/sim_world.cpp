#include "devices/modules/sim_world.hpp"

#include "common/check.hpp"

namespace cog::devices {

SimWorld::SimWorld(const CogSimParams& params, double robot_t0)
    : sim_(make_cog_sim(params)),
      trainer_(make_trainer(*sim_)),
      mei_(*sim_),
      uei_(*sim_),
      head_(*sim_),
      gyro_(*sim_),
      robot_t0_(robot_t0) {
  COG_REQUIRE(std::isfinite(robot_t0) && robot_t0 >= 0, "SimWorld: robot_t0 must be finite and >= 0");
  frame_no_.fill(-1);
  for (std::size_t c = 0; c < kCameras.size(); ++c) cameras_[c] = std::make_unique<StoredCamera>(*this, c);
}

Camera& SimWorld::camera(std::string_view name) { return *cameras_[camera_index(name)]; }

void SimWorld::store_frame(std::size_t c, Image img, long frame_number) {
  COG_CHECK(c < kCameras.size(), "store_frame: camera " << c);
  std::lock_guard<std::mutex> g(frames_m_);
  frames_[c] = std::move(img);
  frame_no_[c] = frame_number;
}

long SimWorld::frame_number(std::size_t c) const {
  COG_CHECK(c < kCameras.size(), "frame_number: camera " << c);
  std::lock_guard<std::mutex> g(frames_m_);
  return frame_no_[c];
}

Image SimWorld::StoredCamera::grab() {
  std::lock_guard<std::mutex> g(w_.frames_m_);
  return w_.frames_[c_];
}

}  // namespace cog::devices
