// Runs an agent composed from a Config: the sequential architecture (book
// Algorithm 3.1) and RTMBA (Algorithm A.1) on TBB, per trial, recording the
// per-episode figures the outputs report.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/spec.hpp"

namespace texplore {

// One state an episode was in, each feature rounded to an integer, and how
// often (for state-visit heat maps of grid domains).
struct StateVisit {
  std::vector<int64_t> state;
  uint64_t count = 0;
};

// experiment.model_accuracy: the learned model's mean variational distance
// from the env's true next-state distributions after `step` steps of the
// trial (counted over all its episodes).
struct AccuracyPoint {
  uint64_t step = 0;
  double distance = 0;
};

// With experiment.record_actions: one use of a recorded action, the
// trial's `step`-th (1-based, counted over all its episodes), and the state
// it was taken in.
struct ActionUse {
  uint64_t step = 0;
  uint32_t action = 0;
  std::vector<double> state;
};

struct EpisodeRecord {
  uint32_t trial = 0;
  uint32_t episode = 0;
  double episode_return = 0;
  uint32_t steps = 0;
  bool terminated = false;
  double wall_time_s = 0;
  double latency_median_us = 0, latency_p99_us = 0, latency_max_us = 0;
  uint64_t rollouts = 0;
  uint64_t model_updates = 0;
  uint64_t deadline_misses = 0;
  // CPU time of the threads that ran the episode (acting, model learning,
  // planning), the process's peak resident memory at its end (shared by
  // trials that run in one process), and the longest an experience waited
  // until a model trained on it was in use, among the model updates that
  // finished during the episode (sequential: the update's own duration).
  double cpu_time_s = 0;
  double peak_rss_mb = 0;
  double model_lag_max_ms = 0;
  // With experiment.record_visits: every state of the episode (the start
  // state and each next state), sorted by state. Empty otherwise.
  std::vector<StateVisit> visits;
  // With experiment.model_accuracy: the measurements taken during the episode.
  std::vector<AccuracyPoint> model_accuracy;
  // With experiment.record_actions: every use of those actions, in order.
  std::vector<ActionUse> action_uses;
  // For an explorer that learns weights over strategies (LEO, book Alg. 6.3;
  // TX_EXPLORER_EXT_STRATEGIES): each strategy's weight after the episode's
  // episode_end, in TrialResult::strategy_names' order. Empty otherwise.
  std::vector<double> strategy_weights;
};

struct TrialResult {
  uint32_t trial = 0;
  uint64_t seed = 0;
  bool failed = false;
  std::string error;
  // Ended by the stop flag before its last episode was complete (an episode
  // cut short is not in `episodes`): never saved, run again on resume.
  bool interrupted = false;
  std::vector<EpisodeRecord> episodes;
  // The explorer's strategies (TX_EXPLORER_EXT_STRATEGIES), whose weights
  // each episode records; empty for an explorer without them.
  std::vector<std::string> strategy_names;
};

// Everything one trial creates, through the real ABI.
struct Agent {
  tx::Object env, model, planner, explorer;
  // An explorer with several objectives (TX_EXPLORER_EXT_OBJECTIVES) has
  // each planned by a planner of its own: `planner` plans objective 0,
  // these objectives 1, 2, ... (the same plugin and parameters).
  std::vector<tx::Object> objective_planners;
  tx::EnvSpec spec;
  tx::EnvSpecMirror spec_c;
  // What the planners were created for: the env's spec, or for an explorer
  // asking for the optimistic model view, members x actions.
  tx::EnvSpecMirror planning_spec_c;
};

// Creates env, model, explorer and planner(s) for one trial (in `session`,
// or in the runtime's default session), and checks that the explorer gets
// what it needs: the model statistics and members it reads, a planner that
// applies its planning reward. Throws tx::Error with the file/line of the
// offending part of the configuration.
Agent compose(Session& session, const Config& config, uint64_t trial_seed);
Agent compose(Runtime& runtime, const Config& config, uint64_t trial_seed);

// Loads the plugin folders and files the configuration names.
void load_config_plugins(Runtime& runtime, const Config& config);

// The seed of trial `trial` of an experiment.
uint64_t trial_seed(const Config& config, uint32_t trial);
// The seed the environment of a trial with seed `trial_seed` is reset with
// at the start of episode `episode` (from 0).
uint64_t episode_seed(uint64_t trial_seed, uint32_t episode);

// Creates only the environment of a trial, as compose() does (the same
// seed), e.g. to serve it to a remote agent that composes the rest.
tx::Object compose_env(Session& session, const Config& config, uint64_t trial_seed);

using EpisodeCallback = std::function<void(const EpisodeRecord&)>;

namespace detail {
struct CallBoard;
}

// Runs one trial in a session of its own (its own clock), so trials may run
// concurrently on one Runtime. Plugin failures during the run are caught and
// reported in TrialResult::failed/error (the episodes finished so far are
// kept). `stop` (may be null) ends the trial early between steps, and marks
// it interrupted. `board` (internal, may be null) receives every plugin call
// the trial makes, for the per-call watchdog.
TrialResult run_trial(Runtime& runtime, const Config& config, uint32_t trial,
                      const EpisodeCallback& on_episode, const std::atomic<bool>* stop,
                      detail::CallBoard* board = nullptr);

// Latency summary helpers.
struct LatencySummary {
  double median_us = 0, p99_us = 0, max_us = 0;
};
LatencySummary summarize_latencies(std::vector<double>& latencies_us);

}  // namespace texplore
