// A sparse Dirichlet posterior over the transitions of a discretized domain,
// the model of the full Bayesian methods the book compares TEXPLORE with
// (§5.1.1-5.1.2): Bayesian DP (Strens 2000) plans on one model sampled from
// the posterior, BOSS (Asmuth et al. 2009) on the optimistic merge of K
// sampled models, resampled whenever a state-action reaches B visits. The
// samples are this model's members (org.texplore.model.members), so
// Bayesian DP is this model with the bayesian_dp_like explorer and BOSS
// this model with boss_like (presets bayesian_dp.yaml and boss.yaml).
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

// One outcome seen from a state-action: the next cell and whether the
// transition ended the episode.
struct Outcome {
  uint64_t cell = 0;
  bool terminal = false;
  uint32_t count = 0;
};

struct Counts {
  uint32_t count = 0;
  double reward_sum = 0;
  std::vector<Outcome> outcomes;  // in order of first arrival
};

// A state-action's counts now and, for BOSS's resampling (B > 0), as they
// were at the last resampling: members are drawn from those, so a sampled
// model stays fixed until the next resampling.
struct Pair {
  Counts now, frozen;
  uint64_t frozen_epoch = 0;  // frozen holds the counts at this resampling
};

// A cell of the support: the mean of the states observed in it.
struct Place {
  std::vector<double> sum;
  uint32_t count = 0;
};

