#include "cpu_pinning.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>
#include <stdexcept>

namespace texplore::detail {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> out;
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return out;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) out.push_back(c);
  return out;
}

std::vector<int> trial_cpus(uint32_t cpus, uint32_t trial) {
  if (cpus == 0) return {};
  const std::vector<int> all = allowed_cpus();
  if (all.empty()) throw std::runtime_error("architecture.cpus: cannot read this process's CPU affinity");
  if (cpus > all.size())
    throw std::runtime_error("architecture.cpus: " + std::to_string(cpus) + " CPUs asked for, this process may use " +
                             std::to_string(all.size()));
  std::vector<int> out;
  const size_t first = (static_cast<size_t>(trial) * cpus) % all.size();
  for (uint32_t i = 0; i < cpus; ++i) out.push_back(all[(first + i) % all.size()]);
  return out;
}

ScopedThreadPin::ScopedThreadPin(const std::vector<int>& cpus) {
  if (cpus.empty()) return;
  cpu_set_t old_set, set;
  CPU_ZERO(&old_set);
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  if (pthread_getaffinity_np(pthread_self(), sizeof(old_set), &old_set) != 0)
    throw std::runtime_error("architecture.cpus: cannot read the thread's CPU affinity");
  if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0)
    throw std::runtime_error("architecture.cpus: cannot confine the trial to its CPUs");
  previous_.resize(sizeof(old_set));
  std::memcpy(previous_.data(), &old_set, sizeof(old_set));
  pinned_ = true;
}

ScopedThreadPin::~ScopedThreadPin() {
  if (!pinned_) return;
  cpu_set_t old_set;
  std::memcpy(&old_set, previous_.data(), sizeof(old_set));
  pthread_setaffinity_np(pthread_self(), sizeof(old_set), &old_set);
}

}  // namespace texplore::detail
