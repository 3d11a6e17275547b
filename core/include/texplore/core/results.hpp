// Writing results: the per-episode CSV, the per-run JSON summary (mean and
// 95% confidence interval of the return per episode across trials) and the
// resolved configuration. Files are written to a temporary name and renamed,
// so a crash never leaves a half-written result behind.
#pragma once

#include <string>
#include <vector>

#include "texplore/core/runner.hpp"

namespace texplore {

struct MeanCI {
  double mean = 0;
  double half_width = 0;  // 95% CI: mean +- half_width (Student t)
  size_t n = 0;
};
MeanCI mean_ci(const std::vector<double>& values);

// Writes `content` to `path` atomically (temp file + rename). Throws
// tx::Error naming the path and the OS error on failure.
void write_file_atomic(const std::string& path, const std::string& content);

std::string episodes_csv_header();
std::string episode_csv_row(const EpisodeRecord& r);

// The JSON summary of one run (all its trials): mean and 95% CI of the
// return per episode and of the cumulative return, first/last 10 episodes,
// and, when experiment.threshold is set, the time (episodes, steps, seconds)
// each trial took until its plot.window-episode mean return reached it.
// Failed and interrupted trials are listed and counted ("excluded_trials")
// but left out of every mean: their episodes stop part way.
std::string summary_json(const Config& config, const std::vector<TrialResult>& trials);

// The mean return of each trial's first and last 10 episodes (all of them
// when it has fewer), then their mean and 95% CI across the trials that
// neither failed nor were interrupted.
struct FirstLast {
  MeanCI first10, last10;
};
FirstLast first_last_10(const std::vector<TrialResult>& trials);

// CPU seconds per trial (the sum of its episodes' cpu_time_s), mean and 95%
// CI over the trials that neither failed nor were interrupted; trials saved
// before the column existed (all 0) are left out.
MeanCI cpu_time_per_trial(const std::vector<TrialResult>& trials);

// JSON text helpers shared by the writers.
std::string json_string(const std::string& s);
std::string json_number(double v);  // null when not finite

// ---- per-trial files ------------------------------------------------------
// Every finished trial is saved on its own, atomically, as
// <run>/trials/trial-NNNN.csv; a trial whose file exists is done (resume).

// The states one episode visited, when experiment.record_visits is on.
struct StateCount {
  std::vector<int64_t> state;
  uint64_t count = 0;
};

struct TrialRecord {
  TrialResult result;
  std::string worker;                          // "rank 1 of 2 on host" / "local"
  std::vector<std::vector<StateCount>> visits;  // per episode; empty: not recorded
};

// experiment.model_accuracy's table: trial, episode, step, variational_distance.
std::string model_accuracy_csv(const std::vector<TrialResult>& trials);
// The strategy weights an explorer such as LEO learnt (the book's Fig. 6.13):
// trial, episode, strategy (its name), weight after that episode; a header
// only when no trial has strategies.
std::string strategies_csv(const std::vector<TrialResult>& trials);
// experiment.record_actions' table: trial, episode, step, action (its name),
// then the state it was taken in, one column per feature (named when the
// names are given).
std::string action_uses_csv(const std::vector<TrialResult>& trials, const std::vector<std::string>& features,
                            const std::vector<std::string>& actions);
std::string trial_file_name(uint32_t trial);  // "trial-0003.csv"
// The file text. Numbers keep every digit, so parsing it back gives the
// same values. Visits come from `visits` if given, else from the episodes.
std::string trial_file_text(const TrialRecord& record);
TrialRecord trial_record(const TrialResult& result, const std::string& worker);
// Throws tx::Error "origin:line: cause" on a malformed or truncated file.
TrialRecord parse_trial_file(const std::string& text, const std::string& origin);

// Parses an episodes.csv (the header names the columns; unknown ones are
// ignored), for folders written before trial files existed.
std::vector<TrialResult> parse_episodes_csv(const std::string& text, const std::string& origin);

}  // namespace texplore
