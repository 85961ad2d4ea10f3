#include "common/worker.hpp"

#include <pthread.h>

#include <utility>

namespace cog {

Worker::Worker(const std::string& name) : thread_([this] { run(); }) {
  pthread_setname_np(thread_.native_handle(), name.substr(0, 15).c_str());
}

Worker::~Worker() {
  {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [this] { return !has_job_; });
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Worker::run() {
  std::unique_lock<std::mutex> lk(m_);
  for (;;) {
    cv_.wait(lk, [this] { return has_job_ || stop_; });
    if (!has_job_) return;  // stopping, nothing left to run
    auto job = std::move(job_);
    lk.unlock();
    std::exception_ptr err;
    try {
      job();
    } catch (...) {
      err = std::current_exception();
    }
    lk.lock();
    error_ = err;
    has_job_ = false;
    cv_.notify_all();
  }
}

void Worker::post(std::function<void()> job) {
  wait();
  {
    std::lock_guard<std::mutex> g(m_);
    job_ = std::move(job);
    has_job_ = true;
  }
  cv_.notify_all();
  posted_ = true;
}

void Worker::wait() {
  if (!posted_) return;
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [this] { return !has_job_; });
  posted_ = false;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace cog
