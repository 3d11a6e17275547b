// Model-free temporal-difference learning as a planner that observes the
// real experience (abi.h TX_PLANNER_EXT_OBSERVER): Q-learning (Watkins
// 1989) and SARSA(lambda) with replacing traces (Sutton and Barto 1998,
// Secs. 6.5, 7.5, 8.4), over a table of discretised states or tile coding
// (Sec. 8.3.2), and Dyna-Q's simulated updates from the model (Sec. 9.2)
// in plan(): a fixed number per call, or, timed, as many as fit (RT-Dyna).
// The book compares TEXPLORE with these (Secs. 5.2-5.4, 6.1-6.4).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class QLearning final : public tx::Planner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "q_learning";
    i.version = "1.0.0";
    i.description =
        "Model-free TD learning from the real experience, as a planner: every real experience "
        "reaches it through the planner observer extension (ABI 1.3), and action_values() gives "
        "its Q(s, .), so any explorer acts on it (epsilon_greedy, boltzmann, greedy). "
        "algorithm: q_learning updates Q(s, a) towards r + gamma max_a' Q(s', a') (0 after a "
        "terminal step) at each experience; sarsa is SARSA(lambda) with replacing traces "
        "(Sutton and Barto 1998, Sec. 7.5, Fig. 8.8: the traces of the other actions of the "
        "state are cleared), updating towards r + gamma Q(s', a') once the next action a' is "
        "known (one experience later; an episode cut by a step limit bootstraps from max_a' "
        "Q(s', a') [CHOICE]); traces are cleared at every episode's end. Representation: table "
        "= one value per DISCRETIZE cell (nbins, as tabular_model and uct_planner cut states) "
        "and action; tiles = tile coding (Sec. 8.3.2): `tilings` grids of tiles[j] tiles over each "
        "feature's range, grid t shifted by t / tilings of a tile along every feature, the "
        "step size alpha divided by the number of tilings. Q(s, a) = initial_q + the sum of "
        "the active weights, so initial_q > 0 is optimistic initialisation. dyna_updates N > 0 "
        "is Dyna-Q (Sec. 9.2): each plan() call does N Q-learning updates on simulated "
        "experiences, each from a real (s, a) drawn uniformly from those seen and the model's "
        "sample of its outcome (the book's Dyna: N = 1000); timed (RTMBA or planning_time), "
        "plan() updates until its deadline instead (RT-Dyna), N only bounding a deterministic "
        "call. With null_model (pure Q-learning or SARSA) dyna_updates must be 0. The values are "
        "guarded by one mutex: observe and plan may run on different threads. Needs agent.history "
        "0.";
    i.params = {
        tx::param::string("algorithm", "q_learning", "q_learning or sarsa (SARSA(lambda)).")
            .one_of("q_learning|sarsa"),
        tx::param::real("alpha", "0.3",
                        "Step size (per tiling with tile coding: each weight moves alpha / tilings). "
                        "Unitless, in (0, 1].")
            .range(1e-9, 1),
        tx::param::real("gamma", "-1", "Discount; -1 (default) uses the environment's.").range(-1, 1),
        tx::param::real("lambda", "0",
                        "Trace decay of SARSA(lambda) (algorithm: sarsa); 0 is one-step SARSA. "
                        "q_learning takes none (0).")
            .range(0, 1),
        tx::param::real("initial_q", "0",
                        "Q of a state-action never updated (optimistic when above the returns), "
                        "in return units."),
        tx::param::string("representation", "table", "table (DISCRETIZE cells) or tiles (tile coding).")
            .one_of("table|tiles"),
        tx::param::int_list("nbins", "[10]",
                            "Table cells per feature (one value for all or one per feature), as "
                            "uct_planner's nbins: integer features with at most that many values keep "
                            "one cell per value; 0 = one per integer value.")
            .at_least(0),
        tx::param::uint32("tilings", "8", "Tile coding: the number of offset grids. Count.").range(1, 1024),
        tx::param::int_list("tiles", "[8]",
                            "Tile coding: tiles per feature across its range (one value for all or "
                            "one per feature). Count, >= 1.")
            .at_least(1),
        tx::param::uint32("dyna_updates", "0",
                           "Dyna-Q: simulated updates per plan() call from the model (the book: "
                           "1000); 0 = none (plan() does nothing). Count.")
            .range(0, 100000000),
    };
    return i;
  }

  explicit QLearning(const tx::Context& ctx)
      : env_(ctx.env()), n_(env_.num_features()), A_(env_.num_actions()), host_(ctx.host()) {
    const tx::Params& p = ctx.params();
    if (ctx.history_length() > 0)
      throw tx::InvalidArgument(ctx.instance_name() + ": q_learning needs agent.history 0 (it is " +
                                std::to_string(ctx.history_length()) + ")");
    sarsa_ = p.get_string("algorithm") == "sarsa";
    alpha_ = p.get_real("alpha");
    gamma_ = p.get_real("gamma");
    if (gamma_ < 0) {
      if (gamma_ != -1.0) p.fail("gamma", "expected -1 (the env's discount) or a value in [0, 1]");
      gamma_ = env_.discount;
    }
    lambda_ = p.get_real("lambda");
    if (!sarsa_ && lambda_ > 0) p.fail("lambda", "q_learning takes no traces; use algorithm: sarsa for lambda > 0");
    initial_q_ = p.get_real("initial_q");
    dyna_ = p.get<uint32_t>("dyna_updates");
    tiles_mode_ = p.get_string("representation") == "tiles";
    if (tiles_mode_) {
      tilings_ = p.get<uint32_t>("tilings");
      const std::vector<long long> t = p.get_int_list("tiles");
      if (t.size() != 1 && t.size() != n_)
        p.fail("tiles", "needs 1 or " + std::to_string(n_) + " entries, got " + std::to_string(t.size()));
      uint64_t grid = 1;
      for (uint32_t j = 0; j < n_; ++j) {
        const uint32_t k = static_cast<uint32_t>(t.size() == 1 ? t[0] : t[j]);
        tiles_.push_back(k);
        if (grid > (uint64_t{1} << 40) / (k + 1)) p.fail("tiles", "too many tiles for one grid");
        grid *= k + 1;  // one more: a shifted grid reaches past the range
      }
      grid_size_ = grid;
      step_ = alpha_ / static_cast<double>(tilings_);
    } else {
      try {
        disc_ = tx::Discretizer(env_.features, p.get_int_list("nbins"));
      } catch (const tx::InvalidArgument& e) {
        p.fail("nbins", e.what());
      }
      tilings_ = 1;
      step_ = alpha_;
    }
  }

  std::unique_ptr<tx::Planner> clone() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::unique_ptr<tx::Planner>(new QLearning(*this, 0));
  }

  // Dyna-Q (Sutton and Barto 1998, Fig. 9.4 step (f)).
  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef&, const double*, const uint32_t*, uint32_t,
                const tx::Budget& budget, tx::Rng& rng) override {
    if (dyna_ == 0) return 0;
    const bool timed = budget.deadline_ns != 0;
    const uint64_t limit = budget.max_rollouts ? std::min<uint64_t>(budget.max_rollouts, dyna_) : dyna_;
    std::vector<double> s(n_), next(n_);
    uint64_t done = 0;
    for (;;) {
      if (!timed && done >= limit) break;
      if (timed && host_now() >= budget.deadline_ns) break;
      if (budget.stop_requested()) break;
      uint32_t a = 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (seen_.empty()) break;
        const size_t k = static_cast<size_t>(rng.uniform_int(0, static_cast<int64_t>(seen_.size()) - 1));
        std::copy_n(seen_[k].state.begin(), n_, s.begin());
        a = seen_[k].action;
      }
      double r = 0;
      bool terminal = false;
      if (model.sample(s.data(), nullptr, 0, a, rng, next.data(), r, terminal)) {
        std::lock_guard<std::mutex> lock(mutex_);
        q_update(s.data(), a, r, next.data(), terminal);
      }
      ++done;
      if (timed && done % 64 == 0 && host_now() >= budget.deadline_ns) break;
    }
    return done;
  }

  void action_values(const double* state, const uint32_t*, uint32_t, double* values) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    thread_local std::vector<uint64_t> f;
    features(state, f);
    for (uint32_t a = 0; a < A_; ++a) values[a] = q(f, a);
  }

  void observe(const tx::Experience& x) override {
    std::lock_guard<std::mutex> lock(mutex_);
    remember(x);
    if (!sarsa_) {
      q_update(x.state.data(), x.action, x.reward, x.next_state.data(), x.terminal);
      return;
    }
    // SARSA: the pending step's target needs this step's action.
    if (pending_) {
      features(x.state.data(), scratch_g_);
      sarsa_update(pending_x_, q(scratch_g_, x.action));
    }
    pending_x_ = x;
    pending_ = true;
    if (x.terminal) {
      sarsa_update(pending_x_, 0.0);
      pending_ = false;
      traces_.clear();
    }
  }

  void episode_end() override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sarsa_ && pending_) {  // cut by a step limit: bootstrap from the greedy value
      features(pending_x_.next_state.data(), scratch_g_);
      double best = -HUGE_VAL;
      for (uint32_t a = 0; a < A_; ++a) best = std::max(best, q(scratch_g_, a));
      sarsa_update(pending_x_, best);
    }
    pending_ = false;
    traces_.clear();
  }

 private:
  QLearning(const QLearning& o, int)
      : env_(o.env_), n_(o.n_), A_(o.A_), host_(o.host_), sarsa_(o.sarsa_), tiles_mode_(o.tiles_mode_), alpha_(o.alpha_),
        gamma_(o.gamma_), lambda_(o.lambda_), initial_q_(o.initial_q_), step_(o.step_), dyna_(o.dyna_),
        tilings_(o.tilings_), tiles_(o.tiles_), grid_size_(o.grid_size_), disc_(o.disc_), w_(o.w_),
        traces_(o.traces_), seen_(o.seen_), seen_keys_(o.seen_keys_), pending_(o.pending_),
        pending_x_(o.pending_x_) {}

  uint64_t host_now() const { return host_.now_ns(); }

  // The active features of s (one per tiling; the table's one cell).
  void features(const double* s, std::vector<uint64_t>& f) const {
    f.clear();
    if (!tiles_mode_) {
      f.push_back(disc_.index(s));
      return;
    }
    for (uint32_t t = 0; t < tilings_; ++t) {
      uint64_t idx = 0;
      for (uint32_t j = 0; j < n_; ++j) {
        const tx::Feature& ft = env_.features[j];
        const double span = ft.max > ft.min ? ft.max - ft.min : 1.0;
        const double u = (s[j] - ft.min) / span * tiles_[j] + static_cast<double>(t) / tilings_;
        const int64_t c = std::clamp<int64_t>(static_cast<int64_t>(std::floor(u)), 0, tiles_[j]);
        idx = idx * (tiles_[j] + 1) + static_cast<uint64_t>(c);
      }
      f.push_back(t * grid_size_ + idx);
    }
  }
  uint64_t key(uint64_t feature, uint32_t a) const { return feature * A_ + a; }
  double q(const std::vector<uint64_t>& f, uint32_t a) const {
    double v = initial_q_;
    for (uint64_t x : f) {
      const auto it = w_.find(key(x, a));
      if (it != w_.end()) v += it->second;
    }
    return v;
  }

  // The callers hold mutex_, so the scratch vectors are not shared.
  void q_update(const double* s, uint32_t a, double r, const double* next, bool terminal) {
    std::vector<uint64_t>& f = scratch_f_;
    std::vector<uint64_t>& g = scratch_g_;
    features(s, f);
    double target = r;
    if (!terminal) {
      features(next, g);
      double best = -HUGE_VAL;
      for (uint32_t b = 0; b < A_; ++b) best = std::max(best, q(g, b));
      target += gamma_ * best;
    }
    const double delta = target - q(f, a);
    for (uint64_t x : f) w_[key(x, a)] += step_ * delta;
  }

  // SARSA(lambda) with replacing traces for the pending step x, given
  // Q(s', a') (0 after a terminal step).
  void sarsa_update(const tx::Experience& x, double next_q) {
    std::vector<uint64_t>& f = scratch_f_;
    features(x.state.data(), f);
    const double delta = x.reward + gamma_ * next_q - q(f, x.action);
    for (uint64_t fe : f) {
      for (uint32_t b = 0; b < A_; ++b) traces_.erase(key(fe, b));  // replacing, other actions cleared
      traces_[key(fe, x.action)] = 1.0;
    }
    for (auto it = traces_.begin(); it != traces_.end();) {
      w_[it->first] += step_ * delta * it->second;
      it->second *= gamma_ * lambda_;
      if (it->second < 1e-4) it = traces_.erase(it);
      else ++it;
    }
  }

  void remember(const tx::Experience& x) {
    if (dyna_ == 0) return;
    std::string k(reinterpret_cast<const char*>(x.state.data()), x.state.size() * sizeof(double));
    k.append(reinterpret_cast<const char*>(&x.action), sizeof(x.action));
    if (!seen_keys_.insert(k).second) return;
    seen_.push_back(x);
  }

  tx::EnvSpec env_;
  uint32_t n_, A_;
  tx::Host host_;
  bool sarsa_ = false, tiles_mode_ = false;
  double alpha_ = 0.3, gamma_ = 0.99, lambda_ = 0, initial_q_ = 0, step_ = 0.3;
  uint32_t dyna_ = 0, tilings_ = 1;
  std::vector<uint32_t> tiles_;
  uint64_t grid_size_ = 1;
  tx::Discretizer disc_;
  std::unordered_map<uint64_t, double> w_;       // weight of (feature, action)
  std::unordered_map<uint64_t, double> traces_;  // SARSA(lambda)'s eligibility
  std::vector<tx::Experience> seen_;             // Dyna: the distinct real (s, a)
  std::unordered_set<std::string> seen_keys_;
  bool pending_ = false;
  tx::Experience pending_x_;
  std::vector<uint64_t> scratch_f_, scratch_g_;  // under mutex_
  mutable std::mutex mutex_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(QLearning)
