// Internal: lets RTMBA's act thread call something that must not run beside
// planning (the explorer's [single] episode_end, which planners' calls to its
// [const] planning_bonus would race with) without stopping the planning
// slices for longer than the call itself plus the slices already running.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace texplore::detail {

class PlanningGate {
 public:
  // A slice asks before it plans; false means a call is waiting for the
  // slices in flight or running, and this slice must not plan now.
  bool enter() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return false;
    ++in_flight_;
    return true;
  }
  // Every enter() that returned true is followed by exactly one leave().
  void leave() {
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --in_flight_ == 0 && closed_;
    }
    if (last) drained_.notify_one();
  }

  // Closes the gate, waits until no slice is in flight, runs `f`, reopens.
  // Slices in flight end at their deadline or, with a planner honouring the
  // stop condition, at their next rollout, so the wait is bounded by one
  // planning slice; slices never wait here, so this cannot deadlock with them.
  // One thread (the act thread) calls it, never from inside a slice.
  template <class F>
  void exclusive(F&& f) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      closed_ = true;
      closing_.store(true, std::memory_order_relaxed);
      drained_.wait(lock, [&] { return in_flight_ == 0; });
    }
    struct Reopen {
      PlanningGate& gate;
      ~Reopen() {
        std::lock_guard<std::mutex> lock(gate.mutex_);
        gate.closed_ = false;
        gate.closing_.store(false, std::memory_order_relaxed);
      }
    } reopen{*this};
    f();
  }

  // True while a call waits for (or runs without) the slices: a slice passes
  // it to the planner as a stop condition, so the wait lasts about one
  // rollout rather than a whole slice.
  bool closing() const { return closing_.load(std::memory_order_relaxed); }

 private:
  std::mutex mutex_;
  std::condition_variable drained_;
  int in_flight_ = 0;
  bool closed_ = false;
  std::atomic<bool> closing_{false};
};

}  // namespace texplore::detail
