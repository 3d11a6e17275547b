// Internal: what the local scheduler (experiment.cpp) and the MPI one
// (mpi.cpp) share: a task, running one trial, and rank 0's MPI hooks.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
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

// Runs one trial of `config` on a Runtime of its own (the virtual clock of
// deterministic mode is per Runtime, so concurrent trials repeat exactly as
// sequential ones). Plugin loading or running failures give a failed record.
TrialRecord execute_trial(const Config& config, uint32_t trial, const std::vector<std::string>& plugin_paths,
                          const std::atomic<bool>* stop, const EpisodeCallback& on_episode,
                          const std::string& worker, const std::function<void(const std::string&)>& warn);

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
