#pragma once
// Worker: one thread that runs the jobs posted to it, one at a time, for a caller that
// hands work to another core and waits for it before it uses the result (the world's
// render thread, eye/vision's pipeline). A job's result depends only on what the job
// reads, never on when it ran, so a deterministic caller stays deterministic as long as
// it waits before it looks.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace cog {

class Worker {
 public:
  /// Starts the thread, named `name` (at most 15 characters show, e.g. in `top -H`).
  explicit Worker(const std::string& name);
  /// Waits for the job in flight (its error, if any, is dropped) and joins the thread.
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  /// Runs `job` on the thread. One job at a time: posting while one is in flight first
  /// waits for it (rethrowing its error, and then `job` is not posted).
  void post(std::function<void()> job);
  /// Waits until the job in flight (if any) has run; rethrows what it threw.
  void wait();
  /// Whether a job was posted and not yet waited for.
  bool busy() const { return posted_; }

 private:
  void run();

  std::mutex m_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool has_job_ = false, stop_ = false;
  std::exception_ptr error_;
  bool posted_ = false;  // the caller's side
  std::thread thread_;
};

}  // namespace cog
