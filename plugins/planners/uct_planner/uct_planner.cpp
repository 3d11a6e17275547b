// UCT(λ) with k-action histories (book Alg. 3.2, 3.3, in full Alg. A.2):
// rollouts through the model's real-valued states, one value table over
// discretised state-histories shared by every depth, λ-returns, UCB1 action
// choice, and UCT-RESET when the model changes.
//
// plan() may run on many threads at once on one planner (value_table.hpp:
// insert-only, lock-free lookups, a spin lock per record inline with its
// values). A thread works on its own copies of the records it meets: it
// copies a record (under the record's lock) the first time it meets it,
// chooses actions from and applies Alg. A.2's backups to the copies, and
// every share_every rollouts (and at the end of plan()) writes each changed
// record back, once, under its lock. A record nobody else wrote (and no
// UCT-RESET lowered) since the copy takes the copy, which is what the
// per-step algorithm would have left there, so one thread computes exactly
// the per-step algorithm; a record another thread wrote meanwhile gets this
// thread's updates replayed on it (count + 1, Q moved towards the step's
// return), so Q stays an average of returns (adding the copy's changes
// instead would double-count two threads' moves towards the same return).
// Threads so trade a record's cache line once per share, not twice per step.
// UCT-RESET is lazy: model_changed() only advances an epoch, and a record's
// counts are lowered the next time a thread or the act path reads them, so a
// model swap costs O(1); a thread's copies made before it are shared and made
// again. Lowering to a cap is idempotent, so applying several missed resets
// at once equals applying each.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "texplore/sdk.hpp"
#include "value_table.hpp"

