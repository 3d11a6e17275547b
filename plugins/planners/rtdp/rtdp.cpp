// Real-time dynamic programming (Barto, Bradtke and Singh 1995): trials of
// greedy simulated steps from the current state, each visited state backed
// up in full (the expectation over the model's outcome distribution) before
// the step. The book compares it with RTMBA on the car at 10 Hz (Sec. 5.4,
// Fig. 5.18). Values live in a table over the discretised states (and
// k-action histories) the trials reach, initialised optimistically, so the
// greedy trials are drawn to what they have not backed up yet.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

using Key = std::vector<uint32_t>;
struct KeyHash {
  size_t operator()(const Key& k) const noexcept {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ k.size();
    for (uint32_t v : k) {
      uint64_t x = h + v;
      h = tx::splitmix64(x);
    }
    return static_cast<size_t>(h);
  }
};

class Rtdp final : public tx::Planner {
 public:
  static tx::Info info() {
    return tx::Info(
               "rtdp", "1.0.0",
               "Real-time dynamic programming (Barto, Bradtke and Singh 1995), compared with RTMBA "
               "in the book's Sec. 5.4 (Fig. 5.18). Each trial (a 'rollout' of the budget) starts "
               "at the current state and runs up to max_depth steps: at each state s it backs up "
               "every action in full, Q(s, a) = sum over the model's outcomes of p (r + gamma "
               "max_a' Q(s', a')), from the model's exact distribution when offered, else the mean "
               "of `samples` draws; then it takes the greedy action (random ties), draws s' from the "
               "model and goes on, ending at a terminal outcome, an unknown prediction or max_depth. "
               "Q lives in a table over DISCRETIZE(s) (nbins, as value_iteration) and the k-action "
               "history, one entry per state-history a trial reached; an entry not reached yet is "
               "worth initial_value, by default the optimistic reward_max / (1 - gamma) (reward_max "
               "* max_depth if gamma is 1), an upper bound that makes the trials converge on the "
               "states that matter (Barto et al.'s admissibility condition). A state-action the "
               "model cannot predict keeps its value. An explorer's planning reward shapes every "
               "outcome's reward as in value_iteration. Thread-safe: one mutex guards the table.",
               {tx::param::real("gamma", "0", "Discount; 0 = the environment's discount.").range(0, 1),
                tx::param::uint32("max_depth", "200", "Longest trial, in steps.").range(1, 1000000),
                tx::param::uint32("samples", "20",
                                  "Draws per state-action when the model offers no exact distribution.")
                    .at_least(1),
                tx::param::int_list("nbins", "[10]",
                                    "Cells per feature (one value or one per feature); integer features "
                                    "with at most that many values keep one cell per value.")
                    .at_least(0),
                tx::param::string("initial_value", "optimistic",
                                  "Q of an entry not reached yet: optimistic (reward_max / (1 - "
                                  "gamma)) or a number, in return units.")})
        .with_feature(TX_FEATURE_PLANNER_PLANNING_REWARD);
  }

