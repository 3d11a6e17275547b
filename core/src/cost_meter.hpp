// What a trial's episodes cost, for the per-episode records: the CPU time of
// the threads that ran them, the process's peak memory, and how long an
// experience waited until a model trained on it was in use.
#pragma once

#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <cstdint>

namespace texplore::detail {

inline uint64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
}

// The process's peak resident set so far (Linux reports KiB), in MiB. Trials
// run --jobs at a time in one process share it; an isolated trial has its own.
inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

inline void store_max(std::atomic<uint64_t>& a, uint64_t v) {
  uint64_t cur = a.load(std::memory_order_relaxed);
  while (v > cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

}  // namespace texplore::detail
