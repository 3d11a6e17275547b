// UCT(λ) with k-action histories (book Alg. 3.2, 3.3, in full Alg. A.2):
// rollouts through the model's real-valued states, one value table over
// discretised state-histories shared by every depth, λ-returns, UCB1 action
// choice, and UCT-RESET when the model changes. plan() may run on many
// threads at once on one planner: the table is a sharded hash map, each shard
// behind its own mutex, held only to read or write one entry. UCT-RESET is
// lazy: model_changed() only advances an epoch, and an entry's counts are
// lowered the next time its counts are read, so a model swap costs O(1)
// instead of a walk over the whole table under its locks (the walk delayed
// the act thread's value lookups on large tables). Lowering to a cap is
// idempotent, so applying several missed resets at once equals applying each.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

// DISCRETIZE(s) followed by the history (its length first, so that a short
// history at the start of life is its own state-history).
using Key = std::vector<int32_t>;

struct KeyHash {
  size_t operator()(const Key& k) const noexcept {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ k.size();
    for (int32_t v : k) {
      uint64_t x = h + static_cast<uint32_t>(v);
      h = tx::splitmix64(x);
    }
    return static_cast<size_t>(h);
  }
};

// Q(s,h,.), c(s,h,.) and c(s,h) of Alg. A.2 for one state-history.
struct Entry {
  std::vector<double> q, count;  // count starts at 1 (Alg. A.2 line 3)
  double visits = 0;             // c(s, h), starts at 0 (line 4)
  uint64_t reset_epoch = 0;      // the last UCT-RESET applied to the counts
};

constexpr size_t kShards = 256;

// The model's statistics of one exact (s, h, a) during one plan() call. The
// model passed to plan() does not change during the call and stats() is
// [const] and draws nothing, so a repeated (s, h, a) has the same answer;
// on a discrete domain a rollout revisits the same few state-actions, and
// a forest's disagreement (Eq. 19, every ordered pair of members) costs
// more than the model sample itself.
using StatsKey = std::vector<uint64_t>;
struct StatsKeyHash {
  size_t operator()(const StatsKey& k) const noexcept {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ k.size();
    for (uint64_t v : k) {
      uint64_t x = h ^ v;
      h = tx::splitmix64(x);
    }
    return static_cast<size_t>(h);
  }
};
// Bounds the cache on a continuous domain, where exact states rarely repeat.
constexpr size_t kMaxCachedStats = size_t{1} << 16;

struct Shard {
  mutable std::mutex mutex;
  std::unordered_map<Key, Entry, KeyHash> map;
};

