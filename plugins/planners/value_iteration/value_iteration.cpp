// Exact planning by value iteration (Sutton and Barto 1998), the PLAN-POLICY
// of the sequential architecture (book Algorithm 3.1, line 9) for R-MAX-like
// agents. Plans over every discretized state and k-action history, using the
// model's exact outcome distribution when it offers one, else `samples`
// draws per state-action.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class ValueIteration final : public tx::Planner {
 public:
  explicit ValueIteration(const tx::Context& ctx)
      : spec_(ctx.env()), host_(ctx.host()), k_(ctx.history_length()) {
    const auto& p = ctx.params();
    const double g = p.get_real("gamma");
    gamma_ = g > 0 ? g : spec_.discount;
    epsilon_ = p.get_real("epsilon");
    max_sweeps_ = p.get<uint32_t>("max_sweeps");
    samples_ = p.get<uint32_t>("samples");
    parallel_ = p.get_string("mode") == "parallel";
    try {
      disc_ = tx::Discretizer(spec_.features, p.get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      p.fail("nbins", e.what());
    }
    const uint64_t na = spec_.actions.size();
    const uint64_t limit = p.get<uint64_t>("max_states");
    // Stop multiplying before (na + 1)^k wraps around (k is unbounded in the ABI).
    bool too_many_histories = false;
    histories_ = 1;
    for (uint32_t i = 0; i < k_ && !too_many_histories; ++i) {
      if (histories_ > limit / (na + 1)) too_many_histories = true;
      else histories_ *= (na + 1);
    }
    const uint64_t cells = disc_.size();
    if (too_many_histories || cells == UINT64_MAX || cells > limit / histories_)
      p.fail("max_states", "the discretized state-history space has more than " + std::to_string(limit) +
                               " states; lower nbins or raise max_states");
    states_ = cells * histories_;
    q_.assign(states_ * na, 0.0);
    if (parallel_) work_ = q_;
  }

  static tx::Info info() {
    return tx::Info("value_iteration", "1.0.0",
            "Value iteration over every discretized state and k-action history: the exact planner "
            "of the sequential architecture (Alg. 3.1). Each plan() call sweeps until the largest "
            "value change is below epsilon or max_sweeps (or the budget's rollout count, read as "
            "sweeps, or its deadline) is reached, warm-starting from the previous values. Uses "
            "the model's exact distribution when offered, else averages `samples` draws. A "
            "state-action the model cannot predict keeps value 0. An explorer's planning reward "
            "(org.texplore.explorer.planning_reward) sets the reward of every outcome, given the "
            "outcome's next state and the model's stats of the state-action; a planning bonus "
            "alone is added to every outcome's reward. mode: parallel is the book's parallel value "
            "iteration (Sec. 5.4, Fig. 5.18): sweeps continue where the last plan() call stopped "
            "(so RTMBA's planning thread runs value iteration in the background, a budget of "
            "rollouts counting backed-up states), and the values the agent acts on are those of the "
            "last run that converged (or reached max_sweeps), published then; model_changed() "
            "starts a new run from the working values on the new model.",
            {tx::param::real("gamma", "0", "Discount; 0 = the environment's discount.").range(0, 1),
             tx::param::real("epsilon", "1e-4", "Stop sweeping when no value changes by more than this.")
                 .at_least(0),
             tx::param::uint32("max_sweeps", "1000", "Upper bound on sweeps per plan() call.").at_least(1),
             tx::param::uint32("samples", "20",
                                "Draws per state-action when the model offers no exact distribution.")
                 .at_least(1),
             tx::param::int_list("nbins", "[10]",
                                 "Cells per feature (one value or one per feature); integer features "
                                 "with at most that many values keep one cell per value.")
                 .at_least(0),
             tx::param::string("mode", "sequential",
                               "sequential: each plan() call runs value iteration to convergence; "
                               "parallel: resumable sweeps, values published when a run converges.")
                 .one_of("sequential|parallel"),
             tx::param::uint64("max_states", "2000000",
                                "Refuse discretizations with more state-histories than this.")
                 .at_least(1)})
        .with_feature(TX_FEATURE_PLANNER_PLANNING_REWARD);
  }

  std::unique_ptr<tx::Planner> clone() const override {
    std::lock_guard<std::mutex> lock(q_mutex_);
    return std::unique_ptr<tx::Planner>(new ValueIteration(*this));
  }

  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const double* s0, const uint32_t* h0,
                uint32_t hl0, const tx::Budget& budget, tx::Rng& rng) override {
    if (parallel_) return plan_in_background(model, explorer, budget, rng);
    (void)s0, (void)h0, (void)hl0;
    std::lock_guard<std::mutex> plan_lock(plan_mutex_);  // sweeps are not parallel
    const tx::RewardShaping shaping(explorer);
    const uint32_t n = spec_.num_features(), na = spec_.num_actions();
    std::vector<double> q;
    {
      std::lock_guard<std::mutex> lock(q_mutex_);
      q = q_;
    }
    std::vector<double> s(n), dist, next(n);
    std::vector<uint32_t> h(k_), next_history(k_);
    uint32_t sweeps_allowed = max_sweeps_;
    if (budget.max_rollouts) sweeps_allowed = static_cast<uint32_t>(std::min<uint64_t>(budget.max_rollouts, max_sweeps_));
    uint64_t sweeps = 0;
    for (; sweeps < sweeps_allowed; ++sweeps) {
      if (budget.deadline_ns && host_.now_ns() >= budget.deadline_ns) break;
      double delta = 0;
      for (uint64_t idx = 0; idx < states_; ++idx) {
        uint32_t hl = decode(idx, s.data(), h.data());
        for (uint32_t a = 0; a < na; ++a) {
          const double v = backup(model, shaping, s.data(), h.data(), hl, a, q, dist, next,
                                  next_history.data(), rng);
          double& cell = q[idx * na + a];
          delta = std::max(delta, std::fabs(v - cell));
          cell = v;
        }
      }
      if (delta < epsilon_) {
        ++sweeps;
        break;
      }
    }
    std::lock_guard<std::mutex> lock(q_mutex_);
    q_.swap(q);
    return sweeps;
  }

  void model_changed() override {
    if (!parallel_) return;
    std::lock_guard<std::mutex> plan_lock(plan_mutex_);
    converged_ = false;
    position_ = 0;
    delta_ = 0;
    sweeps_ = 0;
  }

  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const override {
    const uint64_t idx = index(state, history, history_length);
    const uint32_t na = spec_.num_actions();
    std::lock_guard<std::mutex> lock(q_mutex_);
    for (uint32_t a = 0; a < na; ++a) values[a] = q_[idx * na + a];
  }

 private:
  ValueIteration(const ValueIteration& o)
      : tx::Planner(o), spec_(o.spec_), host_(o.host_), k_(o.k_), gamma_(o.gamma_), epsilon_(o.epsilon_),
        max_sweeps_(o.max_sweeps_), samples_(o.samples_), parallel_(o.parallel_), disc_(o.disc_),
        histories_(o.histories_), states_(o.states_), q_(o.q_), work_(o.work_), position_(o.position_),
        delta_(o.delta_), sweeps_(o.sweeps_), converged_(o.converged_) {}

  // mode: parallel. Backs up states of the working table from where the last
  // call stopped until the budget ends (a rollout = one state's backup); a
  // finished sweep that changed no value by epsilon (or the max_sweeps-th)
  // publishes the working values and ends the run until the model changes.
  uint64_t plan_in_background(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const tx::Budget& budget,
                              tx::Rng& rng) {
    std::lock_guard<std::mutex> plan_lock(plan_mutex_);
    if (converged_) return 0;
    const tx::RewardShaping shaping(explorer);
    const uint32_t n = spec_.num_features(), na = spec_.num_actions();
    std::vector<double> s(n), dist, next(n);
    std::vector<uint32_t> h(k_), next_history(k_);
    uint64_t done = 0;
    for (;;) {
      if (budget.max_rollouts && done >= budget.max_rollouts) break;
      if (budget.deadline_ns && (done & 63) == 0 && host_.now_ns() >= budget.deadline_ns) break;
      if (budget.stop_requested()) break;
      const uint32_t hl = decode(position_, s.data(), h.data());
      for (uint32_t a = 0; a < na; ++a) {
        const double v = backup(model, shaping, s.data(), h.data(), hl, a, work_, dist, next,
                                next_history.data(), rng);
        double& cell = work_[position_ * na + a];
        delta_ = std::max(delta_, std::fabs(v - cell));
        cell = v;
      }
      ++done;
      if (++position_ < states_) continue;
      position_ = 0;  // a sweep finished
      ++sweeps_;
      const bool finished = delta_ < epsilon_ || sweeps_ >= max_sweeps_;
      delta_ = 0;
      if (finished) {
        std::lock_guard<std::mutex> lock(q_mutex_);
        q_ = work_;
        converged_ = true;
        break;
      }
    }
    return done;
  }

  uint64_t index(const double* s, const uint32_t* h, uint32_t hl) const {
    uint64_t hi = 0;
    const uint64_t na = spec_.actions.size();
    for (uint32_t i = 0; i < k_; ++i) hi = hi * (na + 1) + (i < hl ? h[i] + 1 : 0);
    return disc_.index(s) * histories_ + hi;
  }
  // Representative state and history of a table index; returns the history length.
  uint32_t decode(uint64_t idx, double* s, uint32_t* h) const {
    uint64_t hi = idx % histories_;
    disc_.state(idx / histories_, s);
    const uint64_t na = spec_.actions.size();
    uint32_t hl = k_;
    for (uint32_t i = k_; i-- > 0;) {
      const uint64_t d = hi % (na + 1);
      hi /= (na + 1);
      if (d == 0) hl = i;  // a gap: the history is shorter than i+1
      else h[i] = static_cast<uint32_t>(d - 1);
    }
    return hl;
  }
  double state_value(const std::vector<double>& q, const double* s, const uint32_t* h, uint32_t hl) const {
    const uint32_t na = spec_.num_actions();
    const uint64_t idx = index(s, h, hl);
    double best = q[idx * na];
    for (uint32_t a = 1; a < na; ++a) best = std::max(best, q[idx * na + a]);
    return best;
  }
  double backup(const tx::ModelRef& model, const tx::RewardShaping& shaping, const double* s, const uint32_t* h,
                uint32_t hl, uint32_t a, const std::vector<double>& q, std::vector<double>& dist,
                std::vector<double>& next, uint32_t* h2, tx::Rng& rng) const {
    const uint32_t n = spec_.num_features();
    // History after taking a: a first, then the older ones, cut to k. The
    // ABI sets no bound on k, so h2 has room for k actions, not a fixed few.
    uint32_t hl2 = 0;
    if (k_ > 0) {
      h2[hl2++] = a;
      for (uint32_t i = 0; i < hl && hl2 < k_; ++i) h2[hl2++] = h[i];
    }
    tx::ModelStats stats;
    if (shaping.needs_stats()) stats = model.stats(s, h, hl, a);
    // The planning reward, and whether the explorer ends the trajectory there.
    auto reward = [&](const double* s2, double r, bool& terminal) {
      if (!shaping.active()) return r;
      bool ends = false;
      const double shaped = shaping.reward(&stats, s, h, hl, a, s2, r, terminal, &ends);
      terminal = terminal || ends;
      return shaped;
    };
    uint32_t count = 0;
    if (model.distribution(s, h, hl, a, n, dist, count)) {
      if (count == 0) return 0.0;
      double v = 0;
      for (uint32_t o = 0; o < count; ++o) {
        const double* out = &dist[static_cast<size_t>(o) * (n + 3)];
        bool terminal = out[2] > 0.5;
        const double r = reward(out + 3, out[1], terminal);
        const double future = terminal ? 0.0 : state_value(q, out + 3, h2, hl2);
        v += out[0] * (r + gamma_ * future);
      }
      return v;
    }
    double total = 0;
    uint32_t known = 0;
    for (uint32_t i = 0; i < samples_; ++i) {
      double r = 0;
      bool terminal = false;
      if (!model.sample(s, h, hl, a, rng, next.data(), r, terminal)) continue;
      const double shaped = reward(next.data(), r, terminal);
      total += shaped + (terminal ? 0.0 : gamma_ * state_value(q, next.data(), h2, hl2));
      ++known;
    }
    return known ? total / known : 0.0;
  }

  tx::EnvSpec spec_;
  tx::Host host_;
  uint32_t k_;
  double gamma_ = 0.99, epsilon_ = 1e-4;
  uint32_t max_sweeps_ = 1000, samples_ = 20;
  bool parallel_ = false;
  tx::Discretizer disc_;
  uint64_t histories_ = 1, states_ = 0;
  std::mutex plan_mutex_;
  mutable std::mutex q_mutex_;
  std::vector<double> q_;
  // mode: parallel: the run in progress.
  std::vector<double> work_;
  uint64_t position_ = 0;
  double delta_ = 0;
  uint32_t sweeps_ = 0;
  bool converged_ = false;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(ValueIteration)
