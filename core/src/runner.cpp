#include "texplore/core/runner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "cpu_pinning.hpp"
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
                      const EpisodeCallback& on_episode, const std::atomic<bool>* stop,
                      detail::CallBoard* board) {
  TrialResult result;
  result.trial = trial;
  result.seed = trial_seed(config, trial);
  try {
    // architecture.cpus: this thread and the threads it starts (RTMBA's model
    // thread) stay on the trial's CPUs; RTMBA pins its planning workers.
    const detail::ScopedThreadPin pin(detail::trial_cpus(config.architecture.cpus, trial));
    const std::unique_ptr<Session> session = runtime.new_session();
    session->use_virtual_clock(config.architecture.deterministic);
    std::unique_ptr<detail::TrialContext> ctx;
    {
      const detail::CallScope w(board, detail::kActSlot, detail::PluginCall::create_agent);
      ctx = std::make_unique<detail::TrialContext>(*session, config, trial, on_episode, stop, board);
    }
    result.strategy_names = ctx->planning.strategy_names();
    if (config.architecture.type == ArchitectureType::rtmba) detail::run_rtmba(*ctx, result);
    else detail::run_sequential(*ctx, result);
    const detail::CallScope w(board, detail::kActSlot, detail::PluginCall::destroy_agent);
    ctx.reset();
  } catch (const std::exception& e) {
    result.failed = true;
    result.error = e.what();
  }
  return result;
}

}  // namespace texplore