class UctPlanner final : public tx::Planner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "uct_planner";
    i.version = "1.0.0";
    i.description =
        "UCT(λ) (book Alg. 3.2/3.3, complete as Alg. A.2): rollouts from (s, h) through the "
        "model's real-valued states, values Q(s_disc, h, a), counts c(s_disc, h, a) "
        "(initially 1) and c(s_disc, h) (initially 0) kept in one table for all depths, actions "
        "chosen by Q + 2 (rmax - rmin)/(1 - gamma) sqrt(log c(s,h) / c(s,h,a)) with random "
        "ties (Alg. 3.2 line 29; rmin/rmax are the env's one-step reward bounds), values "
        "updated towards the λ-return of Alg. A.2 line 39, and UCT-RESET lowering every count "
        "to reset_count (c(s,h) to reset_count * |A|) whenever model_changed() is called. "
        "Where the book is silent the 2015 code's facts are used (the book gives none of "
        "maxDepth, resetCount and the learning rate): max_depth 200, "
        "reset_count 10 (the code's MIN_VISITS), and the learning rate alpha = m / (c(s,h,a) + "
        "m) with c counted before this visit and m = alpha_pseudo_count = 10 (the code's "
        "10 / (c + 10)); m = 1 gives a plain running average; a fixed alpha > 0 replaces the "
        "schedule. Two code variants that differ from the book's pseudo-code are offered as "
        "parameters, off by default: max_depth_value: max_q (the code bootstraps from max_a "
        "Q at the depth limit instead of the book's 0) and first_visit_only (the code updates "
        "a state-history only at its first occurrence in a rollout, so that a rollout that "
        "stays in one cell does not update it once per step). Other choices: (1) the initial "
        "Q is 0 exactly (the code adds U(0, 0.01) noise; ties are broken at random instead, "
        "tx::argmax_random_tie); (2) while log c(s,h) <= 0 the "
        "bonus is 0 (pure greedy with random ties); with gamma = 1 the return range is "
        "(rmax - rmin) * max_depth; (3) DISCRETIZE is the SDK's tx::Discretizer, shared with "
        "tabular_model and value_iteration: a continuous feature is cut into nbins equal bins "
        "of the env's [min, max] (values outside go to the end bins); an integer feature keeps "
        "one cell per integer value when it has at most nbins values or its entry is 0; (4) a predicted terminal "
        "ends the rollout and contributes 0 after it, and so does reaching max_depth (line 26) "
        "unless max_depth_value is max_q; "
        "an unknown model prediction (the model cannot predict yet) ends the rollout there as if "
        "max_depth had been reached, and the step that could not be predicted is not updated; "
        "(5) plan() does not call UCT-RESET itself (Alg. A.2 line 7 belongs to the sequential "
        "architecture); the caller calls model_changed() when it swaps in a new model "
        "(Alg. A.1 line 18); (6) an explorer with a planning reward (org.texplore.explorer."
        "planning_reward) sets the reward of every simulated step, task_weight * the sampled "
        "reward + its intrinsic reward, given the step and, when it asks for them, the model's "
        "stats of (s, h, a); an explorer with only a planning bonus gets the stats of every "
        "simulated (s, h, a) and its bonus is added to the sampled reward; what an explorer "
        "offers is probed once per plan() call; the stats of an exact (s, h, a) are asked for once "
        "per plan() call and reused for its other rollouts (stats_cache), since the model does "
        "not change during a call and stats() is [const] and draws nothing; (7) the table grows without bound (one entry per visited "
        "state-history).";
    i.features = {TX_FEATURE_PLANNER_PLANNING_REWARD};
    i.params = {
        tx::param::uint32("max_depth", "200",
                           "maxDepth of Alg. A.2: the longest rollout, in steps (code default "
                           "200; the book gives none).")
            .range(1, 1000000),
        tx::param::real("lambda", "0.05",
                        "λ of the λ-returns (Alg. A.2 line 39); 0 bootstraps from max Q, 1 is "
                        "the Monte-Carlo return (book Section 5.1.1: 0.05).")
            .range(0, 1),
        tx::param::real("gamma", "-1",
                        "Discount factor; -1 (default) uses the environment's discount.")
            .range(-1, 1),
        tx::param::uint32("reset_count", "10",
                           "resetCount of UCT-RESET: counts c(s,h,a) above it are lowered to it, "
                           "c(s,h) to reset_count * |A| (the book: 'a small non-zero value'; "
                           "the code: 10). Count.")
            .at_least(1),
        tx::param::real("alpha", "0",
                        "Fixed learning rate of the value update (Alg. A.2 line 38); 0 "
                        "(default) uses the schedule alpha_pseudo_count / (c(s,h,a) + "
                        "alpha_pseudo_count).")
            .range(0, 1),
        tx::param::real("alpha_pseudo_count", "10",
                        "m of the learning-rate schedule m / (c(s,h,a) + m), c counted before "
                        "the visit: 10 is the code's rate, 1 a running average. Count, > 0.")
            .at_least(0.001),
        tx::param::string("max_depth_value", "zero",
                          "Value of the state reached at max_depth: zero (book Alg. A.2 line 26) "
                          "or max_q (the code: max_a Q of that state-history, 0 if unseen).")
            .one_of("zero|max_q"),
        tx::param::boolean("first_visit_only", "false",
                           "Update a state-history only at its first occurrence in a rollout "
                           "(the code); false updates every occurrence, as the book's "
                           "recursion does."),
        tx::param::int_list("nbins", "[10]",
                            "nBins of DISCRETIZE: one value for every feature or one per feature. "
                            "Integer features with at most that many values keep one cell per "
                            "value; 0 = one cell per integer value (integer features only).")
            .at_least(0),
        tx::param::boolean("stats_cache", "true",
                           "Ask the model for the stats of an exact (s, h, a) once per plan() call "
                           "and reuse them (at most 65536 kept; results are identical, the cost of a "
                           "simulated step for an explorer that reads stats falls by about 10x on "
                           "discrete domains). false asks at every simulated step."),
    };
    return i;
  }

  explicit UctPlanner(const tx::Context& ctx)
      : env_(ctx.env()),
        n_(env_.num_features()),
        A_(env_.num_actions()),
        k_(ctx.history_length()),
        shards_(std::make_unique<std::array<Shard, kShards>>()) {
    const tx::Params& p = ctx.params();
    host_ = ctx.host();
    max_depth_ = p.get<uint32_t>("max_depth");
    stats_cache_ = p.get_bool("stats_cache");
    lambda_ = p.get_real("lambda");
    gamma_ = p.get_real("gamma");
    if (gamma_ < 0) {
      if (gamma_ != -1.0) p.fail("gamma", "expected -1 (the env's discount) or a value in [0, 1]");
      gamma_ = env_.discount;
      if (gamma_ < 0 || gamma_ > 1)
        p.fail("gamma", "the environment's discount " + std::to_string(gamma_) +
                            " is outside [0, 1]; give gamma explicitly");
    }
    reset_count_ = static_cast<double>(p.get<uint32_t>("reset_count"));
    alpha_ = p.get_real("alpha");
    alpha_m_ = p.get_real("alpha_pseudo_count");
    bootstrap_max_q_ = p.get_string("max_depth_value") == "max_q";
    first_visit_only_ = p.get_bool("first_visit_only");
    if (A_ == 0) throw tx::InvalidArgument(ctx.instance_name() + ": the environment has no actions");
    try {
      disc_ = tx::Discretizer(env_.features, p.get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      p.fail("nbins", e.what());
    }
    const double range = env_.reward_max - env_.reward_min;
    const double horizon = gamma_ < 1.0 ? 1.0 / (1.0 - gamma_) : static_cast<double>(max_depth_);
    ucb_c_ = 2.0 * std::max(0.0, range) * horizon;  // Alg. 3.2 line 29
  }

  UctPlanner(const UctPlanner& o)
      : env_(o.env_),
        n_(o.n_),
        A_(o.A_),
        k_(o.k_),
        host_(o.host_),
        max_depth_(o.max_depth_),
        lambda_(o.lambda_),
        gamma_(o.gamma_),
        reset_count_(o.reset_count_),
        alpha_(o.alpha_),
        alpha_m_(o.alpha_m_),
        ucb_c_(o.ucb_c_),
        bootstrap_max_q_(o.bootstrap_max_q_),
        first_visit_only_(o.first_visit_only_),
        stats_cache_(o.stats_cache_),
        disc_(o.disc_),
        shards_(std::make_unique<std::array<Shard, kShards>>()),
        reset_epoch_(o.reset_epoch_.load()) {
    for (size_t i = 0; i < kShards; ++i) {
      std::lock_guard<std::mutex> lock((*o.shards_)[i].mutex);
      (*shards_)[i].map = (*o.shards_)[i].map;
    }
  }

  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const double* state,
                const uint32_t* history, uint32_t history_length, const tx::Budget& budget,
                tx::Rng& rng) override {
    // An explorer without a bonus or planning reward leaves it absent
    // (abi.h), so the model's statistics are asked for only when used.
    const tx::RewardShaping shaping(explorer);
    uint64_t done = 0;
    Rollout ro;
    while (budget.max_rollouts == 0 || done < budget.max_rollouts) {
      if (budget.deadline_ns != 0 && host_.now_ns() >= budget.deadline_ns) break;
      if (budget.stop_requested()) break;
      search(model, shaping.active() ? &shaping : nullptr, state, history, history_length, rng, ro);
      ++done;
    }
    return done;
  }

  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const override {
    thread_local Key key;
    make_key(state, history, history_length, key);
    Shard& sh = shard_of(key);
    std::lock_guard<std::mutex> lock(sh.mutex);
    auto it = sh.map.find(key);
    if (it == sh.map.end()) std::fill_n(values, A_, 0.0);
    else std::copy_n(it->second.q.data(), A_, values);
  }

  // UCT-RESET (Alg. A.2 lines 12-23), applied to each entry by apply_reset().
  void model_changed() override { reset_epoch_.fetch_add(1, std::memory_order_acq_rel); }

 private:
  struct Step {
    Entry* entry;
    Shard* shard;
    uint32_t action;
    double reward;
    bool first;  // first occurrence of this state-history in the rollout
  };
  // Per-call scratch, reused across the rollouts of one plan() call.
  struct Rollout {
    std::vector<Step> steps;
    std::vector<double> s, next, scores;
    std::vector<uint32_t> h;
    std::unordered_set<const Entry*> seen;
    Key key;
    StatsKey stats_key;
    std::unordered_map<StatsKey, tx::ModelStats, StatsKeyHash> stats;
    tx::ModelStats uncached;
  };

  const tx::ModelStats& cached_stats(const tx::ModelRef& model, Rollout& ro, uint32_t a) const {
    const uint32_t hl = static_cast<uint32_t>(ro.h.size());
    if (!stats_cache_) {
      ro.uncached = model.stats(ro.s.data(), ro.h.data(), hl, a);
      return ro.uncached;
    }
    StatsKey& k = ro.stats_key;
    k.resize(n_ + hl + 1);
    for (uint32_t i = 0; i < n_; ++i) std::memcpy(&k[i], &ro.s[i], sizeof(double));
    for (uint32_t j = 0; j < hl; ++j) k[n_ + j] = ro.h[j];
    k[n_ + hl] = (uint64_t{1} << 32) | a;  // above any history entry: ends the history
    auto it = ro.stats.find(k);
    if (it != ro.stats.end()) return it->second;
    if (ro.stats.size() >= kMaxCachedStats) ro.stats.clear();
    return ro.stats.emplace(k, model.stats(ro.s.data(), ro.h.data(), hl, a)).first->second;
  }

  Shard& shard_of(const Key& key) const { return (*shards_)[KeyHash{}(key) % kShards]; }

  // Brings one entry's counts up to date with UCT-RESET; the caller holds the
  // entry's shard lock.
  void apply_reset(Entry& e) const {
    const uint64_t epoch = reset_epoch_.load(std::memory_order_acquire);
    if (e.reset_epoch == epoch) return;
    e.reset_epoch = epoch;
    e.visits = std::min(e.visits, reset_count_ * static_cast<double>(A_));
    for (double& c : e.count) c = std::min(c, reset_count_);
  }

  void make_key(const double* s, const uint32_t* h, uint32_t hl, Key& key) const {
    key.resize(n_ + 1 + hl);
    for (uint32_t i = 0; i < n_; ++i) key[i] = static_cast<int32_t>(disc_.cell(i, s[i]));
    key[n_] = static_cast<int32_t>(hl);
    for (uint32_t j = 0; j < hl; ++j) key[n_ + 1 + j] = static_cast<int32_t>(h[j]);
  }

  // Finds or creates the entry; entries are never erased, so the pointer
  // stays valid (unordered_map nodes do not move on rehash).
  Entry* entry_for(const Key& key, Shard*& shard_out) {
    Shard& sh = shard_of(key);
    shard_out = &sh;
    std::lock_guard<std::mutex> lock(sh.mutex);
    auto it = sh.map.find(key);
    if (it == sh.map.end()) {
      Entry e;
      e.q.assign(A_, 0.0);
      e.count.assign(A_, 1.0);
      e.reset_epoch = reset_epoch_.load(std::memory_order_acquire);
      it = sh.map.emplace(key, std::move(e)).first;
    }
    return &it->second;
  }

  // One UCT-SEARCH (Alg. A.2 lines 24-40), unrolled: walk forward choosing
  // actions and sampling the model, then apply the updates from the deepest
  // step back to the root, carrying the λ-return.
  void search(const tx::ModelRef& model, const tx::RewardShaping* shaping, const double* state,
              const uint32_t* history, uint32_t history_length, tx::Rng& rng, Rollout& ro) {
    ro.steps.clear();
    ro.s.assign(state, state + n_);
    ro.next.resize(n_);
    ro.h.assign(history, history + history_length);
    ro.scores.resize(A_);
    if (first_visit_only_) ro.seen.clear();
    bool at_depth_limit = true;
    for (uint32_t d = 0; d < max_depth_; ++d) {
      make_key(ro.s.data(), ro.h.data(), static_cast<uint32_t>(ro.h.size()), ro.key);
      Shard* sh = nullptr;
      Entry* e = entry_for(ro.key, sh);
      {
        std::lock_guard<std::mutex> lock(sh->mutex);
        apply_reset(*e);
        const double lv = e->visits > 1.0 ? std::log(e->visits) : 0.0;
        for (uint32_t a = 0; a < A_; ++a)  // Alg. A.2 line 29
          ro.scores[a] = e->q[a] + ucb_c_ * std::sqrt(lv / e->count[a]);
      }
      const uint32_t a = tx::argmax_random_tie(ro.scores.data(), A_, rng);
      double r = 0;
      bool terminal = false;
      if (!model.sample(ro.s.data(), ro.h.data(), static_cast<uint32_t>(ro.h.size()), a, rng,
                        ro.next.data(), r, terminal)) {
        at_depth_limit = false;  // unknown prediction: the rollout ends here, value 0
        break;
      }
      if (shaping) {
        const uint32_t hl = static_cast<uint32_t>(ro.h.size());
        static const tx::ModelStats kNoStats{};
        const tx::ModelStats& st = shaping->needs_stats() ? cached_stats(model, ro, a) : kNoStats;
        bool ends = false;
        r = shaping->reward(&st, ro.s.data(), ro.h.data(), hl, a, ro.next.data(), r, terminal, &ends);
        terminal = terminal || ends;
      }
      const bool first = !first_visit_only_ || ro.seen.insert(e).second;
      ro.steps.push_back({e, sh, a, r, first});
      if (k_ > 0) {  // Alg. A.2 lines 31-34
        ro.h.insert(ro.h.begin(), a);
        if (ro.h.size() > k_) ro.h.pop_back();
      }
      if (terminal) {
        at_depth_limit = false;
        break;
      }
      ro.s.swap(ro.next);
    }
    // Value after the last step: 0 after a terminal or an unknown prediction;
    // at max_depth 0 (line 26) or, as the code does, max_a Q there.
    double ret = 0;
    if (at_depth_limit && bootstrap_max_q_) {
      make_key(ro.s.data(), ro.h.data(), static_cast<uint32_t>(ro.h.size()), ro.key);
      Shard& sh = shard_of(ro.key);
      std::lock_guard<std::mutex> lock(sh.mutex);
      auto it = sh.map.find(ro.key);
      if (it != sh.map.end()) ret = *std::max_element(it->second.q.begin(), it->second.q.end());
    }
    for (size_t i = ro.steps.size(); i-- > 0;) {
      const Step& st = ro.steps[i];
      const double sample_return = st.reward + gamma_ * ret;  // line 35
      if (!st.first) {  // a repeat within this rollout: left to its first occurrence
        ret = sample_return;
        continue;
      }
      std::lock_guard<std::mutex> lock(st.shard->mutex);
      Entry& e = *st.entry;
      apply_reset(e);
      const double before = e.count[st.action];
      e.visits += 1;  // lines 36-37
      e.count[st.action] += 1;
      const double alpha = alpha_ > 0 ? alpha_ : alpha_m_ / (before + alpha_m_);
      e.q[st.action] += alpha * (sample_return - e.q[st.action]);  // line 38
      const double best = *std::max_element(e.q.begin(), e.q.end());
      ret = lambda_ * sample_return + (1.0 - lambda_) * best;  // line 39
    }
  }

  tx::EnvSpec env_;
  uint32_t n_, A_, k_;
  tx::Host host_;
  uint32_t max_depth_ = 200;
  double lambda_ = 0.05, gamma_ = 0.99, reset_count_ = 10, alpha_ = 0, alpha_m_ = 10, ucb_c_ = 0;
  bool bootstrap_max_q_ = false, first_visit_only_ = false, stats_cache_ = true;
  tx::Discretizer disc_;
  std::unique_ptr<std::array<Shard, kShards>> shards_;
  std::atomic<uint64_t> reset_epoch_{0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(UctPlanner)
