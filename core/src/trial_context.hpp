// Internal: what both architectures share while running one trial.
#pragma once

#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "call_board.hpp"
#include "exploration_planning.hpp"
#include "model_accuracy.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/rng.hpp"

namespace texplore::detail {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Counts the states of one episode when the experiment records visits.
class VisitCounter {
 public:
  explicit VisitCounter(bool on) : on_(on) {}
  void add(const std::vector<double>& s) {
    if (!on_) return;
    std::vector<int64_t> key(s.size());
    for (size_t i = 0; i < s.size(); ++i) key[i] = std::llround(s[i]);
    ++counts_[key];
  }
  void move_into(EpisodeRecord& r) {
    for (auto& [state, count] : counts_) r.visits.push_back({state, count});
    counts_.clear();
  }

 private:
  bool on_;
  std::map<std::vector<int64_t>, uint64_t> counts_;
};

struct TrialContext {
  Session& session;  // the trial's own host services and clock
  const Config& config;
  uint32_t trial;
  uint64_t seed;
  Agent agent;
  tx::EnvRef env;
  // The planners and the explorer, as the explorer's extensions ask.
  ExplorationPlanning planning;
  tx::Rng rng;  // the agent's own stream: action choice and planning
  uint32_t max_steps;
  double action_rate_hz;
  const EpisodeCallback& on_episode;
  const std::atomic<bool>* stop;
  CallBoard* board;  // the watchdog's view of the plugin calls (may be null)
  ModelAccuracy accuracy;  // experiment.model_accuracy (off unless set)
  uint64_t trial_steps = 0;
  std::vector<bool> recorded_actions;  // experiment.record_actions, by index (compose() checked the names)

  TrialContext(Session& s, const Config& cfg, uint32_t t, const EpisodeCallback& cb,
               const std::atomic<bool>* stop_flag, CallBoard* call_board)
      : session(s), config(cfg), trial(t), seed(trial_seed(cfg, t)), agent(compose(s, cfg, seed)),
        env(agent.env), planning(agent, call_board), rng(seed, 5),
        on_episode(cb), stop(stop_flag), board(call_board),
        accuracy(cfg, t, tx::EnvRef(agent.env), tx::ModelRef(agent.model), agent.spec.num_features()) {
    max_steps = cfg.experiment.max_steps ? cfg.experiment.max_steps
                                         : (agent.spec.max_steps ? agent.spec.max_steps : 1000);
    action_rate_hz = cfg.architecture.action_rate_hz > 0 ? cfg.architecture.action_rate_hz
                     : agent.spec.action_rate_hz > 0     ? agent.spec.action_rate_hz
                                                         : 10.0;
    if (!cfg.experiment.record_actions.empty()) {
      recorded_actions.assign(agent.spec.num_actions(), false);
      for (const auto& name : cfg.experiment.record_actions)
        for (uint32_t a = 0; a < agent.spec.num_actions(); ++a)
          if (agent.spec.actions[a] == name) recorded_actions[a] = true;
    }
  }

  bool stopped() const { return stop && stop->load(std::memory_order_relaxed); }
  // experiment.model_accuracy: counts a step of the trial (none for the
  // measurement before the first) and scores `model` when one is due.
  void step_taken(const tx::ModelRef& model, EpisodeRecord& rec, bool count = true) {
    if (count) ++trial_steps;
    if (accuracy.due(trial_steps)) rec.model_accuracy.push_back({trial_steps, accuracy.measure(model)});
  }
  // experiment.record_actions: action `a` taken from `s` as the next step
  // of the trial (call before step_taken counts it).
  void action_taken(EpisodeRecord& rec, uint32_t a, const std::vector<double>& s) const {
    if (a < recorded_actions.size() && recorded_actions[a]) rec.action_uses.push_back({trial_steps + 1, a, s});
  }
  uint64_t episode_seed(uint32_t episode) const { return texplore::episode_seed(seed, episode); }

  // Marks a plugin call on the board for the watchdog, from the thread of `slot`.
  CallScope watch(uint32_t slot, PluginCall call, uint64_t budget_ns = 0) const {
    return CallScope(board, slot, call, budget_ns);
  }
  // Where the act thread is: `step` is 0-based, kAtReset for the reset.
  void at(uint32_t episode, uint32_t step) const { mark_position(board, episode, step); }
  static constexpr uint32_t kAtReset = CallBoard::kNowhere;

