// TEXPLORE with explicit exploration, TEXPLORE-EE (book Sec. 6.1, Alg. 6.1):
// two value functions planned on the same model, one on the task reward
// (exploit) and one on an intrinsic reward for the least-visited
// state-actions (explore); the agent explores while the exploit policy's
// value at the current state is below V_min.
#include <algorithm>
#include <atomic>
#include <cstdint>

#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kExploit = 0, kExplore = 1;

class TexploreEe final : public tx::Explorer {
 public:
  explicit TexploreEe(const tx::Context& ctx)
      : v_min_(ctx.params().get_real("v_min")), explore_reward_(ctx.params().get_real("explore_reward")) {}
  TexploreEe(const TexploreEe& o)
      : tx::Explorer(o), v_min_(o.v_min_), explore_reward_(o.explore_reward_), level_(o.level_.load()) {}

  static tx::Info info() {
    return {"texplore_ee", "1.0.0",
            "TEXPLORE-EE, explicit exploration (book Sec. 6.1, Alg. 6.1; called RL-DT earlier). The "
            "explorer has two objectives (org.texplore.explorer.objectives), each planned by a planner "
            "of its own on the same model: exploit (objective 0) on the task reward, explore "
            "(objective 1) on the reward explore_reward for every simulated state-action whose "
            "visits (the model's statistic: training examples with that exact input) are at most the "
            "current visit level L, ignoring the task reward. At each step, if the exploit values' "
            "maximum at the current state, V_exploit(s), is below v_min the agent explores: it takes "
            "argmax_a Q_explore(s, a); otherwise it exploits, argmax_a Q_exploit(s, a) (random ties "
            "both). V_exploit(s) = v_min exploits. L starts at 0, so unvisited state-actions are "
            "explored first; when exploring and every Q_explore(s, a) is 0 or less (no rollout found "
            "a state-action at level L or below), L rises by one, so that once-visited ones follow, "
            "and so on in visit order [CHOICE: the book's global minimum visit count is not "
            "computable without enumerating the state space; in real-time RTMBA a state planned too "
            "little can raise L early]. The book uses a single tree per feature (texplore_model with "
            "learner c45_tree, experiments/presets/texplore_ee.yaml); any model reporting visits "
            "works. Without the objectives extension a host plans only the exploit objective, and "
            "choose() is greedy on its values. v_min has no default: Taxi -10 (Sec. 6.1.2), Penalty "
            "Kick 8 (Sec. 6.1.2), Stock Trading 0 (Sec. 6.4).",
            {tx::param::real("v_min", nullptr,
                             "V_min of Alg. 6.1, in the task's return units: explore while the exploit "
                             "policy's value at the current state is below it. Required; the book: -10 "
                             "(Taxi), 8 (Penalty Kick), 0 (Stock Trading).")
                 .range(-1e12, 1e12),
             tx::param::real("explore_reward", "1",
                             "Intrinsic reward of a least-visited state-action in explore mode (book: "
                             "1.0).")
                 .range(1e-9, 1e9)}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }

  uint32_t num_objectives() const override { return 2; }
  uint32_t objective_stats_needed(uint32_t objective) const override {
    return objective == kExplore ? TX_STATS_VISITS : 0u;
  }
  tx::PlanningReward objective_reward(uint32_t objective, const tx::PlanningStep& step) const override {
    if (objective == kExploit) return {};
    const bool least_visited =
        step.stats && step.stats->visits <= static_cast<double>(level_.load(std::memory_order_relaxed));
    return {0.0, least_visited ? explore_reward_ : 0.0};
  }

  // Alg. 6.1 lines 6-11.
  uint32_t act(const double*, const double* values, uint32_t, uint32_t n, tx::Rng& rng) override {
    const double* exploit = values + kExploit * n;
    const double* explore = values + kExplore * n;
    if (*std::max_element(exploit, exploit + n) >= v_min_) return tx::argmax_random_tie(exploit, n, rng);
    if (*std::max_element(explore, explore + n) <= 0.0) level_.fetch_add(1, std::memory_order_relaxed);
    return tx::argmax_random_tie(explore, n, rng);
  }

 private:
  double v_min_, explore_reward_;
  // Read by the planners' explore rewards while act() may raise it.
  std::atomic<uint64_t> level_{0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TexploreEe)
