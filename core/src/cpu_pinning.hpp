// Internal: architecture.cpus, confining a trial's threads to a few CPUs so
// that one machine can run the book's one-core versus multi-core comparison
// (Fig. 5.21) and so that trials run side by side do not trade cores.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace texplore::detail {

// The CPUs this process may run on (its affinity mask), in ascending order.
std::vector<int> allowed_cpus();

// The `cpus` CPUs trial `trial` uses: consecutive entries of allowed_cpus(),
// starting at (trial * cpus) mod their count, so trials run --jobs N at a
// time with N * cpus <= the allowed count get disjoint sets. Empty for 0.
// Throws when more CPUs are asked for than the process may use.
std::vector<int> trial_cpus(uint32_t cpus, uint32_t trial);

// Confines the calling thread to `cpus` while it lives and gives it its
// previous mask back at the end (trial threads are reused). No-op for none.
class ScopedThreadPin {
 public:
  explicit ScopedThreadPin(const std::vector<int>& cpus);
  ~ScopedThreadPin();
  ScopedThreadPin(const ScopedThreadPin&) = delete;
  ScopedThreadPin& operator=(const ScopedThreadPin&) = delete;

 private:
  bool pinned_ = false;
  std::vector<unsigned char> previous_;  // a cpu_set_t's bytes
};

}  // namespace texplore::detail