  std::vector<tx::Experience> seed_experiences() const {
    if (!config.experiment.seed_experiences) return {};
    std::vector<tx::Experience> seeds;
    {
      const CallScope w = watch(kActSlot, PluginCall::env_seed_experiences);
      seeds = env.seed_experiences(agent.spec.num_features());
    }
    for (size_t i = 0; i < seeds.size(); ++i) {
      const std::string bad = tx::non_finite_part(seeds[i], agent.spec);
      if (!bad.empty()) throw env_fault("returned a non-finite seed experience " + std::to_string(i) + ": " + bad);
      // An env gives its seeds the history its dynamics need (e.g. a delayed
      // env's last actions); an agent that keeps fewer (agent.history)
      // learns from the most recent of them, as from its own experience.
      if (seeds[i].history.size() > config.history) seeds[i].history.resize(config.history);
    }
    return seeds;
  }

  // The env's observations and rewards must be finite: a NaN would
  // otherwise reach the model and the planner's values without a word.
  // `episode` and `step` are the runners' 0-based counters.
  void check_reset(const double* obs, uint32_t episode) const { check_observation(obs, episode, kReset); }
  void check_step(const tx::StepResult& r, const double* obs, uint32_t episode, uint32_t step) const {
    if (!std::isfinite(r.reward))
      throw env_fault("returned a non-finite reward (" + std::to_string(r.reward) + ") " + when(episode, step));
    check_observation(obs, episode, step);
  }

  // The env's reset and step, watched and checked.
  void reset_env(uint32_t episode, double* obs) const {
    at(episode, kAtReset);
    {
      const CallScope w = watch(kActSlot, PluginCall::env_reset);
      env.reset(episode_seed(episode), obs);
    }
    check_reset(obs, episode);
  }
  tx::StepResult step_env(uint32_t a, double* obs, uint32_t episode, uint32_t step) const {
    tx::StepResult r;
    {
      const CallScope w = watch(kActSlot, PluginCall::env_step);
      r = env.step(a, obs);
    }
    check_step(r, obs, episode, step);
    return r;
  }

  // UCT-RESET, from the thread of `slot`.
  void model_changed(uint32_t slot) const { planning.model_changed(slot); }
  void update_model(tx::ModelRef model, const std::vector<tx::Experience>& batch, uint32_t slot) const {
    const CallScope w = watch(slot, PluginCall::model_update);
    model.update(batch);
  }
  // The explorer's episode_end, then the weights it learnt (LEO) into `rec`.
  void episode_end(EpisodeRecord& rec) const {
    planning.episode_end(rec.episode_return);
    rec.strategy_weights = planning.strategy_weights();
  }

  // Explorer's choice from the planner's values, range-checked: a bad index is
  // the explorer's bug and must not reach the environment.
  uint32_t choose(const std::vector<double>& s, const std::vector<uint32_t>& h) {
    const uint32_t a = planning.choose(s, h, rng);
    if (a >= agent.spec.num_actions())
      throw tx::Error(TX_ERR_INVALID_ARGUMENT,
                      config.explorer.location + ": " + config.explorer.path + ": explorer '" +
                          config.explorer.name + "' returned action " + std::to_string(a) + ", but env '" +
                          agent.spec.name + "' has " + std::to_string(agent.spec.num_actions()) +
                          " actions (0.." + std::to_string(agent.spec.num_actions() - 1) + ")");
    return a;
  }

  tx::Error env_fault(const std::string& what) const {
    return tx::Error(TX_ERR_INVALID_ARGUMENT,
                     config.env.location + ": " + config.env.path + ": env plugin '" + config.env.name + "' " + what);
  }

  void push_history(std::vector<uint32_t>& h, uint32_t a) const {
    if (config.history == 0) return;
    h.insert(h.begin(), a);
    if (h.size() > config.history) h.pop_back();
  }

 private:
  static constexpr uint32_t kReset = UINT32_MAX;
  static std::string when(uint32_t episode, uint32_t step) {
    if (step == kReset) return "at the reset of episode " + std::to_string(episode + 1);
    return "at episode " + std::to_string(episode + 1) + ", step " + std::to_string(step + 1);
  }
  void check_observation(const double* obs, uint32_t episode, uint32_t step) const {
    for (uint32_t i = 0; i < agent.spec.num_features(); ++i)
      if (!std::isfinite(obs[i]))
        throw env_fault("returned a non-finite observation " + when(episode, step) + ": feature " +
                        std::to_string(i) + " '" + agent.spec.features[i].name + "' = " + std::to_string(obs[i]));
  }
};

// Runs `episodes` with the sequential architecture (Alg. 3.1).
void run_sequential(TrialContext& ctx, TrialResult& result);
// Runs them with RTMBA (Alg. A.1).
void run_rtmba(TrialContext& ctx, TrialResult& result);

}  // namespace texplore::detail
