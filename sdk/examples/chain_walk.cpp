// chain_walk: the n-state "chain" task of Strens (2000) and Dearden, Friedman
// & Russell (1998), written as a third-party texplore plugin. It is a classic
// exploration benchmark: a myopic agent keeps taking the small "return"
// reward, while the large reward at the far end needs a long run of
// "forward" actions that each pay nothing.
//
// This file includes only the SDK header; it is built out of tree with
// find_package(TexploreSDK) + texplore_add_plugin (see CMakeLists.txt).
#include <algorithm>
#include <memory>
#include <string>

#include "texplore/sdk.hpp"

namespace {

class ChainWalk final : public tx::Env {
 public:
  static tx::Info info() {
    return {
        "chain_walk",
        "1.0.0",
        "The n-state chain of Strens (2000): states 0..length-1 in a row, start in state 0. "
        "Action 'forward' moves one state right (reward 0), and in the last state stays there "
        "with reward goal_reward; action 'return' jumps back to state 0 with reward "
        "return_reward. With probability slip the other action is applied instead. The task "
        "is continuing (never terminates); an episode is truncated after max_steps steps. "
        "Not one of the TEXPLORE book's domains: it ships with the SDK as the worked example "
        "of an out-of-tree plugin (docs/plugin-guide.md). The slip stream is seeded by "
        "reset(seed) alone, so an episode is fully determined by its seed and its actions.",
        {
            tx::param::int32("length", "5", "Number of states in the chain (states).")
                .range(2, 1000000),
            tx::param::real("slip", "0.2",
                            "Probability that the other action is applied instead of the chosen "
                            "one (probability).")
                .range(0, 1),
            tx::param::real("goal_reward", "10",
                            "Reward for 'forward' in the last state (reward units)."),
            tx::param::real("return_reward", "2",
                            "Reward for going back to state 0, whether by choice or by a slip "
                            "(reward units)."),
            tx::param::uint32("max_steps", "1000",
                               "Steps after which an episode is truncated; 0 means never "
                               "(steps).")
                .range(0, 4294967295.0),  // a uint32_t in the ABI's spec
        },
    };
  }

  explicit ChainWalk(const tx::Context& ctx)
      : length_(ctx.params().get<int32_t>("length")),
        slip_(ctx.params().get_real("slip")),
        goal_reward_(ctx.params().get_real("goal_reward")),
        return_reward_(ctx.params().get_real("return_reward")),
        max_steps_(ctx.params().get<uint32_t>("max_steps")) {}

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;
    s.name = "chain_walk";
    s.features = {{"position", 0.0, static_cast<double>(length_ - 1), true}};
    s.actions = {"forward", "return"};
    s.reward_min = std::min({0.0, goal_reward_, return_reward_});
    s.reward_max = std::max({0.0, goal_reward_, return_reward_});
    s.discount = 0.99;  // the usual choice for this task (Dearden et al. 1998)
    s.episodic = false;
    s.max_steps = max_steps_;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    position_ = 0;
    steps_ = 0;
    observation[0] = position_;
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    constexpr uint32_t kForward = 0;
    if (rng_.bernoulli(slip_)) action = 1 - action;
    tx::StepResult r;
    if (action == kForward) {
      if (position_ == length_ - 1) r.reward = goal_reward_;
      else ++position_;
    } else {
      position_ = 0;
      r.reward = return_reward_;
    }
    ++steps_;
    r.truncated = max_steps_ != 0 && steps_ >= max_steps_;
    observation[0] = position_;
    return r;
  }

 private:
  int length_;
  double slip_, goal_reward_, return_reward_;
  uint32_t max_steps_;
  tx::Rng rng_;
  int position_ = 0;
  uint32_t steps_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(ChainWalk)
