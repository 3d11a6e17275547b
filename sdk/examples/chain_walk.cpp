// chain_walk: the n-state "chain" task of Strens (2000) and Dearden, Friedman
// & Russell (1998), written as a third-party texplore plugin. It is a classic
// exploration benchmark: a myopic agent keeps taking the small "return"
// reward, while the large reward at the far end needs a long run of
// "forward" actions that each pay nothing.
//
// This file includes only the SDK header; it is built out of tree with
// find_package(TexploreSDK) + texplore_add_plugin (see CMakeLists.txt).
#include <algorithm>
#include <cstdint>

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
            tx::param::uint32("length", "5", "Number of states in the chain (states).")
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
            // The SDK's shared max_steps convention (name, width, range).
            tx::max_steps_param("1000", "Steps after which an episode is truncated; 0 means never "
                                        "(steps)."),
        },
    };
  }

  explicit ChainWalk(const tx::Context& ctx)
      : length_(ctx.params().get<uint32_t>("length")),
        slip_(ctx.params().get_real("slip")),
        goal_reward_(ctx.params().get_real("goal_reward")),
        return_reward_(ctx.params().get_real("return_reward")),
        clock_(tx::read_max_steps(ctx.params())) {}

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;  // an empty name: the SDK fills in the plugin's
    s.features = {{"position", 0.0, static_cast<double>(length_ - 1), true}};
    s.actions = {"forward", "return"};
    s.reward_min = std::min({0.0, goal_reward_, return_reward_});
    s.reward_max = std::max({0.0, goal_reward_, return_reward_});
    s.discount = 0.99;  // the usual choice for this task (Dearden et al. 1998)
    s.episodic = false;
    s.max_steps = clock_.cap();  // what the clock enforces, so the two cannot drift
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    position_ = 0;
    clock_.start();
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
    clock_.count(r);  // truncates at max_steps; the task itself never terminates
    observation[0] = position_;
    return r;
  }

 private:
  uint32_t length_;
  double slip_, goal_reward_, return_reward_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  uint32_t position_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(ChainWalk)
