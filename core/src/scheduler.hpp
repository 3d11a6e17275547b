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
#include "texplore/core/experiment.hpp"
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

struct CallBoard;

// Runs one trial of run `run` in this process. Plugin loading or running
// failures give a failed record. `board` (may be null) receives its calls.
TrialRecord execute_trial(RunRuntimes& runtimes, uint32_t run, const Config& config, uint32_t trial,
                          const std::atomic<bool>* stop, const EpisodeCallback& on_episode,
                          const std::string& worker, CallBoard* board = nullptr);

// One trial to run, and where.
struct TrialJob {
  uint32_t run = 0;
  uint32_t trial = 0;
  const Config* config = nullptr;
  // The run's resolved configuration and the name its locations carry:
  // what an isolated trial's process parses to get exactly `config`.
  const std::string* resolved = nullptr;
  const std::string* origin = nullptr;
  bool isolated = false;
};

// What every trial of a scheduler shares.
struct TrialEnvironment {
  RunRuntimes* runtimes = nullptr;  // in-process trials
  // Isolated trials: the executable that serves kTrialProcessCommand.
  std::string program;
  std::vector<std::string> plugin_paths;
  std::function<void(const std::string&)> warn;  // plugin warnings, as whole lines
  const std::atomic<bool>* stop = nullptr;       // stop after the current step
  const std::atomic<bool>* stop_now = nullptr;   // stop at once: kill trial processes
  std::string worker;
};

// The environment of the trials a scheduler of `o` runs.
TrialEnvironment trial_environment(RunRuntimes& runtimes, const ExperimentOptions& o, const std::atomic<bool>* stop,
                                   std::function<void(const std::string&)> warn, const std::string& worker);

// Runs `job` in this process (its calls on `board`, which the caller
// watches) or, isolated, in a child process that this call watches itself.
TrialRecord run_trial_job(const TrialEnvironment& env, const TrialJob& job, const EpisodeCallback& on_episode,
                          CallBoard* board);

// The parent's side of an isolated trial (trial_process.cpp). A trial whose
// process was killed to stop at once comes back interrupted.
TrialRecord run_trial_in_child(const TrialEnvironment& env, const TrialJob& job, const EpisodeCallback& on_episode);

// "1-3, 5, 8" (1-based) for trial indices.
std::string trial_ranges(const std::vector<uint32_t>& trials);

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
// `isolated`: whether each run's trials run in processes of their own.
void mpi_send_plan(const std::vector<std::string>& names, const std::vector<std::string>& resolved,
                   const std::vector<bool>& isolated);
// Handles every pending message; returns true once every other rank is done.
bool mpi_poll(const RemoteHooks& hooks, bool stopping);

}  // namespace texplore::detail