// Gamma(shape, 1) by Marsaglia and Tsang (2000); shape < 1 through
// Gamma(shape + 1) * U^(1/shape).
double gamma_draw(double shape, tx::Rng& rng) {
  double boost = 1.0;
  if (shape < 1.0) {
    double u = rng.uniform();
    while (u <= 0.0) u = rng.uniform();
    boost = std::pow(u, 1.0 / shape);
    shape += 1.0;
  }
  const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x, v;
    do {
      x = rng.normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = rng.uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v * boost;
    if (u > 0.0 && std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v * boost;
  }
}

class DirichletModel final : public tx::Model {
 public:
  explicit DirichletModel(const tx::Context& ctx)
      : spec_(ctx.env()),
        k_(ctx.history_length()),
        seed_(ctx.seed()),
        instance_(ctx.instance_name().empty() ? "dirichlet_model" : ctx.instance_name()) {
    const tx::Params& p = ctx.params();
    members_ = p.get<uint32_t>("members");
    outcome_prior_ = p.get_real("outcome_prior");
    novel_mass_ = p.get_real("novel_mass");
    resample_visits_ = p.get<uint32_t>("resample_visits");
    max_outcomes_ = p.get<uint32_t>("max_outcomes");
    reward_prior_weight_ = p.get_real("reward_prior_weight");
    try {
      disc_ = tx::Discretizer(spec_.features, p.get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      p.fail("nbins", std::string(e.what()) +
                          " (a Dirichlet prior is over the cells of a discretized domain: give nbins > 0 "
                          "for every continuous feature)");
    }
    keys_ = tx::StateActionKeys(disc_, static_cast<uint32_t>(spec_.actions.size()), k_);
    if (!keys_.fit())
      p.fail("nbins", "the cells x action histories x actions exceed 2^64; use fewer bins or a shorter history");
  }

  static tx::Info info() {
    tx::Info i;
    i.name = "dirichlet_model";
    i.version = "1.0.0";
    i.description =
        "Sparse Dirichlet posterior over the transitions of the discretized domain, the model of "
        "the full Bayesian DP (Strens 2000) and BOSS (Asmuth et al. 2009) that the book compares "
        "TEXPLORE with (§5.1.1-5.1.2). Per discretized state, k-action history and action it "
        "counts the outcomes seen (next cell and terminal flag). The posterior over that "
        "state-action's next outcome is a Dirichlet with outcome_prior added to the count of every "
        "outcome seen from it and a category for outcomes not seen from it, of weight novel_mass, "
        "whose next cell is uniform over the support (every cell observed so far as a state or next "
        "state; a cell is reported at the mean of the states observed in it) [CHOICE: a sparse "
        "prior in the spirit of Friedman and Singer 1999, that puts mass only on observed cells; the "
        "book gives no parameters]. A state-action never tried therefore jumps to a random known "
        "cell. Members (org.texplore.model.members) are models drawn from the posterior: member j's "
        "probabilities at a state-action are a Dirichlet draw seeded by the model's seed, j, the "
        "state-action and its resampling tag, so they stay fixed between resamplings. "
        "resample_visits = B > 0 resamples every member when any state-action reaches B visits "
        "(BOSS), and until then members are drawn from the counts the last resampling saw (a "
        "sampled model stays fixed; novel outcomes go to the current support); 0 resamples a state-action's draws whenever its counts change (each member then "
        "reflects the current posterior, as Bayesian DP's sample at an episode start does). "
        "sample() without a member draws from the posterior predictive (the Dirichlet's mean). "
        "Rewards: a state-action's mean reward with reward_prior_weight pseudo-observations of the "
        "env's reward maximum (untried rewards are optimistic) [CHOICE]; "
        "terminal: the sampled outcome's flag. distribution() offers the posterior predictive "
        "exactly, each cell of the support an outcome, up to max_outcomes outcomes. It does not "
        "generalize across cells, which is the book's point (Fig. 5.6). Before any update it "
        "predicts nothing (unknown).";
    i.params = {
        tx::param::int_list("nbins", "[0]",
                            "Cells per feature of the discretized domain: one value for every feature or "
                            "one per feature; 0 = one cell per integer value (integer features only, so a "
                            "continuous feature needs a positive count).")
            .at_least(0),
        tx::param::uint32("members", "5",
                           "K: models drawn from the posterior, the members that bayesian_dp_like picks "
                           "one of per episode and boss_like merges optimistically. Count.")
            .range(1, 1000000),
        tx::param::real("outcome_prior", "1",
                        "Dirichlet concentration added to the count of each outcome seen from a "
                        "state-action. Pseudo-count, > 0.")
            .at_least(1e-9),
        tx::param::real("novel_mass", "1",
                        "Dirichlet concentration of the outcomes not seen from a state-action (a "
                        "uniform jump to a known cell). Pseudo-count, > 0.")
            .at_least(1e-9),
        tx::param::uint32("resample_visits", "0",
                           "B of BOSS: resample every member when any state-action reaches B visits; 0 = "
                           "resample a state-action's draws whenever its counts change. Count.")
            .at_least(0),
        tx::param::real("reward_prior_weight", "1",
                        "Pseudo-observations of the env's reward maximum in each state-action's reward "
                        "mean (optimism about untried rewards); 0 = the sample mean, and the maximum "
                        "for a state-action never tried. Pseudo-count, >= 0.")
            .at_least(0),
        tx::param::uint32("max_outcomes", "4096",
                           "Largest support for which distribution() is offered (value iteration); above "
                           "it only sampling planners can plan. Count.")
            .at_least(1),
    };
    return i;
  }

  void update(const std::vector<tx::Experience>& experiences) override {
    tx::check_finite_experiences(experiences, spec_, instance_);
    for (const auto& e : experiences) {
      observe_place(e.state.data());
      const uint64_t next = observe_place(e.next_state.data());
      const uint64_t k = key(e.state.data(), e.history.data(), static_cast<uint32_t>(e.history.size()), e.action);
      auto [at, fresh] = table_.try_emplace(k);
      Pair& pr = at->second;
      // The first update since a resampling keeps the counts the resampling saw.
      if (fresh) pr.frozen_epoch = epoch_;
      else if (pr.frozen_epoch != epoch_) pr.frozen = pr.now, pr.frozen_epoch = epoch_;
      Counts& c = pr.now;
      ++c.count;
      c.reward_sum += e.reward;
      auto it = std::find_if(c.outcomes.begin(), c.outcomes.end(),
                             [&](const Outcome& o) { return o.cell == next && o.terminal == e.terminal; });
      if (it == c.outcomes.end()) c.outcomes.push_back({next, e.terminal, 1});
      else ++it->count;
      if (resample_visits_ > 0 && c.count == resample_visits_) ++epoch_;  // BOSS: resample all K
    }
  }

  bool sample(const double* state, const uint32_t* history, uint32_t history_length, uint32_t action,
              tx::Rng& rng, double* next_state, double& reward, bool& terminal) const override {
    if (support_.empty()) return false;
    const Counts* pr = now(key(state, history, history_length, action));
    // The posterior predictive: each seen outcome (count + prior), the rest novel.
    thread_local std::vector<double> weights;
    weights.clear();
    double total = novel_mass_;
    if (pr)
      for (const Outcome& o : pr->outcomes) {
        weights.push_back(o.count + outcome_prior_);
        total += weights.back();
      }
    write(pr, pick(pr, weights.data(), total, rng), rng, next_state, reward, terminal);
    return true;
  }

  uint32_t num_members() const override { return members_; }

  bool sample_member(uint32_t member, const double* state, const uint32_t* history, uint32_t history_length,
                     uint32_t action, tx::Rng& rng, double* next_state, double& reward,
                     bool& terminal) const override {
    if (member >= members_)
      throw tx::InvalidArgument(instance_ + ": member " + std::to_string(member) + " of " +
                                std::to_string(members_));
    if (support_.empty()) return false;
    const uint64_t k = key(state, history, history_length, action);
    // Member `member`'s probabilities here: one Dirichlet draw, the same
    // for every call until the state-action is resampled.
    const Counts* pr = resample_visits_ > 0 ? at_resampling(k) : now(k);
    const uint64_t tag = resample_visits_ > 0 ? epoch_ : (pr ? pr->count : 0);
    tx::Rng draw(tx::derive_seed(tx::derive_seed(seed_, member), k), tag);
    thread_local std::vector<double> weights;
    weights.clear();
    double total = 0;
    if (pr)
      for (const Outcome& o : pr->outcomes) {
        weights.push_back(gamma_draw(o.count + outcome_prior_, draw));
        total += weights.back();
      }
    total += gamma_draw(novel_mass_, draw);
    write(pr, pick(pr, weights.data(), total, rng), rng, next_state, reward, terminal);
    return true;
  }

  bool distribution(const double* state, const uint32_t* history, uint32_t history_length, uint32_t action,
                    std::vector<double>& out) const override {
    if (support_.empty()) return true;  // no outcomes: unknown
    if (support_.size() > max_outcomes_) return false;
    const size_t n = spec_.features.size();
    const Counts* pr = now(key(state, history, history_length, action));
    const double r = mean_reward(pr);
    double total = novel_mass_;
    if (pr)
      for (const Outcome& o : pr->outcomes) total += o.count + outcome_prior_;
    // A novel outcome is a cell not seen from here, uniformly (any cell
    // once all were seen), as write() draws it.
    const size_t novel_cells = support_.size() - (pr ? seen_cells(*pr) : 0);
    const bool all_seen = novel_cells == 0;
    const double each = novel_mass_ / total / static_cast<double>(all_seen ? support_.size() : novel_cells);
    auto emit = [&](double p, uint64_t cell, bool t) {
      out.push_back(p);
      out.push_back(r);
      out.push_back(t ? 1.0 : 0.0);
      const Place& pl = places_.at(cell);
      for (size_t i = 0; i < n; ++i) out.push_back(pl.sum[i] / pl.count);
    };
    if (pr)
      for (const Outcome& o : pr->outcomes) emit((o.count + outcome_prior_) / total, o.cell, o.terminal);
    for (uint64_t cell : support_)
      if (all_seen || !pr || !seen(*pr, cell)) emit(each, cell, false);
    return true;
  }

  uint32_t stats_provided() const override { return TX_STATS_VISITS; }
  tx::ModelStats stats(const double* state, const uint32_t* history, uint32_t history_length,
                       uint32_t action) const override {
    tx::ModelStats s;
    const Counts* pr = now(key(state, history, history_length, action));
    s.visits = pr ? pr->count : 0;
    s.novelty = pr ? 0.0 : 1.0;
    s.members = members_;
    return s;
  }

 private:
  uint64_t key(const double* s, const uint32_t* h, uint32_t hl, uint32_t a) const { return keys_.key(s, h, hl, a); }
  const Counts* now(uint64_t k) const {
    auto it = table_.find(k);
    return it == table_.end() ? nullptr : &it->second.now;
  }
  // The counts the last resampling saw; null for a state-action untried then.
  const Counts* at_resampling(uint64_t k) const {
    auto it = table_.find(k);
    if (it == table_.end()) return nullptr;
    const Pair& pr = it->second;
    const Counts* c = pr.frozen_epoch == epoch_ ? &pr.frozen : &pr.now;
    return c->count > 0 ? c : nullptr;
  }
  uint64_t observe_place(const double* s) {
    const uint64_t cell = disc_.index(s);
    Place& pl = places_[cell];
    if (pl.count == 0) {
      pl.sum.assign(spec_.features.size(), 0.0);
      support_.push_back(cell);
    }
    for (size_t i = 0; i < pl.sum.size(); ++i) pl.sum[i] += s[i];
    ++pl.count;
    return cell;
  }
  // A seen outcome with probability weights[i] / total, or none (a novel
  // outcome) with the rest.
  static const Outcome* pick(const Counts* pr, const double* weights, double total, tx::Rng& rng) {
    double u = rng.uniform() * total;
    if (pr)
      for (size_t i = 0; i < pr->outcomes.size(); ++i) {
        if (u < weights[i]) return &pr->outcomes[i];
        u -= weights[i];
      }
    return nullptr;
  }
  static bool seen(const Counts& pr, uint64_t cell) {
    for (const Outcome& o : pr.outcomes)
      if (o.cell == cell) return true;
    return false;
  }
  static size_t seen_cells(const Counts& pr) {
    size_t n = 0;
    for (size_t i = 0; i < pr.outcomes.size(); ++i) {
      bool first = true;
      for (size_t j = 0; j < i && first; ++j) first = pr.outcomes[j].cell != pr.outcomes[i].cell;
      n += first ? 1 : 0;
    }
    return n;
  }
  double mean_reward(const Counts* pr) const {
    if (!pr) return spec_.reward_max;
    return (reward_prior_weight_ * spec_.reward_max + pr->reward_sum) / (reward_prior_weight_ + pr->count);
  }
  // The next state of `pick`, or of a novel outcome (a cell of the support
  // not seen from here, uniformly; any cell when all were seen).
  void write(const Counts* pr, const Outcome* pick, tx::Rng& rng, double* next, double& reward, bool& terminal) const {
    uint64_t cell;
    if (pick) {
      cell = pick->cell;
      terminal = pick->terminal;
    } else {
      terminal = false;
      cell = support_[rng.index(static_cast<uint32_t>(support_.size()))];
      if (pr && seen_cells(*pr) < support_.size())  // else every cell was seen: any one
        while (seen(*pr, cell)) cell = support_[rng.index(static_cast<uint32_t>(support_.size()))];
    }
    const Place& pl = places_.at(cell);
    for (size_t i = 0; i < pl.sum.size(); ++i) next[i] = pl.sum[i] / pl.count;
    reward = mean_reward(pr);
  }

  tx::EnvSpec spec_;
  uint32_t k_;
  uint64_t seed_;
  std::string instance_;
  uint32_t members_ = 5, resample_visits_ = 0, max_outcomes_ = 4096;
  double outcome_prior_ = 1, novel_mass_ = 1, reward_prior_weight_ = 1;
  tx::Discretizer disc_;
  tx::StateActionKeys keys_;
  std::unordered_map<uint64_t, Pair> table_;
  std::unordered_map<uint64_t, Place> places_;
  std::vector<uint64_t> support_;  // cells in order of first observation
  uint64_t epoch_ = 0;             // BOSS resamplings so far
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(DirichletModel)