  explicit Rtdp(const tx::Context& ctx) : spec_(ctx.env()), host_(ctx.host()), k_(ctx.history_length()) {
    const auto& p = ctx.params();
    const double g = p.get_real("gamma");
    gamma_ = g > 0 ? g : spec_.discount;
    max_depth_ = p.get<uint32_t>("max_depth");
    samples_ = p.get<uint32_t>("samples");
    try {
      disc_ = tx::Discretizer(spec_.features, p.get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      p.fail("nbins", e.what());
    }
    const std::string init = p.get_string("initial_value");
    if (init == "optimistic") {
      initial_ = gamma_ < 1 ? spec_.reward_max / (1 - gamma_) : spec_.reward_max * max_depth_;
    } else if (!tx::parse::real(init, initial_)) {
      p.fail("initial_value", "expected optimistic or a number, got '" + init + "'");
    }
  }

  std::unique_ptr<tx::Planner> clone() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::unique_ptr<tx::Planner>(new Rtdp(*this, 0));
  }

  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const double* state,
                const uint32_t* history, uint32_t history_length, const tx::Budget& budget,
                tx::Rng& rng) override {
    const tx::RewardShaping shaping(explorer);
    const uint32_t n = spec_.num_features(), na = spec_.num_actions();
    std::vector<double> s(n), next(n), dist, q(na);
    std::vector<uint32_t> h, h2;
    Key key;
    uint64_t trials = 0;
    while (budget.max_rollouts == 0 || trials < budget.max_rollouts) {
      if (budget.deadline_ns != 0 && host_.now_ns() >= budget.deadline_ns) break;
      if (budget.stop_requested()) break;
      s.assign(state, state + n);
      h.assign(history, history + history_length);
      for (uint32_t d = 0; d < max_depth_; ++d) {
        for (uint32_t a = 0; a < na; ++a) q[a] = backup(model, shaping, s.data(), h, a, dist, next, h2, rng);
        make_key(s.data(), h, key);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          table_[key] = q;
        }
        const uint32_t a = tx::argmax_random_tie(q.data(), na, rng);
        double r = 0;
        bool terminal = false;
        if (!model.sample(s.data(), h.data(), static_cast<uint32_t>(h.size()), a, rng, next.data(), r, terminal))
          break;
        if (terminal) break;
        push(h, a);
        s.swap(next);
      }
      ++trials;
    }
    return trials;
  }

  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const override {
    thread_local Key key;
    std::vector<uint32_t> h(history, history + history_length);
    make_key(state, h, key);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = table_.find(key);
    for (uint32_t a = 0; a < spec_.num_actions(); ++a) values[a] = it == table_.end() ? initial_ : it->second[a];
  }

 private:
  Rtdp(const Rtdp& o, int)
      : tx::Planner(o), spec_(o.spec_), host_(o.host_), k_(o.k_), gamma_(o.gamma_), initial_(o.initial_),
        max_depth_(o.max_depth_), samples_(o.samples_), disc_(o.disc_), table_(o.table_) {}

  void make_key(const double* s, const std::vector<uint32_t>& h, Key& key) const {
    const uint32_t n = spec_.num_features();
    key.resize(n + 1 + h.size());
    for (uint32_t i = 0; i < n; ++i) key[i] = disc_.cell(i, s[i]);
    key[n] = static_cast<uint32_t>(h.size());
    std::copy(h.begin(), h.end(), key.begin() + n + 1);
  }
  void push(std::vector<uint32_t>& h, uint32_t a) const {
    if (k_ == 0) return;
    h.insert(h.begin(), a);
    if (h.size() > k_) h.pop_back();
  }
  double value(const double* s, const std::vector<uint32_t>& h) const {
    thread_local Key key;
    make_key(s, h, key);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = table_.find(key);
    if (it == table_.end()) return initial_;
    return *std::max_element(it->second.begin(), it->second.end());
  }

  // The full backup of (s, h, a) on the current values.
  double backup(const tx::ModelRef& model, const tx::RewardShaping& shaping, const double* s,
                const std::vector<uint32_t>& h, uint32_t a, std::vector<double>& dist, std::vector<double>& next,
                std::vector<uint32_t>& h2, tx::Rng& rng) const {
    const uint32_t n = spec_.num_features(), hl = static_cast<uint32_t>(h.size());
    h2 = h;
    push(h2, a);
    tx::ModelStats stats;
    if (shaping.needs_stats()) stats = model.stats(s, h.data(), hl, a);
    auto reward = [&](const double* s2, double r, bool& terminal) {
      if (!shaping.active()) return r;
      bool ends = false;
      const double shaped = shaping.reward(&stats, s, h.data(), hl, a, s2, r, terminal, &ends);
      terminal = terminal || ends;
      return shaped;
    };
    uint32_t count = 0;
    if (model.distribution(s, h.data(), hl, a, n, dist, count)) {
      if (count == 0) return current(s, h, a);  // unknown: kept as it is
      double v = 0;
      for (uint32_t o = 0; o < count; ++o) {
        const double* out = &dist[static_cast<size_t>(o) * (n + 3)];
        bool terminal = out[2] > 0.5;
        const double r = reward(out + 3, out[1], terminal);
        v += out[0] * (r + (terminal ? 0.0 : gamma_ * value(out + 3, h2)));
      }
      return v;
    }
    double total = 0;
    uint32_t known = 0;
    for (uint32_t i = 0; i < samples_; ++i) {
      double r = 0;
      bool terminal = false;
      if (!model.sample(s, h.data(), hl, a, rng, next.data(), r, terminal)) continue;
      const double shaped = reward(next.data(), r, terminal);
      total += shaped + (terminal ? 0.0 : gamma_ * value(next.data(), h2));
      ++known;
    }
    return known ? total / known : current(s, h, a);
  }
  double current(const double* s, const std::vector<uint32_t>& h, uint32_t a) const {
    thread_local Key key;
    make_key(s, h, key);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = table_.find(key);
    return it == table_.end() ? initial_ : it->second[a];
  }

  tx::EnvSpec spec_;
  tx::Host host_;
  uint32_t k_;
  double gamma_ = 0.99, initial_ = 0;
  uint32_t max_depth_ = 200, samples_ = 20;
  tx::Discretizer disc_;
  std::unordered_map<Key, std::vector<double>, KeyHash> table_;
  mutable std::mutex mutex_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Rtdp)
