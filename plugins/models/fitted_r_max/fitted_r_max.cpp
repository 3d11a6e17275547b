// Fitted R-MAX's model (Jong and Stone 2007): an averager over the observed
// transitions near the query. The outcome of (s, a) is each stored
// transition (s_i, a, s'_i) of action a carried over to s, s + (s'_i - s_i),
// weighted by a Gaussian kernel of the distance |s - s_i|; where the kernel
// mass is below `known_mass` the state-action is unknown and predicts R-MAX's
// optimistic absorbing outcome. The book compares it on Mountain Car and
// Cart-Pole (Sec. 5.2.2, Figs. 5.10, 5.12).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class FittedRmax final : public tx::Model {
 public:
  static tx::Info info() {
    return {"fitted_r_max", "1.0.0",
            "Fitted R-MAX's model (Jong and Stone 2007), compared in the book's Sec. 5.2.2 (Figs. "
            "5.10, 5.12): every observed transition is kept, per action; the prediction for (s, a) "
            "is the transitions (s_i, a, s'_i, r_i) of action a with kernel weights w_i = "
            "exp(-|s - s_i|^2 / bandwidth^2), |.| the Euclidean distance over the features scaled "
            "to [0, 1] by the env's ranges, transitions beyond 3 bandwidths weighing 0. Each is an "
            "outcome of probability w_i / sum w: next state s + (s'_i - s_i) (the relative change "
            "carried over, clipped to the ranges), reward r_i, terminal as observed; the "
            "max_outcomes heaviest are kept and renormalised [CHOICE]. When sum w < known_mass the "
            "state-action is unknown: with optimistic (default) it predicts R-MAX's absorbing "
            "outcome (a terminal step worth reward_max / (1 - discount)); otherwise no prediction. "
            "A query costs O(transitions of that action); plan with value_iteration (exact, over "
            "its distribution) or uct_planner. No k-action history.",
            {tx::param::real("bandwidth", "0.05",
                             "Kernel width b in units of the features' ranges (each scaled to [0, 1]).")
                 .at_least(1e-6),
             tx::param::real("known_mass", "1",
                             "Kernel mass (sum of weights; 1 = one transition at distance 0) at which a "
                             "state-action is known.")
                 .at_least(1e-12),
             tx::param::uint32("max_outcomes", "32", "Heaviest transitions kept per prediction. Count.")
                 .range(1, 100000),
             tx::param::boolean("optimistic", "true",
                                "Predict R-MAX's optimistic outcome for unknown state-actions; false = "
                                "no prediction.")}};
  }

  explicit FittedRmax(const tx::Context& ctx)
      : env_(ctx.env()), n_(env_.num_features()), A_(env_.num_actions()) {
    const auto& p = ctx.params();
    if (ctx.history_length() > 0)
      throw tx::InvalidArgument(ctx.instance_name() + ": fitted_r_max takes no action history (agent.history " +
                                std::to_string(ctx.history_length()) + ")");
    bandwidth_ = p.get_real("bandwidth");
    known_mass_ = p.get_real("known_mass");
    max_outcomes_ = p.get<uint32_t>("max_outcomes");
    optimistic_ = p.get_bool("optimistic");
    vmax_ = env_.discount < 1 ? env_.reward_max / (1 - env_.discount) : env_.reward_max;
    data_.resize(A_);
  }

  std::unique_ptr<tx::Model> clone() const override { return std::make_unique<FittedRmax>(*this); }

  void update(const std::vector<tx::Experience>& xs) override {
    for (const auto& x : xs) {
      if (x.action >= A_) throw tx::InvalidArgument("update: action " + std::to_string(x.action) + " out of range");
      const std::string bad = tx::non_finite_part(x, env_);
      if (!bad.empty()) throw tx::InvalidArgument("update: an experience from env '" + env_.name + "' has a non-finite " + bad);
      Transition t;
      t.scaled.resize(n_);
      t.delta.resize(n_);
      for (uint32_t i = 0; i < n_; ++i) {
        t.scaled[i] = scaled(x.state[i], i);
        t.delta[i] = x.next_state[i] - x.state[i];
      }
      t.reward = x.reward;
      t.terminal = x.terminal;
      data_[x.action].push_back(std::move(t));
    }
  }

  bool sample(const double* s, const uint32_t*, uint32_t, uint32_t a, tx::Rng& rng, double* next, double& reward,
              bool& terminal) const override {
    thread_local std::vector<std::pair<double, uint32_t>> w;
    const double mass = neighbours(s, a, w);
    if (mass < known_mass_) {
      if (!optimistic_) return false;
      std::copy_n(s, n_, next);
      reward = vmax_;
      terminal = true;
      return true;
    }
    double u = rng.uniform() * total(w);
    size_t k = 0;
    for (; k + 1 < w.size(); ++k) {
      if (u < w[k].first) break;
      u -= w[k].first;
    }
    write(s, data_[a][w[k].second], next, reward, terminal);
    return true;
  }

  bool distribution(const double* s, const uint32_t*, uint32_t, uint32_t a, std::vector<double>& out) const override {
    std::vector<std::pair<double, uint32_t>> w;
    const double mass = neighbours(s, a, w);
    out.clear();
    if (mass < known_mass_) {
      if (!optimistic_) return true;  // no outcomes: unknown
      out.push_back(1.0);
      out.push_back(vmax_);
      out.push_back(1.0);
      out.insert(out.end(), s, s + n_);
      return true;
    }
    const double sum = total(w);
    std::vector<double> next(n_);
    for (const auto& [weight, i] : w) {
      double r = 0;
      bool term = false;
      write(s, data_[a][i], next.data(), r, term);
      out.push_back(weight / sum);
      out.push_back(r);
      out.push_back(term ? 1.0 : 0.0);
      out.insert(out.end(), next.begin(), next.end());
    }
    return true;
  }

  uint32_t stats_provided() const override { return TX_STATS_VISITS; }
  tx::ModelStats stats(const double* s, const uint32_t*, uint32_t, uint32_t a) const override {
    std::vector<std::pair<double, uint32_t>> w;
    tx::ModelStats st;
    st.visits = neighbours(s, a, w);  // the kernel mass: transitions "seen" here
    return st;
  }

 private:
  struct Transition {
    std::vector<double> scaled, delta;
    double reward = 0;
    bool terminal = false;
  };

  double scaled(double v, uint32_t i) const {
    const tx::Feature& f = env_.features[i];
    return f.max > f.min ? (v - f.min) / (f.max - f.min) : 0.0;
  }
  // The kernel weights of action a's transitions near s, heaviest first and
  // cut to max_outcomes; returns the whole kernel mass.
  double neighbours(const double* s, uint32_t a, std::vector<std::pair<double, uint32_t>>& w) const {
    w.clear();
    if (a >= A_) throw tx::InvalidArgument("action " + std::to_string(a) + " out of range");
    thread_local std::vector<double> x;
    x.resize(n_);
    for (uint32_t i = 0; i < n_; ++i) x[i] = scaled(s[i], i);
    const double cut = 9 * bandwidth_ * bandwidth_;
    double mass = 0;
    const auto& d = data_[a];
    for (uint32_t k = 0; k < d.size(); ++k) {
      double d2 = 0;
      for (uint32_t i = 0; i < n_ && d2 <= cut; ++i) d2 += (x[i] - d[k].scaled[i]) * (x[i] - d[k].scaled[i]);
      if (d2 > cut) continue;
      const double weight = std::exp(-d2 / (bandwidth_ * bandwidth_));
      mass += weight;
      w.push_back({weight, k});
    }
    if (w.size() > max_outcomes_) {
      std::partial_sort(w.begin(), w.begin() + max_outcomes_, w.end(),
                        [](const auto& p, const auto& q) { return p.first > q.first || (p.first == q.first && p.second < q.second); });
      w.resize(max_outcomes_);
    } else {
      std::sort(w.begin(), w.end(),
                [](const auto& p, const auto& q) { return p.first > q.first || (p.first == q.first && p.second < q.second); });
    }
    return mass;
  }
  static double total(const std::vector<std::pair<double, uint32_t>>& w) {
    double t = 0;
    for (const auto& p : w) t += p.first;
    return t;
  }
  void write(const double* s, const Transition& t, double* next, double& reward, bool& terminal) const {
    for (uint32_t i = 0; i < n_; ++i)
      next[i] = std::clamp(s[i] + t.delta[i], env_.features[i].min, env_.features[i].max);
    reward = t.reward;
    terminal = t.terminal;
  }

  tx::EnvSpec env_;
  uint32_t n_, A_;
  double bandwidth_ = 0.05, known_mass_ = 1, vmax_ = 0;
  uint32_t max_outcomes_ = 32;
  bool optimistic_ = true;
  std::vector<std::vector<Transition>> data_;  // per action
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(FittedRmax)
