// `texplore summarize`: the numbers a results table needs from an experiment
// folder. For each run, every trial's mean return (and steps) over a range of
// episodes, then the mean and 95% confidence interval of those trial means
// (Student t), so that a row such as "mean of episodes 3-10" is one command.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texplore/core/results.hpp"

namespace texplore {

// Episodes first..last, counted from 1, inclusive; last == 0 means to the
// last episode the run has.
struct EpisodeRange {
  uint32_t first = 1, last = 0;
};
// Parses "A-B", "A-" (to the end), "A" (one episode) or "last:N" (the last N
// episodes). Throws tx::Error (invalid argument) naming the text otherwise.
EpisodeRange parse_episode_range(const std::string& text);

struct RunSummary {
  std::string name;
  uint32_t first = 0, last = 0;  // the episodes used, from 1
  size_t trials = 0;             // trials that have every episode of the range
  size_t skipped = 0;            // trials with fewer episodes (left out)
  MeanCI episode_return, steps;  // across trials, of each trial's mean over the range
  std::vector<double> trial_returns;  // each trial's mean return over the range
  // Set by compare_against for every run but the reference: the difference
  // of the mean returns (this run's minus the reference's) and Welch's
  // two-sided p over the trials' mean returns (NaN when undefined).
  bool compared = false;
  double difference = 0, p_value = 0;
};

// Throws tx::Error naming the folder when it holds no results, or when no
// run has an episode in the range.
std::vector<RunSummary> summarize_experiment(const std::string& dir, const std::string& range_text);

// The runs of several folders in one list: with more than one folder each
// run is named FOLDER/RUN (a folder of one run is already named after it).
std::vector<RunSummary> summarize_experiments(const std::vector<std::string>& dirs, const std::string& range_text);

// Welch's t-test of every run against the run named `reference` (the same
// episodes). Throws tx::Error naming the folder and the runs it has when no
// run of `runs` has that name.
void compare_against(std::vector<RunSummary>& runs, const std::string& reference, const std::string& dir);

// A Markdown table, one row per run; with two more columns, the difference
// to the reference and its p, after compare_against.
std::string summary_table(const std::vector<RunSummary>& runs);

// The strategy weights an explorer with the strategies extension (LEO,
// Sec. 6.3) learnt, after one episode, with Eq. 23's chance of each strategy
// being drawn: the numbers a sentence such as "the task strategy falls to
// 0.38, so Eq. 23 draws it with a chance of 1e-27" needs, in one command.
struct StrategyRow {
  std::string strategy;
  MeanCI weight;  // across trials
  // Eq. 23's P(e) per trial: the mean and the range across trials; NaN when
  // beta is unknown.
  double chance = 0, chance_min = 0, chance_max = 0;
  bool group = false;  // a sum over several strategies (no weight)
};
struct StrategySummary {
  std::string name;     // the run
  uint32_t episode = 0;  // the weights after this episode, from 1
  size_t trials = 0;     // trials with weights after that episode
  size_t skipped = 0;    // trials without (shorter, or failed before it)
  double beta = 0;       // Eq. 23's beta; NaN: unknown (no chance column)
  std::vector<StrategyRow> rows;
};

// The runs of `dirs` whose trials recorded strategy weights; the episode is
// the last of `range_text` (as summarize_experiment resolves it per run).
// beta: Eq. 23's beta for every run; NaN takes it from each run's resolved
// config when its explorer is `leo` (agent.explorer.params.beta), else
// leaves the chance out. group_prefixes (may be empty): one more row per run,
// the chance of a strategy whose name starts with one of them. Throws
// tx::Error naming the folders when no run has strategy weights, or a run's
// trials name different strategies.
std::vector<StrategySummary> summarize_strategies(const std::vector<std::string>& dirs,
                                                  const std::string& range_text, double beta,
                                                  const std::vector<std::string>& group_prefixes = {});

// A Markdown table, one row per run and strategy, then a row for all the
// max:/min: feature strategies together (when a run has them) and one for
// the group.
std::string strategies_table(const std::vector<StrategySummary>& runs);

// experiment.model_accuracy's measurements of every run of the folder: one
// row per run and step, the mean over trials with its 95% CI; "" when no run
// has any.
std::string model_accuracy_table(const std::string& dir);

}  // namespace texplore
