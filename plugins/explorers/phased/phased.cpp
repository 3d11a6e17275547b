// Two phases of exploration: one explorer for the first episodes, another
// after, as in the book's Sec. 6.2.2 (Fig. 6.9): the agent explores with
// intrinsic rewards alone, then acts greedily on what it learned with the
// task reward. Each phase's explorer is a plugin choice; the phased
// explorer passes the planner the reward of the phase it is in (its
// planning reward, or its 1.0 bonus on the task reward) and its action
// choice, and gives every phase every real experience (and the model's
// errors, when a phase wants them), so a later phase has seen what came
// before.
#include <atomic>
#include <string>

#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kAllStats = TX_STATS_VARIANCE | TX_STATS_DISAGREEMENT | TX_STATS_NOVELTY | TX_STATS_VISITS;

struct Phase {
  tx::Object object;
  tx::ExplorerRef ref;
  bool has_reward = false, has_bonus = false, wants_errors = false;
  uint32_t stats = 0;
};

class Phased final : public tx::Explorer {
 public:
  explicit Phased(const tx::Context& ctx) : explore_episodes_(ctx.params().get<uint32_t>("explore_episodes")) {
    make_phase(ctx, "explore", phases_[0]);
    make_phase(ctx, "then", phases_[1]);
    for (const Phase& p : phases_) {
      stats_ |= p.stats;
      wants_errors_ = wants_errors_ || p.wants_errors;
    }
  }

  // A copy has copies of both phases' explorers, in the same phase.
  Phased(const Phased& o)
      : explore_episodes_(o.explore_episodes_),
        stats_(o.stats_),
        wants_errors_(o.wants_errors_),
        episodes_(o.episodes_),
        current_(o.current_.load()) {
    for (int i = 0; i < 2; ++i) {
      phases_[i] = o.phases_[i];
      phases_[i].ref = tx::ExplorerRef(phases_[i].object);
    }
  }

  static tx::Info info() {
    return {"phased", "1.0.0",
            "Two phases: the `explore` explorer for the first explore_episodes episodes, then the `then` "
            "explorer, as in book Sec. 6.2.2 (Fig. 6.9: 1000 steps of play with intrinsic rewards alone, "
            "then 3000 acting greedily on the learned model with the task reward). In each phase the "
            "planner plans on that phase's reward (its planning reward, e.g. vanir with task_reward: "
            "replace, or its planning bonus added to the task reward) and the action is that phase's "
            "choice; both phases get every real experience (and the model's prediction errors when "
            "one wants them), so `then` has seen the first phase. The switch happens at the end of an "
            "episode; the planner's values carry over and are re-planned under the new reward (UCT "
            "lowers its counts at every model update). The statistics asked of the "
            "model are both phases' (all four for a phase with only a 1.0 planning bonus). A phase "
            "cannot be an explorer with objectives or a model view of its own (leo, texplore_ee, "
            "bayesian_dp_like, boss_like, phased).",
            {tx::param::node("explore", "greedy", "The explorer of the first phase: a plugin choice."),
             tx::param::uint32("explore_episodes", "1", "Episodes of the first phase.").range(1, 4294967295.0),
             tx::param::node("then", "greedy", "The explorer after the first phase: a plugin choice.")}};
  }

  uint32_t choose(const double* state, const double* values, uint32_t n, tx::Rng& rng) const override {
    return now().ref.choose(state, values, n, rng);
  }

  tx::PlanningReward planning_reward(const tx::PlanningStep& step) const override {
    const Phase& p = now();
    if (p.has_reward) return p.ref.planning_reward(step);
    if (p.has_bonus) return {1.0, p.ref.planning_bonus(step.stats ? *step.stats : tx::ModelStats{})};
    return {};
  }
  uint32_t stats_needed() const override { return stats_; }

  void observe(const tx::Experience& e) override {
    for (const Phase& p : phases_) p.ref.observe(e);
  }
  void observe_prediction_error(const tx::Experience& e, double error) override {
    for (const Phase& p : phases_)
      if (p.wants_errors) p.ref.observe_prediction_error(e, error);
  }
  bool wants_prediction_errors() const override { return wants_errors_; }

  void episode_end(double episode_return) override {
    now().ref.episode_end(episode_return);
    if (++episodes_ == explore_episodes_) current_.store(1);
  }

  // Which phase the agent is in (0 explore, 1 then), for tests.
  uint32_t phase() const { return current_.load(); }

 private:
  const Phase& now() const { return phases_[current_.load()]; }

  void make_phase(const tx::Context& ctx, const char* key, Phase& p) {
    const tx::Params& params = ctx.params();
    const tx_param_node* node = params.node(key);
    const uint64_t seed = tx::derive_seed(ctx.seed(), key[0] == 'e' ? 1 : 2);
    const tx_params_api* api = ctx.host().params_api();
    const bool given = node != nullptr && api->type(node) != TX_NODE_NULL;
    const std::string where = given ? tx::node_where(api, node) : params.where(key);
    p.object = given ? ctx.create_plugin_at(TX_KIND_EXPLORER, node, seed)
                     : ctx.create_named(TX_KIND_EXPLORER, params.get_string(key), params.path_of(key), seed);
    p.ref = tx::ExplorerRef(p.object);
    if (p.ref.objectives_ext() || p.ref.model_view_ext())
      throw tx::ParameterError(where + ": the explorer of a phase cannot plan objectives or a model view of its own");
    if (const auto* ext = p.ref.planning_reward_ext()) {
      p.has_reward = true;
      p.stats = ext->stats_needed(p.object.c()->instance);
    } else if (p.ref.has_bonus()) {
      p.has_bonus = true;
      p.stats = kAllStats;  // a 1.0 bonus does not say what it reads
    }
    p.wants_errors = p.ref.wants_prediction_errors();
  }

  uint32_t explore_episodes_;
  Phase phases_[2];
  uint32_t stats_ = 0;
  bool wants_errors_ = false;
  uint32_t episodes_ = 0;             // [single]
  std::atomic<uint32_t> current_{0};  // read by planners, written in episode_end
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Phased)
