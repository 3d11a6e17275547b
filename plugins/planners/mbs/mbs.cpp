// Model-Based Simulation for known action delays (Walsh, Nouri, Li and
// Littman 2009), the book's comparison on delayed domains (Secs. 5.3.2,
// 5.3.3: MBS-R-MAX): plan on the undelayed MDP, and act for the state the
// agent will be in when its action takes effect, found by simulating the
// actions still pending (the last d of the agent's history) with the model.
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class Mbs final : public tx::Planner {
 public:
  explicit Mbs(const tx::Context& ctx)
      // The inner planner only ever sees the state ahead with no history, so
      // it plans (and sizes its tables) without one.
      : inner_(ctx.create_plugin_seeing_history(TX_KIND_PLANNER, "planner", tx::derive_seed(ctx.seed(), 1), 0)),
        n_(ctx.env().num_features()),
        delay_(ctx.params().get<uint32_t>("delay")) {
    const uint32_t k = ctx.history_length();
    if (delay_ > k)
      ctx.params().fail("delay", "simulating " + std::to_string(delay_) + " pending actions needs the last " +
                                     std::to_string(delay_) + " actions, but the agent's history holds " +
                                     std::to_string(k) + " (set agent.history: " + std::to_string(delay_) + ")");
  }
  Mbs(const Mbs& o) : inner_(o.inner_), n_(o.n_), delay_(o.delay_) {
    std::lock_guard<std::mutex> lock(o.mutex_);
    now_ = o.now_;
  }

  static tx::Info info() {
    return {"mbs", "1.0.0",
            "Model-Based Simulation (Walsh et al. 2009) for an env that executes each action `delay` "
            "steps after it is chosen, the book's MBS-R-MAX of Secs. 5.3.2-5.3.3 with "
            "{model: {name: tabular_model, params: {action_delay: d}}, planner: {name: mbs, params: "
            "{delay: d, planner: value_iteration}}}. The model is of the undelayed MDP (it learns each "
            "experience with the action executed then); the wrapped planner plans on it with no "
            "history. To plan and act at (s, h), mbs first simulates the actions still pending, the "
            "history's first `delay` entries from the oldest (h[d-1] ... h[0]; fewer at the start of "
            "an episode, when the env executes placeholders the agent did not choose), through the "
            "model from s, and plans and reads values at the state so predicted, where the action "
            "chosen now takes effect. Each simulated step takes the model's most likely outcome when "
            "it offers its distribution, otherwise one draw from a stream seeded by (s, h), so plan() "
            "and action_values() agree [CHOICE]; a predicted terminal or an unknown prediction ends "
            "the simulation there. action_values() answers for the (s, h) of an earlier plan() "
            "call (the act step always follows one), 0 otherwise. With the wrong delay the agent acts "
            "for the wrong state (the book: MBS-R-MAX with k = 3 on a 2-step delay fails). Needs "
            "agent.history >= delay.",
            {tx::param::node("planner", "value_iteration",
                             "The planner of the undelayed MDP: a plugin name or {name: ..., params: {...}}."),
             tx::param::uint32("delay", "1", "d: the steps between choosing an action and its execution.")
                 .range(0, 64)}};
  }

  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const double* state,
                const uint32_t* history, uint32_t history_length, const tx::Budget& budget,
                tx::Rng& rng) override {
    const std::vector<double> ahead = simulate(model, state, history, history_length);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (now_.size() >= 4096) now_.clear();
      now_[context_key(state, history, history_length)] = ahead;
    }
    return tx::PlannerRef(inner_).plan(model.object(), explorer.valid() ? explorer.object() : nullptr, ahead.data(),
                                       nullptr, 0, budget.max_rollouts, budget.deadline_ns, rng,
                                       budget.should_stop, budget.stop_data);
  }

  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const override {
    std::vector<double> ahead;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = now_.find(context_key(state, history, history_length));
      if (it != now_.end()) ahead = it->second;
    }
    tx::PlannerRef(inner_).action_values(ahead.empty() ? state : ahead.data(), nullptr, 0, values);
  }

  void model_changed() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      now_.clear();
    }
    tx::PlannerRef(inner_).model_changed();
  }

 private:
  // The exact (s, h) as bytes.
  std::string context_key(const double* s, const uint32_t* h, uint32_t hl) const {
    const uint32_t pending = std::min(delay_, hl);
    std::string k(sizeof(double) * n_ + sizeof(uint32_t) * pending, '\0');
    std::memcpy(&k[0], s, sizeof(double) * n_);
    if (pending) std::memcpy(&k[sizeof(double) * n_], h, sizeof(uint32_t) * pending);
    return k;
  }

  std::vector<double> simulate(const tx::ModelRef& model, const double* s, const uint32_t* h, uint32_t hl) const {
    std::vector<double> cur(s, s + n_), next(n_);
    const uint32_t pending = std::min(delay_, hl);
    if (pending == 0) return cur;
    const std::string key = context_key(s, h, hl);
    tx::Rng draw(std::hash<std::string>{}(key), 0x6d6273ull);
    std::vector<double> buf;
    for (uint32_t j = pending; j-- > 0;) {
      const uint32_t a = h[j];
      bool terminal = false, known = false;
      buf.clear();
      uint32_t count = 0;
      if (model.distribution(cur.data(), nullptr, 0, a, static_cast<uint32_t>(n_), buf, count) && count > 0) {
        const size_t w = 3 + n_;
        size_t best = 0;
        for (uint32_t o = 1; o < count; ++o)
          if (buf[o * w] > buf[best * w]) best = o;
        terminal = buf[best * w + 2] > 0.5;
        std::copy(buf.begin() + best * w + 3, buf.begin() + best * w + 3 + n_, next.begin());
        known = true;
      } else {
        double r = 0;
        known = model.sample(cur.data(), nullptr, 0, a, draw, next.data(), r, terminal);
      }
      if (!known) break;
      cur.swap(next);
      if (terminal) break;
    }
    return cur;
  }

  tx::Object inner_;  // copied deeply with this planner
  size_t n_;
  uint32_t delay_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::vector<double>> now_;  // (s, h) -> the state ahead
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Mbs)
