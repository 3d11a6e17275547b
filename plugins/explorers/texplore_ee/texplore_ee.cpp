// TEXPLORE with explicit exploration, TEXPLORE-EE (book Sec. 6.1, Alg. 6.1):
// two value functions planned on the same model, one on the task reward
// (exploit) and one on an intrinsic reward for the least-visited
// state-actions (explore); the agent explores while the exploit policy's
// value at the current state is below V_min.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kExploit = 0, kExplore = 1;

class TexploreEe final : public tx::Explorer {
 public:
  explicit TexploreEe(const tx::Context& ctx)
      : v_min_(ctx.params().get_real("v_min")),
        explore_reward_(ctx.params().get_real("explore_reward")),
        actions_(ctx.has_env() ? ctx.env().num_actions() : 0) {}
  TexploreEe(const TexploreEe& o)
      : tx::Explorer(o),
        v_min_(o.v_min_),
        explore_reward_(o.explore_reward_),
        actions_(o.actions_),
        counts_(o.counts_),
        at_count_(o.at_count_),
        level_(o.level_.load()) {}

  static tx::Info info() {
    return {"texplore_ee", "1.0.0",
            "TEXPLORE-EE, explicit exploration (book Sec. 6.1, Alg. 6.1; called RL-DT earlier). The "
            "explorer has two objectives (org.texplore.explorer.objectives), each planned by a planner "
            "of its own on the same model: exploit (objective 0) on the task reward, explore "
            "(objective 1) on the reward explore_reward for a simulated state-action whose "
            "visits (the model's statistic: training examples with that exact input) are at most the "
            "current visit level L, ignoring the task reward; such a step ends the simulated "
            "trajectory (as R-MAX's absorbing unknown state-action: reaching it is worth "
            "explore_reward once, even where the model predicts a loop through it). At each step, if the exploit values' "
            "maximum at the current state, V_exploit(s), is below v_min the agent explores: it takes "
            "argmax_a Q_explore(s, a); otherwise it exploits, argmax_a Q_exploit(s, a) (random ties "
            "both). V_exploit(s) = v_min exploits. L is the book's minimum number of visits over the "
            "state-actions, taken over the ones the agent knows [CHOICE: the book's global minimum "
            "needs the whole state space]: every action of every state it has acted from or reached "
            "without the episode ending, counted from its real experiences. So the unvisited come "
            "first, then the once-visited, and so on in visit order; where no state-action at L is "
            "reachable the explore values are all 0 and the explore action is a random one. The book "
            "uses a single tree per feature (texplore_model with "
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
    // Reaching one is the explore objective's goal, worth explore_reward once
    // (R-MAX's absorbing unknown state-action): where the model predicts a
    // loop through it, its visits cannot grow while planning.
    return {0.0, least_visited ? explore_reward_ : 0.0, least_visited};
  }

  // Alg. 6.1 lines 6-11.
  uint32_t act(const double*, const double* values, uint32_t, uint32_t n, tx::Rng& rng) override {
    if (actions_ == 0) actions_ = n;
    const double* exploit = values + kExploit * n;
    const double* explore = values + kExplore * n;
    if (*std::max_element(exploit, exploit + n) >= v_min_) return tx::argmax_random_tie(exploit, n, rng);
    return tx::argmax_random_tie(explore, n, rng);
  }

  // The visit counts the level L is the minimum of.
  void observe(const tx::Experience& x) override {
    if (actions_ == 0 || x.action >= actions_) return;
    std::vector<uint64_t>& here = known(x.state);
    uint64_t& c = here[x.action];
    if (--at_count_[c] == 0) at_count_.erase(c);
    ++at_count_[++c];
    if (!x.terminal) known(x.next_state);
    level_.store(at_count_.begin()->first, std::memory_order_relaxed);
  }

 private:
  // The counts of a state's actions, all 0 the first time it is seen.
  std::vector<uint64_t>& known(const std::vector<double>& state) {
    auto [it, added] = counts_.try_emplace(state);
    if (added) {
      it->second.assign(actions_, 0);
      at_count_[0] += actions_;
    }
    return it->second;
  }

  double v_min_, explore_reward_;
  uint32_t actions_;
  std::map<std::vector<double>, std::vector<uint64_t>> counts_;  // known state -> visits per action
  std::map<uint64_t, uint64_t> at_count_;                       // visits -> known state-actions with them
  // min of at_count_'s keys; read by the planners' explore rewards while
  // observe() may raise it.
  std::atomic<uint64_t> level_{0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TexploreEe)
