// Reading an experiment folder back: its runs (from index.json, or the
// folder itself for a single run), each run's resolved config and its trials
// (per-trial files, or episodes.csv for folders written before those
// existed). Shared by `texplore plot` and `texplore summarize`.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/sdk/spec.hpp"

namespace texplore {

struct ResultRun {
  std::string name, rel, dir;
  std::vector<std::pair<std::string, std::string>> settings;
  std::string resolved;  // config text
  Config config;
  bool have_config = false;
  std::vector<tx::Feature> features;  // from index.json's spec
  std::vector<TrialRecord> trials;
};

// Throws tx::Error naming index.json when it cannot be read; a damaged trial
// file is left out (resume runs it again).
std::vector<ResultRun> load_result_runs(const std::string& dir);

// experiment.model_accuracy's measurements of a run, by the step they were
// taken at: one variational distance per trial that reached that step.
std::map<uint64_t, std::vector<double>> accuracy_by_step(const ResultRun& run);

}  // namespace texplore
