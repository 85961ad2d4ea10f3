#pragma once
// A CAF 0.17 scheduler policy for nodes tuned for round trips (NetOptions::low_latency):
// work sharing, one job queue for all scheduler threads, where an enqueue wakes a waiting
// thread after it has released the queue's lock. CAF's own "sharing" policy signals while
// it holds the lock, so the thread it wakes mostly finds the lock taken and sleeps again
// at once: one more sleep and wake-up per message (docs/cluster.md, "Round trip").
#include <caf/policy/unprofiled.hpp>
#include <caf/resumable.hpp>
#include <caf/scheduler/coordinator.hpp>

#include <condition_variable>
#include <deque>
#include <mutex>

namespace cog::actors {

class WakeAfterUnlock : public caf::policy::unprofiled {
 public:
  struct coordinator_data {
    explicit coordinator_data(caf::scheduler::abstract_coordinator*) {}
    std::mutex m;
    std::condition_variable cv;
    std::deque<caf::resumable*> jobs;
  };
  struct worker_data {
    explicit worker_data(caf::scheduler::abstract_coordinator*) {}
  };

  template <class Coordinator>
  void central_enqueue(Coordinator* c, caf::resumable* job) {
    push(d(c), job);
  }
  template <class Worker>
  void external_enqueue(Worker* w, caf::resumable* job) {
    push(d(w->parent()), job);
  }
  template <class Worker>
  void internal_enqueue(Worker* w, caf::resumable* job) {
    push(d(w->parent()), job);
  }
  template <class Worker>
  void resume_job_later(Worker* w, caf::resumable* job) {
    push(d(w->parent()), job);  // to the back: the others' jobs first
  }
  template <class Worker>
  caf::resumable* dequeue(Worker* w) {
    auto& q = d(w->parent());
    std::unique_lock<std::mutex> g(q.m);
    q.cv.wait(g, [&] { return !q.jobs.empty(); });
    auto* job = q.jobs.front();
    q.jobs.pop_front();
    return job;
  }
  template <class Worker, class F>
  void foreach_resumable(Worker*, F) {}  // workers keep no jobs of their own
  template <class Coordinator, class F>
  void foreach_central_resumable(Coordinator* c, F f) {
    auto& q = d(c);
    std::lock_guard<std::mutex> g(q.m);
    while (!q.jobs.empty()) {
      auto* job = q.jobs.front();
      q.jobs.pop_front();
      f(job);
    }
  }

 private:
  static void push(coordinator_data& q, caf::resumable* job) {
    {
      std::lock_guard<std::mutex> g(q.m);
      q.jobs.push_back(job);
    }
    q.cv.notify_one();
  }
};

/// The scheduler module of that policy (actor_system_config::load).
using WakeAfterUnlockScheduler = caf::scheduler::coordinator<WakeAfterUnlock>;

}  // namespace cog::actors
