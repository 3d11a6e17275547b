// TEXPLORE's factored MDP model (book Alg. 4.1, its full form Alg. A.3):
// one supervised learner per state feature, one for the reward and one for
// the terminal flag, each predicting from <s, a, a_{t-1}..a_{t-k}> (Eq. 5)
// and, with synchronic arcs, from the lower-index features' changes (Eq. 6).
// The learners are any learner plugins named in YAML (random_forest by
// default, Alg. A.4), created through the host.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

constexpr double kKlSmoothing = 1e-6;   // added to every outcome probability before KL
constexpr double kSameValueTol = 1e-9;  // outcome values closer than this are one outcome

// Byte string of a vector of doubles, to count exact repeats of an input.
std::string bytes_of(const double* v, size_t n) {
  return std::string(reinterpret_cast<const char*>(v), n * sizeof(double));
}

bool same_outcomes(const std::vector<tx_outcome>& p, const std::vector<tx_outcome>& q) {
  if (p.size() != q.size()) return false;
  for (size_t i = 0; i < p.size(); ++i)
    if (p[i].value != q[i].value || p[i].probability != q[i].probability) return false;
  return true;
}

// Distributions merged on a common support, then smoothed: KL(P || Q) (Eq. 19).
double kl_divergence(const std::vector<tx_outcome>& p, const std::vector<tx_outcome>& q) {
  thread_local std::vector<double> values, pp, qq;
  values.clear();
  for (const auto& o : p) values.push_back(o.value);
  for (const auto& o : q) values.push_back(o.value);
  std::sort(values.begin(), values.end());
  size_t u = 0;
  for (size_t i = 0; i < values.size(); ++i)
    if (u == 0 || values[i] - values[u - 1] > kSameValueTol) values[u++] = values[i];
  values.resize(u);
  pp.assign(u, 0.0);
  qq.assign(u, 0.0);
  auto add = [&](const std::vector<tx_outcome>& d, std::vector<double>& dst) {
    for (const auto& o : d) {
      auto it = std::lower_bound(values.begin(), values.end(), o.value - kSameValueTol);
      dst[static_cast<size_t>(it - values.begin())] += o.probability;
    }
  };
  add(p, pp);
  add(q, qq);
  double sp = 0, sq = 0;
  for (size_t i = 0; i < u; ++i) {
    pp[i] += kKlSmoothing;
    qq[i] += kKlSmoothing;
    sp += pp[i];
    sq += qq[i];
  }
  double kl = 0;
  for (size_t i = 0; i < u; ++i) {
    const double a = pp[i] / sp, b = qq[i] / sq;
    kl += a * std::log(a / b);
  }
  return std::max(0.0, kl);
}

double mean_of(const std::vector<tx_outcome>& d) {
  double m = 0, w = 0;
  for (const auto& o : d) {
    m += o.value * o.probability;
    w += o.probability;
  }
  return w > 0 ? m / w : 0.0;
}

double mode_of(const std::vector<tx_outcome>& d) {
  double best = 0, p = -1;
  for (const auto& o : d)
    if (o.probability > p) {
      p = o.probability;
      best = o.value;
    }
  return best;
}

