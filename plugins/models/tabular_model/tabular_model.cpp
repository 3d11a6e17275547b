// A tabular MDP model with R-MAX optimism (Brafman and Tennenholtz 2002, the
// book's Sec. 2.2.2 baseline): counts outcomes per discretized
// state-history-action; a state-action tried fewer than `known_count` times is
// "unknown" and, when `optimistic`, predicted to lead to an absorbing state
// worth rmax/(1 - gamma).
#include <cmath>
#include <unordered_map>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

struct Outcome {
  std::vector<double> next_sum;  // summed s' (the outcome's mean is reported)
  double reward_sum = 0;
  uint32_t terminal_count = 0;
  uint32_t count = 0;
};

struct Cell {
  uint32_t count = 0;
  std::unordered_map<uint64_t, Outcome> outcomes;  // by discretized s'
};

class TabularModel final : public tx::Model {
 public:
  explicit TabularModel(const tx::Context& ctx)
      : spec_(ctx.env()),
        k_(ctx.history_length()),
        known_count_(ctx.params().get<uint32_t>("known_count")),
        optimistic_(ctx.params().get_bool("optimistic")),
        self_transitions_(ctx.params().get_bool("self_transitions")),
        action_delay_(ctx.params().get<uint32_t>("action_delay")),
        instance_(ctx.instance_name().empty() ? "tabular_model" : ctx.instance_name()) {
    if (optimistic_ && self_transitions_)
      ctx.params().fail("self_transitions", "an unknown state-action cannot both jump to R-MAX's absorbing state "
                                            "(optimistic: true) and stay where it is; set optimistic: false");
    try {
      disc_ = tx::Discretizer(spec_.features, ctx.params().get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      ctx.params().fail("nbins", e.what());
    }
    // key() packs cell, history and action into 64 bits; a grid too large
    // for that would silently merge cells, so it is refused here.
    if (action_delay_ > k_)
      ctx.params().fail("action_delay", "a delay of " + std::to_string(action_delay_) +
                                            " steps needs the last " + std::to_string(action_delay_) +
                                            " actions, but the agent's history holds " + std::to_string(k_) +
                                            " (set agent.history)");
    keys_ = tx::StateActionKeys(disc_, static_cast<uint32_t>(spec_.actions.size()), action_delay_ > 0 ? 0 : k_);
    if (!keys_.fit())
      ctx.params().fail("nbins", "the table's cells x action histories x actions exceed 2^64; use fewer bins or a shorter history");
    const double g = ctx.params().get_real("gamma");
    const double gamma = g > 0 ? g : spec_.discount;
    optimistic_value_ = gamma < 1 ? spec_.reward_max / (1 - gamma) : spec_.reward_max;
  }

  static tx::Info info() {
    return {"tabular_model", "1.0.0",
            "Tabular MDP model (R-MAX when optimistic): counts the outcomes of every discretized "
            "state, k-action history and action. Until a state-action has been tried known_count "
            "times it is unknown; an optimistic model then predicts a jump to an absorbing state "
            "worth rmax/(1-gamma) (reward rmax/(1-gamma), terminal), which drives R-MAX's "
            "exploration. Known state-actions predict the empirical distribution of next cells "
            "(each reported at its mean next state), mean reward and majority terminal flag. "
            "Offers the exact distribution, so value iteration can plan on it. stats() reports the "
            "visits of the cell (and novelty 1 for a cell never seen, else 0, which is not the "
            "distance of book Eq. 21), so org.texplore.model.stats states only visits.",
            {tx::param::uint32("known_count", "1",
                                "Visits after which a state-action is known (R-MAX's m). Use 1 "
                                "for deterministic domains, more for stochastic ones.")
                 .at_least(1),
             tx::param::boolean("optimistic", "true",
                                "Predict the R-MAX optimistic outcome for unknown state-actions; "
                                "when false they are reported as unknown (no prediction), or as "
                                "self-transitions with self_transitions."),
             tx::param::boolean("self_transitions", "false",
                                "With optimistic: false, an unknown state-action predicts staying in its "
                                "state with reward 0, not terminal: the tabular model of book Sec. 6.2.2 "
                                "(\"initialized to predict self-transitions\"). Its visits statistic stays "
                                "the true count, so an explorer can still reward the unknown."),
             tx::param::int_list("nbins", "[10]",
                                 "Cells per feature for the table: one value for all features "
                                 "or one per feature. Integer features with at most that many "
                                 "values keep one cell per value; 0 = one per integer value.")
                 .at_least(0),
             tx::param::uint32("action_delay", "0",
                                "d > 0: the env executes each action d steps after it is chosen "
                                "(book Sec. 5.3), and the table is of the undelayed MDP, for MBS "
                                "(Walsh et al. 2009; planner mbs): it learns each experience with "
                                "the action executed then, the history's d-th (an experience "
                                "whose history is shorter is skipped), and keys ignore the "
                                "history. Needs agent.history >= d. 0 = actions take effect at once.")
                 .range(0, 64),
             tx::param::real("gamma", "0",
                             "Discount used for the optimistic value rmax/(1-gamma); 0 = the "
                             "environment's discount.")
                 .range(0, 1)}};
  }

  void update(const std::vector<tx::Experience>& experiences) override {
    const size_t n = spec_.features.size();
    // A NaN would land in some cell (or average into one) without a word;
    // it is the environment's fault and is named as such.
    tx::check_finite_experiences(experiences, spec_, instance_);
    for (const auto& e : experiences) {
      // With a delay the action that took effect is the one chosen d steps before.
      if (action_delay_ > 0 && e.history.size() < action_delay_) continue;
      const uint32_t executed = action_delay_ > 0 ? e.history[action_delay_ - 1] : e.action;
      Cell& cell = table_[key(e.state.data(), e.history.data(), static_cast<uint32_t>(e.history.size()), executed)];
      ++cell.count;
      Outcome& o = cell.outcomes[disc_.index(e.next_state.data())];
      if (o.next_sum.empty()) o.next_sum.assign(n, 0.0);
      for (size_t i = 0; i < n; ++i) o.next_sum[i] += e.next_state[i];
      o.reward_sum += e.reward;
      o.terminal_count += e.terminal ? 1 : 0;
      ++o.count;
    }
  }

  bool sample(const double* state, const uint32_t* history, uint32_t history_length, uint32_t action,
              tx::Rng& rng, double* next_state, double& reward, bool& terminal) const override {
    const Cell* cell = find(state, history, history_length, action);
    if (!cell || cell->count < known_count_) {
      if (!optimistic_ && !self_transitions_) return false;
      for (size_t i = 0; i < spec_.features.size(); ++i) next_state[i] = state[i];
      reward = optimistic_ ? optimistic_value_ : 0.0;
      terminal = optimistic_;
      return true;
    }
    uint32_t pick = rng.index(cell->count);
    for (const auto& [idx, o] : cell->outcomes) {
      if (pick >= o.count) {
        pick -= o.count;
        continue;
      }
      write(o, next_state, reward, terminal);
      return true;
    }
    return false;  // unreachable: counts add up
  }

  // Its novelty is only "never seen" (1) or not (0), not Eq. 21's distance,
  // and a table has no members to disagree.
  uint32_t stats_provided() const override { return TX_STATS_VISITS; }

  tx::ModelStats stats(const double* state, const uint32_t* history, uint32_t history_length,
                       uint32_t action) const override {
    tx::ModelStats s;
    const Cell* cell = find(state, history, history_length, action);
    s.visits = cell ? cell->count : 0;
    s.novelty = cell ? 0.0 : 1.0;
    return s;
  }

  bool distribution(const double* state, const uint32_t* history, uint32_t history_length, uint32_t action,
                    std::vector<double>& out) const override {
    const size_t n = spec_.features.size();
    const Cell* cell = find(state, history, history_length, action);
    if (!cell || cell->count < known_count_) {
      if (!optimistic_ && !self_transitions_) return true;  // no outcomes: unknown
      out.push_back(1.0);
      out.push_back(optimistic_ ? optimistic_value_ : 0.0);
      out.push_back(optimistic_ ? 1.0 : 0.0);
      out.insert(out.end(), state, state + n);
      return true;
    }
    std::vector<double> next(n);
    for (const auto& [idx, o] : cell->outcomes) {
      double r = 0;
      bool t = false;
      write(o, next.data(), r, t);
      out.push_back(static_cast<double>(o.count) / cell->count);
      out.push_back(r);
      out.push_back(t ? 1.0 : 0.0);
      out.insert(out.end(), next.begin(), next.end());
    }
    return true;
  }

 private:
  uint64_t key(const double* s, const uint32_t* h, uint32_t hl, uint32_t a) const { return keys_.key(s, h, hl, a); }
  const Cell* find(const double* s, const uint32_t* h, uint32_t hl, uint32_t a) const {
    auto it = table_.find(key(s, h, hl, a));
    return it == table_.end() ? nullptr : &it->second;
  }
  void write(const Outcome& o, double* next, double& reward, bool& terminal) const {
    for (size_t i = 0; i < o.next_sum.size(); ++i) next[i] = o.next_sum[i] / o.count;
    reward = o.reward_sum / o.count;
    terminal = 2 * o.terminal_count > o.count;
  }

  tx::EnvSpec spec_;
  uint32_t k_;
  uint32_t known_count_;
  bool optimistic_;
  bool self_transitions_;
  uint32_t action_delay_ = 0;
  std::string instance_;
  double optimistic_value_ = 0;
  tx::Discretizer disc_;
  tx::StateActionKeys keys_;
  std::unordered_map<uint64_t, Cell> table_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TabularModel)
