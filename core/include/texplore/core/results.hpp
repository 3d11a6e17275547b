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

// The JSON summary of one run (all its trials).
std::string summary_json(const Config& config, const std::vector<TrialResult>& trials);

}  // namespace texplore