class TexploreModel final : public tx::Model {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "texplore_model";
    i.version = "1.0.0";
    i.description =
        "TEXPLORE's factored MDP model (book Alg. 4.1 / A.3). One learner per state feature "
        "plus one for the reward and one for the terminal flag, each a learner plugin chosen in "
        "YAML (default random_forest, Alg. A.4). Features are predicted as relative changes "
        "s'_i - s_i (Section 4.1) from the inputs <s_1..s_n, a, a_{t-1}..a_{t-k}> (Eq. 5, k = the "
        "agent's history length, most recent first); with synchronic_arcs the learner of feature "
        "i also sees the changes of features 0..i-1 (Eq. 6), observed ones in training and the "
        "already sampled ones in sample() (Eq. 8). Choices where the book is silent: (1) a "
        "history slot with no known action (start of life) holds the value num_actions, a "
        "distinct 'no action' symbol, so history inputs range over [0, num_actions]; (2) the "
        "terminal flag has its own learner (the book folds termination into the state), trained "
        "on 0/1; sample() draws terminal with probability clamp(draw, 0, 1) of one draw of that "
        "learner (terminal_mode: sample), or declares terminal when the aggregate probability "
        "is >= 0.5 (terminal_mode: threshold); (3) with clip_to_bounds every predicted s'_i is "
        "clipped to the env's reported [min, max] (the book does not say; predictions outside "
        "the reported bounds only mislead the planner's discretisation); (4) stats(): variance "
        "is the sum over state features (not the reward) of the variance across members of "
        "each member's mean prediction (Eq. 17's bracket without the reward term), and with a "
        "single learner (one member) the variance of its predictive distribution instead (a "
        "gp_regression's predictive variance, a tree leaf's spread); "
        "disagreement is Eq. 19 as printed, the sum over features and over all ordered member "
        "pairs (j, k) of KL(P_j || P_k), on the union of the two supports with 1e-6 added to "
        "every probability before renormalising so that KL stays finite; with synchronic arcs "
        "the lower features' inputs are their aggregate modes; novelty is Eq. 21: the L1 "
        "distance, each feature normalised to [0, 1] by the env's bounds, to the nearest "
        "training state in which the same action was taken (num_features when the action was "
        "never taken); visits is the number of training examples with exactly this input "
        "(state, action and history); members is the state learners' ensemble size. (5) "
        "distribution() is the exact aggregate of Eq. 16: the product of the learners' "
        "averaged distributions (conditioned on the branch's lower features with synchronic "
        "arcs), with the reward's expected value and the terminal probability split into two "
        "outcomes; it is offered only up to max_outcomes outcomes and is empty while any "
        "learner is untrained. (6) Members (org.texplore.model.members, for explorers that plan "
        "on one tree at a time or on every tree as its own actions, book Algs. 5.1-5.2): member j "
        "draws every learner's prediction from that learner's member j mod m (m its member count; "
        "a single learner is its own member 0), one uniform number per draw; there are as many "
        "members as the first feature learner has. (7) org.texplore.model.stats: novelty and "
        "visits and variance always, disagreement only with more than one member. (8) "
        "org.texplore.model.probability: the probability of one next state, the product over "
        "features of each learner's averaged probability of that feature's value (given the "
        "values before it with synchronic arcs): distribution() at one outcome, without the "
        "max_outcomes limit; used to score the model against an env's true model "
        "(experiment.model_accuracy).";
    i.params = {
        tx::param::node("learner", "random_forest",
                        "Learner plugin for every state feature (and for reward and terminal unless "
                        "overridden): a plugin name, or {name: <plugin>, params: {...}}, e.g. "
                        "{name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: "
                        "0.2, tree: c45_tree}} (book Section 5.1.1 settings)."),
        tx::param::node("reward_learner", "~",
                        "Learner plugin for the reward; null (default) = the same as 'learner'."),
        tx::param::node("terminal_learner", "~",
                        "Learner plugin for the terminal flag (trained on 0/1); null (default) = "
                        "the same as 'learner'."),
        tx::param::boolean("synchronic_arcs", "false",
                           "Give the learner of feature i the changes of features 0..i-1 as "
                           "extra inputs (book Section 4.1.3, Eqs. 6-8)."),
        tx::param::string("reward_inputs", "state_action",
                          "What the reward learner sees: state_action = <s, h, a> (book Alg. A.3 "
                          "line 14); transition = <s, h, a> and the next state s' (the sampled one "
                          "when planning), so that a reward that belongs to the cell entered follows "
                          "the predicted move, as a product model over <s, a, s'> would. The "
                          "terminal learner always sees <s, h, a>.")
            .one_of("state_action|transition"),
        tx::param::string("unknown", "end",
                          "What the model answers for a state-action a learner cannot predict yet "
                          "(an untrained learner, or kwik_lr's 'I don't know'): end = unknown (the "
                          "planner ends its rollout there, worth 0); optimistic = R-MAX's optimistic "
                          "outcome, a terminal step paying reward_max / (1 - discount) (reward_max "
                          "if the discount is 1), so that the planner seeks it out.")
            .one_of("end|optimistic"),
        tx::param::boolean("relative", "true",
                           "Predict the relative change s'_i - s_i (book Section 4.1); false "
                           "predicts s'_i itself."),
        tx::param::boolean("clip_to_bounds", "true",
                           "Clip every predicted next-state feature to the env's reported "
                           "[min, max]."),
        tx::param::string("terminal_mode", "sample",
                          "sample: terminal with probability clamp(one draw of the terminal "
                          "learner, 0, 1); threshold: terminal when the aggregate predicted "
                          "probability is >= 0.5.")
            .one_of("sample|threshold"),
        tx::param::uint32("max_outcomes", "4096",
                           "Largest outcome count distribution() returns; beyond it the model "
                           "reports no distribution (exact planners then cannot plan on it).")
            .range(1, 1 << 24),
    };
    return i;
  }

  explicit TexploreModel(const tx::Context& ctx)
      : env_(ctx.env()),
        n_(env_.num_features()),
        A_(env_.num_actions()),
        k_(ctx.history_length()),
        width_(n_ + 1 + k_) {
    const tx::Params& p = ctx.params();
    synchronic_ = p.get_bool("synchronic_arcs");
    relative_ = p.get_bool("relative");
    reward_of_transition_ = p.get_string("reward_inputs") == "transition";
    optimistic_unknown_ = p.get_string("unknown") == "optimistic";
    optimistic_value_ = env_.discount < 1 ? env_.reward_max / (1 - env_.discount) : env_.reward_max;
    clip_ = p.get_bool("clip_to_bounds");
    threshold_terminal_ = p.get_string("terminal_mode") == "threshold";
    max_outcomes_ = p.get<uint32_t>("max_outcomes");
    if (A_ == 0) throw tx::InvalidArgument(ctx.instance_name() + ": the environment has no actions");

    // Eq. 5: state features, the action, then the k past actions.
    std::vector<tx::Feature> base = env_.features;
    base.push_back({"action", 0.0, static_cast<double>(A_ - 1), true});
    for (uint32_t j = 0; j < k_; ++j)
      base.push_back({"action_t-" + std::to_string(j + 1), 0.0, static_cast<double>(A_), true});

    for (uint32_t i = 0; i < n_; ++i) {
      std::vector<tx::Feature> in = base;
      if (synchronic_) {
        for (uint32_t j = 0; j < i; ++j) {  // Eq. 6: the lower features' outcomes
          const tx::Feature& f = env_.features[j];
          if (relative_)
            in.push_back({"delta_" + f.name, f.min - f.max, f.max - f.min, f.is_integer});
          else
            in.push_back({"next_" + f.name, f.min, f.max, f.is_integer});
        }
      }
      features_.push_back(ctx.create_learner("learner", in, tx::derive_seed(ctx.seed(), i)));
      feature_names_.push_back(ctx.params().path_of("learner") + " (feature " + env_.features[i].name + ")");
    }
    std::vector<tx::Feature> reward_in = base;
    if (reward_of_transition_)
      for (const tx::Feature& f : env_.features) reward_in.push_back({"next_" + f.name, f.min, f.max, f.is_integer});
    reward_ = make_learner(ctx, "reward_learner", reward_in, tx::derive_seed(ctx.seed(), n_));
    terminal_ = make_learner(ctx, "terminal_learner", base, tx::derive_seed(ctx.seed(), n_ + 1));
    reward_name_ = learner_path(ctx, "reward_learner") + " (reward)";
    terminal_name_ = learner_path(ctx, "terminal_learner") + " (terminal)";
    instance_ = ctx.instance_name().empty() ? "texplore_model" : ctx.instance_name();
    seen_.resize(A_);
    seen_keys_.resize(A_);
  }

  // Alg. A.3 UPDATE-MODEL, batched: one update call per learner.
  void update(const std::vector<tx::Experience>& exps) override {
    if (exps.empty()) return;
    // A NaN would fail deep inside a learner, which would then be blamed;
    // it came from the environment.
    tx::check_finite_experiences(exps, env_, instance_);
    const uint32_t count = static_cast<uint32_t>(exps.size());
    std::vector<double> base(static_cast<size_t>(count) * width_);
    std::vector<double> rel(static_cast<size_t>(count) * n_);
    std::vector<double> rewards(count), terms(count);
    for (uint32_t e = 0; e < count; ++e) {
      const tx::Experience& x = exps[e];
      double* row = &base[static_cast<size_t>(e) * width_];
      fill_base(x.state.data(), x.history.data(),
                static_cast<uint32_t>(std::min<size_t>(x.history.size(), k_)), x.action, row);
      for (uint32_t i = 0; i < n_; ++i)
        rel[static_cast<size_t>(e) * n_ + i] =
            relative_ ? x.next_state[i] - x.state[i] : x.next_state[i];
      rewards[e] = x.reward;
      terms[e] = x.terminal ? 1.0 : 0.0;
      ++visits_[bytes_of(row, width_)];
      remember_state(x.state.data(), x.action);
    }
    std::vector<double> in, out(count);
    for (uint32_t i = 0; i < n_; ++i) {
      const uint32_t w = input_width(i);
      in.resize(static_cast<size_t>(count) * w);
      for (uint32_t e = 0; e < count; ++e) {
        double* dst = &in[static_cast<size_t>(e) * w];
        std::copy_n(&base[static_cast<size_t>(e) * width_], width_, dst);
        if (synchronic_)  // Alg. A.3 line 11: the observed lower-index changes
          std::copy_n(&rel[static_cast<size_t>(e) * n_], i, dst + width_);
        out[e] = rel[static_cast<size_t>(e) * n_ + i];
      }
      feature_learner(i).update(in.data(), out.data(), count);
    }
    if (reward_of_transition_) {
      const uint32_t w = width_ + n_;
      in.resize(static_cast<size_t>(count) * w);
      for (uint32_t e = 0; e < count; ++e) {
        double* dst = &in[static_cast<size_t>(e) * w];
        std::copy_n(&base[static_cast<size_t>(e) * width_], width_, dst);
        std::copy_n(exps[e].next_state.data(), n_, dst + width_);
      }
      reward_learner().update(in.data(), rewards.data(), count);
    } else {
      reward_learner().update(base.data(), rewards.data(), count);
    }
    terminal_learner().update(base.data(), terms.data(), count);
  }

  // Alg. A.3 QUERY-MODEL.
  bool sample(const double* state, const uint32_t* history, uint32_t history_length,
              uint32_t action, tx::Rng& rng, double* next_state, double& reward,
              bool& terminal) const override {
    return sample_from(nullptr, state, history, history_length, action, rng, next_state, reward, terminal);
  }

  // The members of the model are the learners' members: member j asks member
  // j mod m of every learner with m members (a single learner is its own
  // member 0), so with one forest type j is the j-th tree of every forest.
  uint32_t num_members() const override {
    return n_ > 0 ? feature_learner(0).members() : reward_learner().members();
  }
  bool sample_member(uint32_t member, const double* state, const uint32_t* history, uint32_t history_length,
                     uint32_t action, tx::Rng& rng, double* next_state, double& reward,
                     bool& terminal) const override {
    return sample_from(&member, state, history, history_length, action, rng, next_state, reward, terminal);
  }
  // A single learner per feature has no members to disagree; its variance
  // is that of its own predictive distribution.
  uint32_t stats_provided() const override {
    uint32_t bits = TX_STATS_NOVELTY | TX_STATS_VISITS | TX_STATS_VARIANCE;
    if (num_members() > 1) bits |= TX_STATS_DISAGREEMENT;
    return bits;
  }

 private:
  // Alg. A.3 QUERY-MODEL, from every learner's aggregate (member null) or
  // from one member of each (Alg. 5.1's tree_curr).
  bool sample_from(const uint32_t* member, const double* state, const uint32_t* history, uint32_t history_length,
                   uint32_t action, tx::Rng& rng, double* next_state, double& reward, bool& terminal) const {
    if (sample_known(member, state, history, history_length, action, rng, next_state, reward, terminal)) return true;
    if (!optimistic_unknown_) return false;
    // R-MAX's optimistic outcome for what the learners do not know yet.
    std::copy_n(state, n_, next_state);
    reward = optimistic_value_;
    terminal = true;
    return true;
  }
  bool sample_known(const uint32_t* member, const double* state, const uint32_t* history, uint32_t history_length,
                    uint32_t action, tx::Rng& rng, double* next_state, double& reward, bool& terminal) const {
    // Rows on the stack for the usual few inputs: this runs at every
    // simulated step, and a thread_local in a loaded plugin costs a TLS
    // lookup per use.
    constexpr size_t kInline = 32;
    double in_inline[kInline], next_inline[kInline];
    std::vector<double> in_heap, next_heap;
    double* const in = scratch(in_inline, kInline, in_heap, width_ + n_);
    double* const next_buf = scratch(next_inline, kInline, next_heap, n_);
    fill_base(state, history, history_length, action, in);
    auto draw = [&](const tx::LearnerRef& L, double& v) {
      return member ? draw_member(L, *member, in, rng, v) : L.sample(in, rng, v);
    };
    for (uint32_t i = 0; i < n_; ++i) {
      double v = 0;
      if (!draw(feature_learner(i), v)) return false;
      double next = relative_ ? state[i] + v : v;
      if (clip_) next = std::clamp(next, env_.features[i].min, env_.features[i].max);
      next_buf[i] = next;
      // Eq. 8: feed the sampled outcome forward as feature i+1's input.
      in[width_ + i] = relative_ ? next - state[i] : next;
    }
    double r = 0;
    if (reward_of_transition_) {
      thread_local std::vector<double> reward_in;
      reward_in.assign(in, in + width_);
      reward_in.insert(reward_in.end(), next_buf, next_buf + n_);
      if (!(member ? draw_member(reward_learner(), *member, reward_in.data(), rng, r)
                   : reward_learner().sample(reward_in.data(), rng, r)))
        return false;
    } else if (!draw(reward_learner(), r)) {
      return false;
    }
    bool term = false;
    if (threshold_terminal_) {
      thread_local std::vector<tx_outcome> d;
      const tx::LearnerRef T = terminal_learner();
      if (member) T.predict_member(*member % T.members(), in, d);
      else T.predict(in, d);
      if (d.empty()) return false;
      term = terminal_probability(d) >= 0.5;
    } else {
      double t = 0;
      if (!draw(terminal_learner(), t)) return false;
      t = std::clamp(t, 0.0, 1.0);
      term = t >= 1.0 ? true : (t <= 0.0 ? false : rng.bernoulli(t));
    }
    // Written only when every learner answered (abi.h: nothing else on unknown).
    std::copy_n(next_buf, n_, next_state);
    reward = r;
    terminal = term;
    return true;
  }

  static double* scratch(double* inline_buffer, size_t inline_size, std::vector<double>& heap, size_t size) {
    if (size <= inline_size) return inline_buffer;
    heap.resize(size);
    return heap.data();
  }

  // One draw (one uniform number) from member `member` mod m of L.
  static bool draw_member(const tx::LearnerRef& L, uint32_t member, const double* in, tx::Rng& rng, double& out) {
    thread_local std::vector<tx_outcome> d;
    L.predict_member(member % L.members(), in, d);
    if (d.empty()) return false;
    const double u = rng.uniform();
    double acc = 0;
    for (const auto& o : d) {
      acc += o.probability;
      if (u < acc) {
        out = o.value;
        return true;
      }
    }
    out = d.back().value;
    return true;
  }

 public:

  tx::ModelStats stats(const double* state, const uint32_t* history, uint32_t history_length,
                       uint32_t action) const override {
    tx::ModelStats st;
    thread_local std::vector<double> in;
    thread_local std::vector<tx_outcome> agg;
    thread_local std::vector<std::vector<tx_outcome>> member;
    thread_local std::vector<double> means;
    thread_local std::vector<uint32_t> same_as;
    thread_local std::vector<double> kl_of;
    in.resize(width_ + n_);
    fill_base(state, history, history_length, action, in.data());
    st.members = n_ > 0 ? feature_learner(0).members() : reward_learner().members();
    for (uint32_t i = 0; i < n_; ++i) {
      const tx::LearnerRef L = feature_learner(i);
      const uint32_t m = L.members();
      if (member.size() < m) member.resize(m);
      means.clear();
      for (uint32_t j = 0; j < m; ++j) {
        if (m == 1) L.predict(in.data(), member[j]);
        else L.predict_member(j, in.data(), member[j]);
        if (!member[j].empty()) means.push_back(mean_of(member[j]));
      }
      if (m == 1 && !member[0].empty()) {
        // A single learner: the variance of its own predictive distribution
        // (a GP's predictive variance, a tree leaf's spread).
        const double mu = mean_of(member[0]);
        double var = 0, w = 0;
        for (const auto& o : member[0]) var += o.probability * (o.value - mu) * (o.value - mu), w += o.probability;
        st.variance += w > 0 ? var / w : 0.0;
      } else if (means.size() > 1) {
        double mu = 0;
        for (double x : means) mu += x;
        mu /= static_cast<double>(means.size());
        double var = 0;
        for (double x : means) var += (x - mu) * (x - mu);
        st.variance += var / static_cast<double>(means.size());
      }
      // Eq. 19, all ordered pairs, summed in that order. Members often answer
      // alike (trees that learned the same rule), so each is mapped to the
      // first member with the same outcomes: a pair within one class adds
      // exactly 0 (equal merged distributions), and the KL of two classes is
      // computed once, the same number every pair of theirs would give.
      same_as.resize(m);
      for (uint32_t j = 0; j < m; ++j) {
        same_as[j] = j;
        for (uint32_t r = 0; r < j; ++r)
          if (same_as[r] == r && same_outcomes(member[j], member[r])) {
            same_as[j] = r;
            break;
          }
      }
      kl_of.assign(static_cast<size_t>(m) * m, -1.0);
      for (uint32_t j = 0; j < m; ++j)
        for (uint32_t q = 0; q < m; ++q) {
          const uint32_t u = same_as[j], w = same_as[q];
          if (u == w || member[u].empty() || member[w].empty()) continue;
          double& kl = kl_of[static_cast<size_t>(u) * m + w];
          if (kl < 0) kl = kl_divergence(member[u], member[w]);
          st.disagreement += kl;
        }
      if (synchronic_) {
        L.predict(in.data(), agg);
        in[width_ + i] = agg.empty() ? 0.0 : mode_of(agg);
      }
    }
    st.novelty = novelty(state, action);
    auto it = visits_.find(bytes_of(in.data(), width_));
    st.visits = it == visits_.end() ? 0.0 : static_cast<double>(it->second);
    return st;
  }

  // TX_MODEL_EXT_PROBABILITY: Eq. 16's aggregate probability of one next
  // state, the product over features of each learner's chance of that
  // feature's value (given the values before it, with synchronic arcs): the
  // distribution below, evaluated at one outcome without listing the rest.
  bool next_state_probability(const double* state, const uint32_t* history, uint32_t history_length,
                              uint32_t action, const double* next_state, double& probability) const override {
    thread_local std::vector<double> in;
    thread_local std::vector<tx_outcome> d;
    in.assign(width_ + n_, 0.0);
    fill_base(state, history, history_length, action, in.data());
    double p = 1.0;
    for (uint32_t i = 0; i < n_; ++i) {
      if (synchronic_)
        for (uint32_t j = 0; j < i; ++j) in[width_ + j] = relative_ ? next_state[j] - state[j] : next_state[j];
      feature_learner(i).predict(in.data(), d);
      if (d.empty()) return false;
      double pi = 0;
      for (const auto& o : d) {
        if (o.probability <= 0) continue;
        double v = relative_ ? state[i] + o.value : o.value;
        if (clip_) v = std::clamp(v, env_.features[i].min, env_.features[i].max);
        if (std::fabs(v - next_state[i]) <= kSameValueTol) pi += o.probability;
      }
      p *= pi;
    }
    // Known as distribution() is: the reward and terminal learners predict too.
    thread_local std::vector<double> reward_in;
    reward_in.assign(in.begin(), in.begin() + width_);
    if (reward_of_transition_) reward_in.insert(reward_in.end(), next_state, next_state + n_);
    reward_learner().predict(reward_in.data(), d);
    if (d.empty()) return false;
    terminal_learner().predict(in.data(), d);
    if (d.empty()) return false;
    probability = p;
    return true;
  }

  // Eq. 16's aggregate model as an explicit outcome list.
  bool distribution(const double* state, const uint32_t* history, uint32_t history_length,
                    uint32_t action, std::vector<double>& out) const override {
    if (!known_distribution(state, history, history_length, action, out)) return false;
    if (out.empty() && optimistic_unknown_) {
      out = {1.0, optimistic_value_, 1.0};
      out.insert(out.end(), state, state + n_);
    }
    return true;
  }

 private:
  // The aggregate distribution; empty (and true) when a learner cannot
  // predict; false when it has more than max_outcomes outcomes.
  bool known_distribution(const double* state, const uint32_t* history, uint32_t history_length,
                          uint32_t action, std::vector<double>& out) const {
    std::vector<double> in(width_ + n_);
    fill_base(state, history, history_length, action, in.data());
    struct Branch {
      double p;
      std::vector<double> next;  // predicted s'_0..s'_{i-1}
    };
    std::vector<Branch> branches{{1.0, {}}}, grown;
    std::vector<tx_outcome> d;
    for (uint32_t i = 0; i < n_; ++i) {
      const tx::LearnerRef L = feature_learner(i);
      if (!synchronic_) {
        L.predict(in.data(), d);
        if (d.empty()) {
          out.clear();
          return true;
        }
      }
      grown.clear();
      for (const Branch& b : branches) {
        if (synchronic_) {
          for (uint32_t j = 0; j < i; ++j)
            in[width_ + j] = relative_ ? b.next[j] - state[j] : b.next[j];
          L.predict(in.data(), d);
          if (d.empty()) {
            out.clear();
            return true;
          }
        }
        if (grown.size() + d.size() > max_outcomes_) return false;
        for (const auto& o : d) {
          if (o.probability <= 0) continue;
          Branch nb{b.p * o.probability, b.next};
          double next = relative_ ? state[i] + o.value : o.value;
          if (clip_) next = std::clamp(next, env_.features[i].min, env_.features[i].max);
          nb.next.push_back(next);
          grown.push_back(std::move(nb));
        }
      }
      branches.swap(grown);
    }
    // The expected reward of each branch (one value for all with state_action inputs).
    std::vector<double> branch_reward(branches.size());
    std::vector<double> reward_in(in.begin(), in.begin() + width_);
    for (size_t b = 0; b < branches.size(); ++b) {
      if (b > 0 && !reward_of_transition_) {
        branch_reward[b] = branch_reward[0];
        continue;
      }
      if (reward_of_transition_) {
        reward_in.resize(width_);
        reward_in.insert(reward_in.end(), branches[b].next.begin(), branches[b].next.end());
      }
      reward_learner().predict(reward_in.data(), d);
      if (d.empty()) {
        out.clear();
        return true;
      }
      branch_reward[b] = mean_of(d);
    }
    terminal_learner().predict(in.data(), d);
    if (d.empty()) {
      out.clear();
      return true;
    }
    double pt = terminal_probability(d);
    if (threshold_terminal_) pt = pt >= 0.5 ? 1.0 : 0.0;
    const bool split = pt > 0.0 && pt < 1.0;
    if (branches.size() * (split ? 2 : 1) > max_outcomes_) return false;
    out.clear();
    const uint32_t stride = n_ + 3;
    out.reserve(branches.size() * (split ? 2 : 1) * stride);
    auto emit = [&](const Branch& b, double p, bool term) {
      out.push_back(p);
      out.push_back(branch_reward[static_cast<size_t>(&b - branches.data())]);
      out.push_back(term ? 1.0 : 0.0);
      out.insert(out.end(), b.next.begin(), b.next.end());
    };
    for (const Branch& b : branches) {
      if (pt < 1.0) emit(b, b.p * (1.0 - pt), false);
      if (pt > 0.0) emit(b, b.p * pt, true);
    }
    return true;
  }

 private:
  static tx::Object make_learner(const tx::Context& ctx, const std::string& key,
                                 const std::vector<tx::Feature>& inputs, uint64_t seed) {
    const tx_param_node* n = ctx.params().node(key);
    const tx_params_api* api = ctx.host().params_api();
    if (n == nullptr || api->type(n) == TX_NODE_NULL) return ctx.create_learner("learner", inputs, seed);
    return ctx.create_learner(key, inputs, seed);
  }

  // The YAML path of the learner chosen by `key` (reward_learner and
  // terminal_learner fall back to learner when null).
  static std::string learner_path(const tx::Context& ctx, const std::string& key) {
    const tx_param_node* n = ctx.params().node(key);
    const tx_params_api* api = ctx.host().params_api();
    return ctx.params().path_of(n == nullptr || api->type(n) == TX_NODE_NULL ? "learner" : key);
  }
  // Views that name the learner in a malformed prediction's message.
  tx::LearnerRef feature_learner(uint32_t i) const {
    return tx::LearnerRef(features_[i], feature_names_[i].c_str());
  }
  tx::LearnerRef reward_learner() const { return tx::LearnerRef(reward_, reward_name_.c_str()); }
  tx::LearnerRef terminal_learner() const { return tx::LearnerRef(terminal_, terminal_name_.c_str()); }

  uint32_t input_width(uint32_t feature) const { return width_ + (synchronic_ ? feature : 0); }

  // <s, a, a_{t-1}..a_{t-k}>; unknown past actions are the 'no action' symbol A.
  void fill_base(const double* s, const uint32_t* h, uint32_t hl, uint32_t a, double* row) const {
    std::copy_n(s, n_, row);
    row[n_] = static_cast<double>(a);
    for (uint32_t j = 0; j < k_; ++j)
      row[n_ + 1 + j] = j < hl && h ? static_cast<double>(h[j]) : static_cast<double>(A_);
  }

  static double terminal_probability(const std::vector<tx_outcome>& d) {
    double p = 0, w = 0;
    for (const auto& o : d) {
      p += std::clamp(o.value, 0.0, 1.0) * o.probability;
      w += o.probability;
    }
    return w > 0 ? p / w : 0.0;
  }

  double normalised(const double* s, uint32_t i) const {
    const tx::Feature& f = env_.features[i];
    const double span = f.max - f.min;
    return span > 0 ? (s[i] - f.min) / span : 0.0;
  }

  void remember_state(const double* s, uint32_t a) {
    if (!seen_keys_[a].insert(bytes_of(s, n_)).second) return;  // duplicates cannot be nearer
    for (uint32_t i = 0; i < n_; ++i) seen_[a].push_back(normalised(s, i));
  }

  // Eq. 21.
  double novelty(const double* s, uint32_t a) const {
    const std::vector<double>& pts = seen_[a];
    if (pts.empty() || n_ == 0) return static_cast<double>(n_);
    thread_local std::vector<double> x;
    x.resize(n_);
    for (uint32_t i = 0; i < n_; ++i) x[i] = normalised(s, i);
    double best = HUGE_VAL;
    for (size_t p = 0; p < pts.size(); p += n_) {
      double d = 0;
      for (uint32_t i = 0; i < n_ && d < best; ++i) d += std::fabs(x[i] - pts[p + i]);
      best = std::min(best, d);
    }
    return best;
  }

  tx::EnvSpec env_;
  uint32_t n_, A_, k_, width_;
  bool optimistic_unknown_ = false;
  double optimistic_value_ = 0;
  bool synchronic_ = false, reward_of_transition_ = false, relative_ = true, clip_ = true, threshold_terminal_ = false;
  uint32_t max_outcomes_ = 4096;
  std::vector<tx::Object> features_;
  tx::Object reward_, terminal_;
  std::vector<std::string> feature_names_;
  std::string reward_name_, terminal_name_, instance_;
  std::unordered_map<std::string, uint32_t> visits_;         // exact input -> count
  std::vector<std::vector<double>> seen_;                    // per action: normalised states
  std::vector<std::unordered_set<std::string>> seen_keys_;   // per action: distinct states
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TexploreModel)
