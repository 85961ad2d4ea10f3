#include "devices/render_thread.hpp"

#include "common/check.hpp"

namespace cog::devices {

RenderThread::RenderThread(const CogSim& sim, std::vector<std::string> cameras) : cameras_(std::move(cameras)) {
  COG_REQUIRE(!cameras_.empty(), "RenderThread: no cameras");
  for (const auto& c : cameras_) {
    camera_index(c);  // InputError naming an unknown camera
    views_.push_back(std::make_unique<CameraView>(sim));
  }
  frames_.resize(cameras_.size());
  // The OpenGL context belongs to the thread that makes it: the worker's.
  worker_.post([this, &sim] { renderer_ = std::make_unique<Renderer>(sim); });
  worker_.wait();  // rethrows RenderError
  gl_renderer_ = renderer_->gl_renderer();
}

RenderThread::~RenderThread() {
  try {
    worker_.wait();
  } catch (...) {  // a drawing error nobody collected: nothing to do with it now
  }
  worker_.post([this] { renderer_.reset(); });
  try {
    worker_.wait();
  } catch (...) {
  }
}

void RenderThread::submit(const CogSim& sim) {
  COG_REQUIRE(!pending_, "RenderThread::submit: the last frames were not collected");
  for (std::size_t i = 0; i < views_.size(); ++i) views_[i]->take(sim, cameras_[i]);
  worker_.post([this] {
    for (std::size_t i = 0; i < views_.size(); ++i) renderer_->draw(*views_[i], frames_[i]);
  });
  pending_ = true;
}

const std::vector<Image>& RenderThread::collect() {
  COG_REQUIRE(pending_, "RenderThread::collect: nothing submitted");
  pending_ = false;
  worker_.wait();  // rethrows what drawing threw
  return frames_;
}

}  // namespace cog::devices
