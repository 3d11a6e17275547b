// Wraps any environment plugin and delays what passes between it and the
// agent: the action chosen at step t takes effect at t + action_delay (book
// Sec. 5.3: the car's brake and accelerator, Delayed Gridworld), and the
// agent sees the observation of observation_delay steps before. Delayed
// Gridworld is the book's hand-built case; this is the same for any domain.
#include <deque>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class DelayedEnv final : public tx::Env {
 public:
  explicit DelayedEnv(const tx::Context& ctx)
      : inner_(ctx.create_plugin(TX_KIND_ENV, "env", tx::derive_seed(ctx.seed(), 1))) {
    const tx::Params& p = ctx.params();
    action_delay_ = p.get<uint32_t>("action_delay");
    observation_delay_ = p.get<uint32_t>("observation_delay");
    spec_ = tx::EnvRef(inner_).spec();
    const int64_t fill = p.get_int("fill_action");
    if (fill < 0 || fill >= static_cast<int64_t>(spec_.actions.size()))
      p.fail("fill_action", "action " + std::to_string(fill) + " is not one of the wrapped env's " +
                                std::to_string(spec_.actions.size()) + " actions");
    fill_action_ = static_cast<uint32_t>(fill);
    spec_.name = "delayed(" + spec_.name + ")";
    spec_.has_realtime = false;
    n_ = spec_.features.size();
  }

  static tx::Info info() {
    return {"delayed_env", "1.0.0",
            "Any environment plugin with delays between it and the agent (book Sec. 5.3): the "
            "action chosen at step t is executed at step t + action_delay, through a FIFO that each "
            "reset fills with action_delay copies of fill_action [CHOICE: a generic env has no "
            "'no action'; Delayed Gridworld's placeholder does not move]; and the agent observes the "
            "state of observation_delay steps before (at the start of an episode, the reset state "
            "again). Rewards and termination are those of the step executed now, undelayed "
            "[CHOICE]. Seed experiences carry action_delay copies of their action as history (the "
            "queue filled with it, so the action executed is the one recorded), as Delayed "
            "Gridworld's do; with an observation delay they are dropped, since a delayed "
            "observation of a seed's state does not exist. An agent that should act well needs the "
            "last action_delay actions as inputs (agent.history, book Sec. 4.1.2) or a planner that "
            "simulates them (mbs). No real-time mode.",
            {tx::param::node("env", nullptr, "The wrapped environment: a plugin name or {name: ..., params: {...}}."),
             tx::param::uint32("action_delay", "1", "Steps between choosing an action and its execution.")
                 .range(0, 64),
             tx::param::uint32("observation_delay", "0", "Steps by which the agent's observation lags the state.")
                 .range(0, 64),
             tx::param::integer("fill_action", "0",
                                "The action executed while the queue still holds the reset's "
                                "placeholders (the first action_delay steps of an episode).")
                 .at_least(0)}};
  }

  tx::EnvSpec spec() const override { return spec_; }

  void reset(uint64_t seed, double* observation) override {
    std::vector<double> s(n_);
    tx::EnvRef(inner_).reset(seed, s.data());
    pending_.assign(action_delay_, fill_action_);
    seen_.assign(observation_delay_ + 1, s);
    std::copy(s.begin(), s.end(), observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    pending_.push_back(action);
    const uint32_t executed = pending_.front();
    pending_.pop_front();
    // The oldest observation leaves the window; its buffer takes the new one.
    std::vector<double> s = std::move(seen_.front());
    seen_.pop_front();
    const tx::StepResult r = tx::EnvRef(inner_).step(executed, s.data());
    seen_.push_back(std::move(s));
    const std::vector<double>& shown = seen_.front();
    std::copy(shown.begin(), shown.end(), observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    auto seeds = tx::EnvRef(inner_).seed_experiences(static_cast<uint32_t>(n_));
    if (observation_delay_ > 0) return {};
    for (auto& e : seeds) e.history.assign(action_delay_, e.action);
    return seeds;
  }

 private:
  tx::Object inner_;  // copied deeply with this env
  uint32_t action_delay_ = 1, observation_delay_ = 0, fill_action_ = 0;
  size_t n_ = 0;
  tx::EnvSpec spec_;
  std::deque<uint32_t> pending_;
  std::deque<std::vector<double>> seen_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(DelayedEnv)
