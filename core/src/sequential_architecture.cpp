// The sequential model-based architecture of the book's Algorithm 3.1:
// act, update the model with the experience, plan on the updated model.
// In deterministic mode the planning budget is a fixed number of rollouts
// and the host clock is virtual, so a run repeats bit for bit for its seed.
#include <algorithm>
#include <chrono>

#include "cost_meter.hpp"
#include "trial_context.hpp"

namespace texplore::detail {

void run_sequential(TrialContext& ctx, TrialResult& result) {
  const auto& arch = ctx.config.architecture;
  const uint32_t n = ctx.agent.spec.num_features();
  tx::ModelRef model(ctx.agent.model);
  const tx_object* model_obj = ctx.agent.model.c();
  const uint64_t step_ns = static_cast<uint64_t>(1e9 / ctx.action_rate_hz);

  const uint64_t planning_ns = static_cast<uint64_t>(arch.planning_time * 1e9);
  auto plan_from = [&](const std::vector<double>& s, const std::vector<uint32_t>& h) -> uint64_t {
    uint64_t max_rollouts = 0, deadline = 0;
    const uint64_t now = ctx.session.now_ns();
    if (arch.deterministic) max_rollouts = arch.rollouts_per_objective(ctx.planning.objectives());
    else deadline = now + planning_ns;
    return ctx.planning.plan(model_obj, s, h, max_rollouts, deadline, now, ctx.rng, kActSlot,
                             arch.deterministic ? 0 : planning_ns);
  };

  uint64_t updates = 0;
  const auto seeds = ctx.seed_experiences();
  if (!seeds.empty()) {
    ctx.update_model(model, seeds, kActSlot);  // Sec. 4.2: seed transitions initialise the model
    ctx.planning.learn_seeds(seeds);
    ctx.model_changed(kActSlot);
    ++updates;
  }

  std::vector<double> s(n), s_next(n);
  std::vector<uint32_t> h;
  std::vector<double> latencies;
  VisitCounter visits(ctx.config.experiment.record_visits);
  for (uint32_t ep = 0; ep < ctx.config.experiment.episodes; ++ep) {
    if (ctx.stopped()) break;
    EpisodeRecord rec;
    rec.trial = ctx.trial;
    rec.episode = ep;
    const auto t0 = std::chrono::steady_clock::now();
    const uint64_t cpu0 = thread_cpu_ns();
    ctx.reset_env(ep, s.data());
    visits.add(s);
    h.clear();
    latencies.clear();
    rec.model_updates = updates;
    updates = 0;
    if (ep == 0) ctx.step_taken(model, rec, false);  // the model before any step
    rec.rollouts += plan_from(s, h);
    // An episode ends by a terminal state, a truncation or max_steps; one
    // the stop flag ends is cut short and not an episode of the trial.
    bool cut = false;
    for (uint32_t step = 0; step < ctx.max_steps; ++step) {
      if (ctx.stopped()) {
        cut = true;
        break;
      }
      ctx.at(ep, step);
      const auto a0 = std::chrono::steady_clock::now();
      const uint32_t a = ctx.choose(s, h);  // Alg. 3.1 line 6
      latencies.push_back(seconds_since(a0) * 1e6);
      const tx::StepResult r = ctx.step_env(a, s_next.data(), ep, step);  // line 7
      rec.episode_return += r.reward;
      ++rec.steps;
      tx::Experience e{s, h, a, s_next, r.reward, r.terminated};
      ctx.action_taken(rec, a, s);
      ctx.planning.observe(e, model_obj);
      const auto u0 = std::chrono::steady_clock::now();
      ctx.update_model(model, {e}, kActSlot);  // line 8
      ctx.model_changed(kActSlot);
      rec.model_lag_max_ms = std::max(rec.model_lag_max_ms, seconds_since(u0) * 1e3);
      ++rec.model_updates;
      ctx.step_taken(model, rec);
      ctx.push_history(h, a);
      s.swap(s_next);  // line 10
      visits.add(s);
      if (arch.deterministic) ctx.session.advance_virtual_clock(step_ns);
      if (r.terminated || r.truncated) {
        rec.terminated = r.terminated;
        break;
      }
      rec.rollouts += plan_from(s, h);  // line 9
    }
    if (cut) break;
    ctx.episode_end(rec);
    const LatencySummary lat = summarize_latencies(latencies);
    rec.latency_median_us = lat.median_us;
    rec.latency_p99_us = lat.p99_us;
    rec.latency_max_us = lat.max_us;
    rec.wall_time_s = seconds_since(t0);
    rec.cpu_time_s = static_cast<double>(thread_cpu_ns() - cpu0) * 1e-9;
    rec.peak_rss_mb = peak_rss_mb();
    visits.move_into(rec);
    result.episodes.push_back(rec);
    if (ctx.on_episode) ctx.on_episode(rec);
  }
  result.interrupted = result.episodes.size() < ctx.config.experiment.episodes;
}

}  // namespace texplore::detail