namespace {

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
        "state-history); (8) several threads may plan at once: each works on its own copies of "
        "the records it meets and writes them back every share_every rollouts (one thread gives "
        "the same values as the per-step algorithm).";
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
        tx::param::uint32("share_every", "10",
                           "Rollouts after which a planning thread writes its updates to the "
                           "value table the other threads and the act path read (and always at the "
                           "end of plan()). A thread works on its own copies of the records it "
                           "meets in between, so threads do not trade the records' cache lines at "
                           "every step. One thread computes the same values for any setting; "
                           "with several, each sees the others' rollouts up to this many late. "
                           "1 = after every rollout. Count.")
            .range(1, 1000000),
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
        layout_{A_} {
    const tx::Params& p = ctx.params();
    host_ = ctx.host();
    max_depth_ = p.get<uint32_t>("max_depth");
    stats_cache_ = p.get_bool("stats_cache");
    share_every_ = p.get<uint32_t>("share_every");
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
    packer_ = uct::KeyPacker(disc_, A_, k_);
    table_ = uct::ValueTable(packer_.words(), layout_);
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
        share_every_(o.share_every_),
        disc_(o.disc_),
        packer_(o.packer_),
        layout_(o.layout_),
        table_(o.table_, o.packer_.words()),
        reset_epoch_(o.reset_epoch_.load()) {}

  uint64_t plan(const tx::ModelRef& model, const tx::ExplorerRef& explorer, const double* state,
                const uint32_t* history, uint32_t history_length, const tx::Budget& budget,
                tx::Rng& rng) override {
    check_history_actions(history, history_length);
    // An explorer without a bonus or planning reward leaves it absent
    // (abi.h), so the model's statistics are asked for only when used.
    const tx::RewardShaping shaping(explorer);
    uint64_t done = 0;
    ScratchLease lease(packer_.words(), layout_.size());
    Scratch& ro = lease.scratch();
    try {
      while (budget.max_rollouts == 0 || done < budget.max_rollouts) {
        if (budget.deadline_ns != 0 && host_.now_ns() >= budget.deadline_ns) break;
        if (budget.stop_requested()) break;
        search(model, shaping.active() ? &shaping : nullptr, state, history, history_length, rng, ro);
        ++done;
        if (++ro.since_shared >= share_every_) share(ro);
      }
    } catch (...) {
      share(ro);  // the finished rollouts' updates; a failed one made none
      throw;
    }
    share(ro);
    return done;
  }

  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const override {
    check_history_actions(history, history_length);
    KeyBuffer key(packer_.words());
    packer_.pack(disc_, state, history, history_length, key.data());
    const uint64_t hash = uct::hash_key(key.data(), packer_.words());
    const uct::Shard& sh = table_.shard(uct::ValueTable::shard_of(hash));
    const int64_t r = sh.find(key.data(), hash);
    if (r < 0) {
      std::fill_n(values, A_, 0.0);
      return;
    }
    const uint32_t rec = static_cast<uint32_t>(r);
    std::lock_guard<uct::SpinLock> lock(sh.head(rec)->lock);
    std::copy_n(layout_.q(sh.values(rec)), A_, values);
  }

  // UCT-RESET (Alg. A.2 lines 12-23), applied to each record by apply_reset().
  void model_changed() override { reset_epoch_.fetch_add(1, std::memory_order_acq_rel); }

 private:
  // A packed key on the stack for the usual few words.
  class KeyBuffer {
   public:
    explicit KeyBuffer(uint32_t words) {
      if (words > inline_.size()) heap_.resize(words);
    }
    uint64_t* data() { return heap_.empty() ? inline_.data() : heap_.data(); }

   private:
    std::array<uint64_t, 8> inline_;
    std::vector<uint64_t> heap_;
  };

  static constexpr uint32_t kNone = UINT32_MAX;
  // A record this thread met since it last shared its updates: where it
  // lives, what it was when copied, and its updates; its working copy and
  // UCB scores are in Scratch::work and Scratch::scores_of.
  struct Visited {
    uint32_t shard, record;
    uint32_t epoch;  // the record's UCT-RESET epoch when copied
    double visits;   // and its c(s,h): any write raises it, a reset changes the epoch
    uint32_t first_update = kNone, last_update = kNone;  // in Scratch::updates, in order
    uint64_t seen_in = 0;        // first_visit_only: the rollout that last updated it
    bool scores_stale = false;   // the copy changed after its scores were computed
  };
  struct Step {
    uint32_t visited;
    uint32_t action;
    double reward;
    bool first;  // first occurrence of this state-history in the rollout
  };
  // Lines 36-38 applied to one record: the action and the return Q moved
  // towards (line 35), chained per record.
  struct Update {
    uint32_t action;
    double target;
    uint32_t next = kNone;
  };
  // A planning thread's scratch: the rollout's steps, and the records met
  // since the thread last shared its updates, with an open-addressing index
  // over their keys whose slots are valid when their stamp is the current one.
  struct Scratch {
    // Ready for a plan() call of a planner with these sizes; the statistics
    // of the last call's model are dropped.
    void start(uint32_t key_words, uint32_t record_size) {
      words = key_words;
      size = record_size;
      key.resize(words);
      if (slots.empty()) {
        slots.assign(64, 0);
        stamps.assign(64, 0);
      }
      stats.clear();
      forget();
    }
    uint32_t words = 0, size = 0;
    std::vector<Step> steps;
    std::vector<double> s, next;
    std::vector<uint32_t> h;
    std::vector<uint64_t> key;
    uint64_t rollout = 0;        // rollouts searched with this scratch
    uint32_t since_shared = 0;   // rollouts whose updates are not shared yet
    uint32_t epoch = 0;          // UCT-RESET epoch the copies were made in
    std::vector<Visited> visited;
    std::vector<uint64_t> visited_keys, visited_hashes;
    std::vector<double> work, scores_of;
    std::vector<Update> updates;
    std::vector<uint32_t> slots, stamps;
    uint32_t stamp = 1;
    StatsKey stats_key;
    std::unordered_map<StatsKey, tx::ModelStats, StatsKeyHash> stats;
    tx::ModelStats uncached;

    // Drops the copies (after sharing their updates).
    void forget() {
      visited.clear();
      visited_keys.clear();
      visited_hashes.clear();
      work.clear();
      scores_of.clear();
      updates.clear();
      since_shared = 0;
      if (++stamp == 0) {
        std::fill(stamps.begin(), stamps.end(), 0);
        stamp = 1;
      }
    }
    int64_t find(const uint64_t* k, uint64_t hash) const {
      const size_t mask = slots.size() - 1;
      for (size_t i = hash & mask;; i = (i + 1) & mask) {
        if (stamps[i] != stamp) return -1;
        const uint32_t v = slots[i];
        if (visited_hashes[v] == hash &&
            std::equal(k, k + words, visited_keys.data() + size_t{v} * words))
          return v;
      }
    }
    void place(uint32_t v) {
      const size_t mask = slots.size() - 1;
      size_t i = visited_hashes[v] & mask;
      while (stamps[i] == stamp) i = (i + 1) & mask;
      slots[i] = v;
      stamps[i] = stamp;
    }
    void add(const uint64_t* k, uint64_t hash) {
      const uint32_t v = static_cast<uint32_t>(visited_hashes.size());
      visited_hashes.push_back(hash);
      visited_keys.insert(visited_keys.end(), k, k + words);
      if ((size_t{v} + 1) * 2 > slots.size()) {
        slots.assign(slots.size() * 2, 0);
        stamps.assign(stamps.size() * 2, 0);
        stamp = 1;
        for (uint32_t u = 0; u < v; ++u) place(u);
      }
      place(v);
    }
    double* copy(uint32_t v) { return work.data() + size_t{v} * size; }
  };

  // The calling thread's scratch, kept between plan() calls so that a call
  // allocates nothing once the buffers have grown; a nested call on the same
  // thread gets a scratch of its own.
  class ScratchLease {
   public:
    ScratchLease(uint32_t words, uint32_t size) {
      thread_local Scratch cached;
      thread_local bool busy = false;
      if (!busy) {
        busy = true;
        busy_ = &busy;
        ro_ = &cached;
      } else {
        own_ = std::make_unique<Scratch>();
        ro_ = own_.get();
      }
      ro_->start(words, size);
    }
    ~ScratchLease() {
      if (busy_) *busy_ = false;
    }
    ScratchLease(const ScratchLease&) = delete;
    ScratchLease& operator=(const ScratchLease&) = delete;
    Scratch& scratch() { return *ro_; }

   private:
    Scratch* ro_ = nullptr;
    bool* busy_ = nullptr;
    std::unique_ptr<Scratch> own_;
  };

  void check_history_actions(const uint32_t* history, uint32_t history_length) const {
    for (uint32_t j = 0; j < history_length; ++j)
      if (history[j] >= A_)
        throw tx::InvalidArgument("history action " + std::to_string(history[j]) + " at position " +
                                  std::to_string(j) + " is out of range: the environment has " +
                                  std::to_string(A_) + " actions");
  }

  const tx::ModelStats& cached_stats(const tx::ModelRef& model, Scratch& ro, uint32_t a) const {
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

  // Brings one record's counts up to date with UCT-RESET; the caller holds
  // the record's lock.
  void apply_reset(const uct::Shard& sh, uint32_t r) const {
    const uint32_t epoch = static_cast<uint32_t>(reset_epoch_.load(std::memory_order_acquire));
    uct::RecordHead* head = sh.head(r);
    if (head->epoch == epoch) return;
    head->epoch = epoch;
    double* v = sh.values(r);
    uct::Layout::visits(v) = std::min(uct::Layout::visits(v), reset_count_ * static_cast<double>(A_));
    double* c = layout_.count(v);
    for (uint32_t a = 0; a < A_; ++a) c[a] = std::min(c[a], reset_count_);
  }

  // Alg. A.2 line 29 for one record, from the thread's copy.
  void score(Scratch& ro, uint32_t v) const {
    const double* e = ro.copy(v);
    const double visits = uct::Layout::visits(e);
    const double* q = layout_.q(e);
    const double* count = layout_.count(e);
    const double lv = visits > 1.0 ? std::log(visits) : 0.0;
    double* scores = ro.scores_of.data() + size_t{v} * A_;
    for (uint32_t a = 0; a < A_; ++a) scores[a] = q[a] + ucb_c_ * std::sqrt(lv / count[a]);
    ro.visited[v].scores_stale = false;
  }

  // The thread's copy of the record of ro.key, copied (and the record
  // created, as Alg. A.2 lines 3-4) when the thread meets it first since it
  // last shared its updates.
  uint32_t visit(Scratch& ro, uint64_t hash) {
    const int64_t found = ro.find(ro.key.data(), hash);
    if (found >= 0) {
      const uint32_t v = static_cast<uint32_t>(found);
      if (ro.visited[v].scores_stale) score(ro, v);
      return v;
    }
    const uint32_t v = static_cast<uint32_t>(ro.visited.size());
    ro.add(ro.key.data(), hash);
    const uint32_t shard = uct::ValueTable::shard_of(hash);
    uct::Shard& sh = table_.shard(shard);
    ro.work.resize(ro.work.size() + ro.size);
    ro.scores_of.resize(ro.scores_of.size() + A_);
    const uint32_t rec = sh.find_or_insert(ro.key.data(), hash, layout_,
                                           static_cast<uint32_t>(reset_epoch_.load(std::memory_order_acquire)));
    {
      std::lock_guard<uct::SpinLock> lock(sh.head(rec)->lock);
      apply_reset(sh, rec);
      std::copy_n(sh.values(rec), ro.size, ro.copy(v));
      ro.visited.push_back({shard, rec, sh.head(rec)->epoch, uct::Layout::visits(ro.copy(v))});
    }
    score(ro, v);
    return v;
  }

  // Lines 36-38 for one visit: c(s,h) and c(s,h,a) + 1, Q(s,h,a) moved
  // towards the return with the rate of the count before the visit.
  void update(double* e, uint32_t action, double target) const {
    double* q = layout_.q(e);
    double* count = layout_.count(e);
    const double before = count[action];
    uct::Layout::visits(e) += 1;
    count[action] += 1;
    const double alpha = alpha_ > 0 ? alpha_ : alpha_m_ / (before + alpha_m_);
    q[action] += alpha * (target - q[action]);
  }

  // Writes each updated record back and drops the copies: a record as it was
  // copied (same UCT-RESET epoch, same c(s,h)) takes the copy, which is what
  // the per-step updates would have left there, a UCT-RESET still to be
  // applied when it is next read, as it would have been; any other gets the
  // updates replayed on it in order, after its pending UCT-RESET.
  void share(Scratch& ro) {
    for (uint32_t v = 0; v < ro.visited.size(); ++v) {
      const Visited& vis = ro.visited[v];
      if (vis.first_update == kNone) continue;
      uct::Shard& sh = table_.shard(vis.shard);
      std::lock_guard<uct::SpinLock> lock(sh.head(vis.record)->lock);
      double* shared = sh.values(vis.record);
      if (sh.head(vis.record)->epoch == vis.epoch && uct::Layout::visits(shared) == vis.visits) {
        std::copy_n(ro.copy(v), ro.size, shared);
      } else {
        apply_reset(sh, vis.record);
        for (uint32_t i = vis.first_update; i != kNone; i = ro.updates[i].next)
          update(shared, ro.updates[i].action, ro.updates[i].target);
      }
    }
    ro.forget();
  }

  // max_a Q of ro.key's record, 0 if no rollout has met it.
  double best_value(Scratch& ro, uint64_t hash) const {
    const int64_t v = ro.find(ro.key.data(), hash);
    if (v >= 0) {
      const double* q = layout_.q(ro.copy(static_cast<uint32_t>(v)));
      return *std::max_element(q, q + A_);
    }
    const uct::Shard& sh = table_.shard(uct::ValueTable::shard_of(hash));
    const int64_t r = sh.find(ro.key.data(), hash);
    if (r < 0) return 0;
    const uint32_t rec = static_cast<uint32_t>(r);
    std::lock_guard<uct::SpinLock> lock(sh.head(rec)->lock);
    const double* q = layout_.q(sh.values(rec));
    return *std::max_element(q, q + A_);
  }

  uint64_t key_of(Scratch& ro) const {
    packer_.pack(disc_, ro.s.data(), ro.h.data(), static_cast<uint32_t>(ro.h.size()), ro.key.data());
    return uct::hash_key(ro.key.data(), ro.words);
  }

  // One UCT-SEARCH (Alg. A.2 lines 24-40), unrolled: walk forward choosing
  // actions and sampling the model, then apply the updates from the deepest
  // step back to the root, carrying the λ-return.
  void search(const tx::ModelRef& model, const tx::RewardShaping* shaping, const double* state,
              const uint32_t* history, uint32_t history_length, tx::Rng& rng, Scratch& ro) {
    // Copies made before a UCT-RESET are shared and made again after it.
    const uint32_t epoch = static_cast<uint32_t>(reset_epoch_.load(std::memory_order_acquire));
    if (epoch != ro.epoch) {
      share(ro);
      ro.epoch = epoch;
    }
    ++ro.rollout;
    ro.steps.clear();
    ro.s.assign(state, state + n_);
    ro.next.resize(n_);
    ro.h.assign(history, history + history_length);
    bool at_depth_limit = true;
    for (uint32_t d = 0; d < max_depth_; ++d) {
      const uint32_t v = visit(ro, key_of(ro));
      const uint32_t a = tx::argmax_random_tie(ro.scores_of.data() + size_t{v} * A_, A_, rng);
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
      bool first = true;
      if (first_visit_only_) {
        first = ro.visited[v].seen_in != ro.rollout;
        ro.visited[v].seen_in = ro.rollout;
      }
      ro.steps.push_back({v, a, r, first});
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
    if (at_depth_limit && bootstrap_max_q_) ret = best_value(ro, key_of(ro));
    for (size_t i = ro.steps.size(); i-- > 0;) {
      const Step& st = ro.steps[i];
      const double sample_return = st.reward + gamma_ * ret;  // line 35
      if (!st.first) {  // a repeat within this rollout: left to its first occurrence
        ret = sample_return;
        continue;
      }
      Visited& vis = ro.visited[st.visited];
      const uint32_t u = static_cast<uint32_t>(ro.updates.size());
      ro.updates.push_back({st.action, sample_return});
      if (vis.last_update == kNone) vis.first_update = u;
      else ro.updates[vis.last_update].next = u;
      vis.last_update = u;
      vis.scores_stale = true;
      double* e = ro.copy(st.visited);
      update(e, st.action, sample_return);  // lines 36-38
      const double* q = layout_.q(e);
      const double best = *std::max_element(q, q + A_);
      ret = lambda_ * sample_return + (1.0 - lambda_) * best;  // line 39
    }
  }

  tx::EnvSpec env_;
  uint32_t n_, A_, k_;
  tx::Host host_;
  uint32_t max_depth_ = 200;
  double lambda_ = 0.05, gamma_ = 0.99, reset_count_ = 10, alpha_ = 0, alpha_m_ = 10, ucb_c_ = 0;
  bool bootstrap_max_q_ = false, first_visit_only_ = false, stats_cache_ = true;
  uint32_t share_every_ = 10;
  tx::Discretizer disc_;
  uct::KeyPacker packer_;
  uct::Layout layout_;
  uct::ValueTable table_;
  std::atomic<uint64_t> reset_epoch_{0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(UctPlanner)
