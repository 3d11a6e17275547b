// Internal: what the local scheduler (experiment.cpp) and the MPI one
// (mpi.cpp) share: a task, running one trial, and rank 0's MPI hooks.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"

namespace texplore::detail {

struct Task {
  uint32_t run = 0;
  uint32_t trial = 0;
};

// The loaders of an experiment: one Runtime per run, created on its first
// trial and shared by all its trials, each of which runs in a session of
// its own (its own clock: concurrent deterministic trials repeat exactly as
// sequential ones). Per run rather than per process, so runs of a sweep may
// load different builds of one plugin (`file:`). [any]
class RunRuntimes {
 public:
  // `warn` receives the plugins' warnings, prefixed with the trial.
  RunRuntimes(std::vector<std::string> plugin_paths, std::function<void(const std::string&)> warn);
  ~RunRuntimes();
  // The loaded Runtime of run `run`; throws as load_config_plugins does
  // (and tries again on the next call).
  Runtime& get(uint32_t run, const Config& config);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs one trial of run `run`. Plugin loading or running failures give a
// failed record.
TrialRecord execute_trial(RunRuntimes& runtimes, uint32_t run, const Config& config, uint32_t trial,
                          const std::atomic<bool>* stop, const EpisodeCallback& on_episode,
                          const std::string& worker);

// Whether a result is a trial cut short by a stop (not saved, run again on resume).
bool interrupted(const Config& config, const TrialResult& result, const std::atomic<bool>* stop);

// Rank 0's side of the MPI protocol.
struct RemoteHooks {
  std::function<bool(Task&)> take;                                      // next task; false: none
  std::function<void(const Task&, const std::string& trial_text)> result;  // a finished trial
  std::function<void(const Task&, bool interrupted)> lost;                 // a trial that did not finish
  std::function<void(const Task&)> started;
  std::function<void(uint32_t run, const EpisodeRecord&)> episode;
};
void mpi_send_plan(const std::vector<std::string>& names, const std::vector<std::string>& resolved);
// Handles every pending message; returns true once every other rank is done.
bool mpi_poll(const RemoteHooks& hooks, bool stopping);

}  // namespace texplore::detail
