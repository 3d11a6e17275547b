#include "texplore/core/runner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "trial_context.hpp"

namespace texplore {

LatencySummary summarize_latencies(std::vector<double>& v) {
  LatencySummary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) ;
    return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
  };
  s.median_us = at(0.5);
  s.p99_us = at(0.99);
  s.max_us = v.back();
  return s;
}

TrialResult run_trial(Runtime& runtime, const Config& config, uint32_t trial,
                      const EpisodeCallback& on_episode, const std::atomic<bool>* stop) {
  TrialResult result;
  result.trial = trial;
  result.seed = trial_seed(config, trial);
  try {
    const std::unique_ptr<Session> session = runtime.new_session();
    session->use_virtual_clock(config.architecture.deterministic);
    detail::TrialContext ctx(*session, config, trial, on_episode, stop);
    if (config.architecture.type == ArchitectureType::rtmba) detail::run_rtmba(ctx, result);
    else detail::run_sequential(ctx, result);
  } catch (const std::exception& e) {
    result.failed = true;
    result.error = e.what();
  }
  return result;
}

}  // namespace texplore
