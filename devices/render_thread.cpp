#include "devices/render_thread.hpp"

#include <utility>

#include "common/check.hpp"

namespace cog::devices {

RenderThread::RenderThread(const CogSim& sim, std::vector<std::string> cameras) : cameras_(std::move(cameras)) {
  COG_REQUIRE(!cameras_.empty(), "RenderThread: no cameras");
  for (const auto& c : cameras_) {
    camera_index(c);  // InputError naming an unknown camera
    views_.push_back(std::make_unique<CameraView>(sim));
  }
  frames_.resize(cameras_.size());
  thread_ = std::thread([this, &sim] { run(sim); });
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [this] { return phase_ != Phase::kStarting; });
  if (phase_ == Phase::kStop) {  // the Renderer could not be built
    lk.unlock();
    thread_.join();
    std::rethrow_exception(error_);
  }
}

RenderThread::~RenderThread() {
  {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [this] { return phase_ != Phase::kJob; });
    phase_ = Phase::kStop;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderThread::run(const CogSim& sim) {
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = std::make_unique<Renderer>(sim);  // the context belongs to this thread
    gl_renderer_ = renderer->gl_renderer();
  } catch (...) {
    std::lock_guard<std::mutex> g(m_);
    error_ = std::current_exception();
    phase_ = Phase::kStop;
    cv_.notify_all();
    return;
  }
  std::unique_lock<std::mutex> lk(m_);
  phase_ = Phase::kIdle;
  cv_.notify_all();
  for (;;) {
    cv_.wait(lk, [this] { return phase_ == Phase::kJob || phase_ == Phase::kStop; });
    if (phase_ == Phase::kStop) return;
    lk.unlock();
    std::exception_ptr err;
    try {
      for (std::size_t i = 0; i < views_.size(); ++i) renderer->draw(*views_[i], frames_[i]);
    } catch (...) {
      err = std::current_exception();
    }
    lk.lock();
    error_ = err;
    phase_ = Phase::kDone;
    cv_.notify_all();
  }
}

void RenderThread::submit(const CogSim& sim) {
  COG_REQUIRE(!pending_, "RenderThread::submit: the last frames were not collected");
  for (std::size_t i = 0; i < views_.size(); ++i) views_[i]->take(sim, cameras_[i]);
  {
    std::lock_guard<std::mutex> g(m_);
    phase_ = Phase::kJob;
  }
  cv_.notify_all();
  pending_ = true;
}

const std::vector<Image>& RenderThread::collect() {
  COG_REQUIRE(pending_, "RenderThread::collect: nothing submitted");
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [this] { return phase_ == Phase::kDone; });
  phase_ = Phase::kIdle;
  pending_ = false;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return frames_;
}

}  // namespace cog::devices
