// TEXPLORE-LEO, Learning Exploration On-line (book Sec. 6.3, Algs. 6.3 and
// 6.4): a bandit over exploration strategies. Every strategy's soft-max
// policy is planned on its own reward; the agent follows an execution policy
// planned on the task reward plus the intrinsic reward of a strategy drawn
// every 10 steps from a soft-max over learnt weights (Eq. 23); after each
// episode the weights move towards the normalised return, each by its
// strategy's share of the similarity to what was followed (Eq. 24).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kAllStats = TX_STATS_VARIANCE | TX_STATS_DISAGREEMENT | TX_STATS_NOVELTY | TX_STATS_VISITS;

// The book's Sec. 6.3.2 parameterisations, by the names of their presets
// (experiments/presets/vanir_*.yaml); as strategies, intrinsic rewards only.
struct Preset {
  const char* name;
  double v, n, u;
};
constexpr Preset kPresets[] = {{"vanir_variance_only", 5, 0, 0},
                               {"vanir_novelty_only", 0, 5, 0},
                               {"vanir_unvisited_only", 0, 0, 5},
                               {"vanir_low_vn", 5, 5, 0},
                               {"vanir_high_vn", 80, 80, 0}};

struct Strategy {
  // task: an explorer that only acts (greedy, boltzmann, ...): its policy is
  // planned on the task reward and it adds nothing to the execution policy.
  // plugin: an explorer with a planning reward or bonus. preset, feature:
  // built in, intrinsic rewards only.
  enum class Kind { task, plugin, preset, feature } kind = Kind::task;
  std::string name;
  tx::Object explorer;         // plugin
  bool has_reward_ext = false;  // plugin: the planning reward, else only the bonus
  double v = 0, n = 0, u = 0;  // preset
  uint32_t feature = 0;        // feature
  double sign = 1;             // feature: +1 maximise, -1 minimise
  uint32_t stats = 0;          // the statistics its reward reads
};

std::string preset_names() {
  std::string out;
  for (const auto& p : kPresets) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

// log of the soft-max of q / tau at every action.
void log_softmax(const double* q, uint32_t n, double tau, double* out) {
  const double best = *std::max_element(q, q + n);
  double z = 0;
  for (uint32_t a = 0; a < n; ++a) z += std::exp((q[a] - best) / tau);
  const double log_z = std::log(z);
  for (uint32_t a = 0; a < n; ++a) out[a] = (q[a] - best) / tau - log_z;
}

uint32_t sample_softmax(const double* q, uint32_t n, double tau, tx::Rng& rng) {
  const double best = *std::max_element(q, q + n);
  double total = 0;
  thread_local std::vector<double> w;
  w.resize(n);
  for (uint32_t a = 0; a < n; ++a) total += w[a] = std::exp((q[a] - best) / tau);
  double x = rng.uniform() * total;
  for (uint32_t a = 0; a < n; ++a) {
    if (x < w[a]) return a;
    x -= w[a];
  }
  for (uint32_t a = n; a-- > 0;)
    if (w[a] > 0) return a;
  return n - 1;
}

class Leo final : public tx::Explorer {
 public:
  static tx::Info info() {
    return {"leo", "1.0.0",
            "TEXPLORE-LEO (book Sec. 6.3, Algs. 6.3-6.4, with Manuel Lopes). Strategies E, each with a "
            "weight w_e (initially initial_weight, the book's 1.0, Alg. 6.3 line 2). At every episode "
            "start P(e) = exp(beta (w_e - min w)) / sum_j exp(beta (w_j - min w)) (Eq. 23); a strategy b "
            "is drawn from P at the "
            "episode's first step and every resample_steps (10) steps after it (Alg. 6.4 lines 6-7). "
            "The explorer has 1 + |E| objectives (org.texplore.explorer.objectives), each planned by a "
            "planner of its own: objective 0 is the execution policy pi_x, planned on the task reward "
            "plus b's intrinsic reward (line 10), and the action is drawn from its soft-max at "
            "temperature tau (line 11); objective e is strategy e's policy pi_e, planned on e's own "
            "reward, whose soft-max at tau gives pi_e(s, a) (line 9). After every step sim_e <- sim_e "
            "pi_e(s, a) (Eq. 25) and J <- J + gamma^i r (line 16); at the episode's end J-hat = (J - "
            "rmin/(1 - gamma)) / (rmax/(1 - gamma) - rmin/(1 - gamma)) (Eq. 26, rmin and rmax the env's "
            "one-step reward bounds) and w_e <- w_e + eta sim_e / sum_f sim_f (J-hat - w_e) (Eq. 24), the "
            "similarities taken in log space so long episodes do not underflow. A strategy is: an "
            "explorer plugin choice (a name or {name, params, file}); an explorer that only acts "
            "(greedy, boltzmann, ...) is 'maximise the model of the task reward': pi_e is planned on "
            "the task reward and it adds nothing to pi_x; an explorer with a planning reward or bonus "
            "(vanir, variance_bonus, ...) has pi_e planned on its planning reward as it defines it and "
            "adds its intrinsic part to pi_x; one of the names of the book's Sec. 6.3.2 presets, "
            "vanir_variance_only (v, n, u) = (5, 0, 0), vanir_novelty_only (0, 5, 0), "
            "vanir_unvisited_only (0, 0, 5), vanir_low_vn (5, 5, 0) and vanir_high_vn (80, 80, 0), the "
            "intrinsic reward v D + n delta + u [unvisited] of vanir alone (experiments/presets/ has "
            "them as agents); or max:<feature> / min:<feature>, the feature's value in the next state "
            "normalised to [0, 1] by the env's bounds, or its negative [CHOICE: the book rewards 'the "
            "value' of the feature; normalising keeps features of different ranges comparable]. "
            "feature_strategies adds max: and min: of every feature (the book's 2n strategies). An "
            "explorer with objectives or a model view of its own (leo, texplore_ee, "
            "bayesian_dp_like, boss_like) cannot be a strategy. Not given by the book [CHOICE]: beta, "
            "eta and tau (defaults 100, 0.1, 0.2: normalised returns of nearby strategies differ by "
            "hundredths, which beta 100 makes a factor of about e per 0.01; tau is the book's "
            "Boltzmann temperature), and the statistics a 1.0 strategy with only a planning bonus reads "
            "(all four are asked for). The weights are shown by org.texplore.explorer.strategies. "
            "Without the objectives extension a host plans only the task reward and choose() draws "
            "from its soft-max.",
            {tx::param::node("strategies",
                             "[greedy, vanir_variance_only, vanir_novelty_only, vanir_unvisited_only]",
                             "The strategies E, a list: explorer plugin choices, preset names "
                             "(vanir_variance_only, vanir_novelty_only, vanir_unvisited_only, vanir_low_vn, "
                             "vanir_high_vn) or max:<feature> / min:<feature>. Default: the book's task, "
                             "VARIANCE, NOVELTY and UNVISITED strategies (Sec. 6.3.2)."),
             tx::param::boolean("feature_strategies", "true",
                                "Add max:<f> and min:<f> for every state feature f (the book's 2n feature "
                                "strategies, 2n + 4 in all)."),
             tx::param::real("initial_weight", "1.0",
                             "Every strategy's weight before the first episode (Alg. 6.3 line 2; book 1.0, "
                             "the top of Eq. 26's [0, 1]). Eq. 24 moves a weight towards the normalised "
                             "returns J-hat of the episodes that resemble its strategy, so a start above the "
                             "J-hat of most episodes lowers the followed strategies and keeps the untried "
                             "ones ahead, and a start below it raises the followed ones [CHOICE: a "
                             "parameter the book does not have].")
                 .range(0, 1),
             tx::param::real("beta", "100",
                             "beta of Eq. 23, per unit of normalised return (> 0); larger follows the best "
                             "weight more greedily. Not given by the book.")
                 .range(1e-9, 1e9),
             tx::param::real("eta", "0.1",
                             "eta of Eq. 24, the learning rate: the weight changes of an episode sum to eta "
                             "(J-hat - w). Not given by the book.")
                 .range(0, 1),
             tx::param::real("tau", "0.2",
                             "Temperature of the soft-max policies pi_e and pi_x, in the units of the action "
                             "values (> 0).")
                 .range(1e-9, 1e12),
             tx::param::uint32("resample_steps", "10",
                               "Steps between draws of the followed strategy (Alg. 6.4 line 6; book 10).")
                 .range(1, 1000000),
             tx::param::real("gamma", "-1",
                             "gamma of the discounted return J and of Eq. 26; -1 uses the env's discount. "
                             "Must be below 1.")
                 .range(-1, 1)}};
  }

  explicit Leo(const tx::Context& ctx)
      : env_(ctx.env()),
        beta_(ctx.params().get_real("beta")),
        eta_(ctx.params().get_real("eta")),
        tau_(ctx.params().get_real("tau")),
        resample_(ctx.params().get<uint32_t>("resample_steps")),
        rng_(ctx.seed(), 0x6c656fULL) {
    const tx::Params& p = ctx.params();
    gamma_ = p.get_real("gamma");
    if (gamma_ < 0) {
      if (gamma_ != -1.0) p.fail("gamma", "expected -1 (the env's discount) or a value in [0, 1)");
      gamma_ = env_.discount;
    }
    if (!(gamma_ < 1))
      p.fail("gamma", "the normalised return of Eq. 26 needs gamma < 1 (got " + std::to_string(gamma_) +
                          (p.has("gamma") ? ")" : ", the env's discount); give gamma explicitly"));
    if (!(env_.reward_max > env_.reward_min))
      throw tx::InvalidArgument(ctx.instance_name() + ": the env's reward bounds are equal (" +
                                std::to_string(env_.reward_min) +
                                "), so no return can be normalised (Eq. 26)");
    read_strategies(ctx);
    if (p.get_bool("feature_strategies"))
      for (uint32_t i = 0; i < env_.num_features(); ++i)
        for (double sign : {1.0, -1.0}) add_feature(i, sign);
    if (strategies_.empty()) p.fail("strategies", "no strategies (and feature_strategies is false)");
    weights_.assign(strategies_.size(), p.get_real("initial_weight"));
    reset_episode();
  }

  Leo(const Leo& o)
      : tx::Explorer(o),
        env_(o.env_),
        beta_(o.beta_),
        eta_(o.eta_),
        tau_(o.tau_),
        gamma_(o.gamma_),
        resample_(o.resample_),
        rng_(o.rng_),
        strategies_(o.strategies_),
        names_(o.names_),
        weights_(o.weights_),
        log_sim_(o.log_sim_),
        log_pi_(o.log_pi_),
        actions_(o.actions_),
        have_policies_(o.have_policies_),
        step_(o.step_),
        discount_(o.discount_),
        ret_(o.ret_),
        current_(o.current_.load()) {}

  // --- acting ---------------------------------------------------------------

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return sample_softmax(values, n, tau_, rng);
  }

  uint32_t num_objectives() const override { return 1 + static_cast<uint32_t>(strategies_.size()); }
  uint32_t objective_stats_needed(uint32_t objective) const override {
    if (objective > 0) return strategies_[objective - 1].stats;
    uint32_t all = 0;  // pi_x follows whichever strategy is drawn
    for (const auto& s : strategies_) all |= s.stats;
    return all;
  }
  tx::PlanningReward objective_reward(uint32_t objective, const tx::PlanningStep& step) const override {
    if (objective == 0)  // Alg. 6.4 line 10: b + task
      return {1.0, policy_reward(strategies_[current_.load(std::memory_order_relaxed)], step).intrinsic};
    return policy_reward(strategies_[objective - 1], step);  // line 9
  }

  // Alg. 6.4 lines 9-11: keep every pi_e(s, .) for the similarity, draw from pi_x.
  uint32_t act(const double*, const double* values, uint32_t, uint32_t n, tx::Rng& rng) override {
    const size_t e_count = strategies_.size();
    log_pi_.resize(e_count * n);
    for (size_t e = 0; e < e_count; ++e) log_softmax(values + (e + 1) * n, n, tau_, &log_pi_[e * n]);
    actions_ = n;
    have_policies_ = true;
    return sample_softmax(values, n, tau_, rng);
  }

  // Alg. 6.4 lines 14-17 and 6-7.
  void observe(const tx::Experience& x) override {
    if (have_policies_ && x.action < actions_)
      for (size_t e = 0; e < strategies_.size(); ++e) log_sim_[e] += log_pi_[e * actions_ + x.action];
    have_policies_ = false;
    ret_ += discount_ * x.reward;
    discount_ *= gamma_;
    if (++step_ % resample_ == 0) draw_strategy();
  }

  // Alg. 6.3 line 6 with Eq. 26, then a new episode.
  void episode_end(double) override {
    const double lo = env_.reward_min / (1 - gamma_), hi = env_.reward_max / (1 - gamma_);
    const double j_hat = (ret_ - lo) / (hi - lo);
    const double top = *std::max_element(log_sim_.begin(), log_sim_.end());
    double total = 0;
    for (double l : log_sim_) total += std::exp(l - top);
    for (size_t e = 0; e < weights_.size(); ++e) {
      const double share = std::exp(log_sim_[e] - top) / total;
      weights_[e] += eta_ * share * (j_hat - weights_[e]);
    }
    reset_episode();
  }

  const void* extension(const char* id) const override {
    if (std::strcmp(id, TX_EXPLORER_EXT_STRATEGIES) != 0) return nullptr;
    static const tx_explorer_strategies_ext ext = [] {
      tx_explorer_strategies_ext e{};
      e.struct_size = sizeof(e);
      e.num_strategies = [](const void* self) {
        return static_cast<uint32_t>(tx::plugin_of<Leo>(self).strategies_.size());
      };
      e.strategy_name = [](const void* self, uint32_t i) -> const char* {
        const Leo& l = tx::plugin_of<Leo>(self);
        return i < l.names_.size() ? l.names_[i].c_str() : nullptr;
      };
      e.weight = [](const void* self, uint32_t i) {
        const Leo& l = tx::plugin_of<Leo>(self);
        return i < l.weights_.size() ? l.weights_[i] : std::numeric_limits<double>::quiet_NaN();
      };
      e.current = [](const void* self) { return tx::plugin_of<Leo>(self).current_.load(); };
      return e;
    }();
    return &ext;
  }

 private:
  // --- strategies -------------------------------------------------------------

  void read_strategies(const tx::Context& ctx) {
    const tx::Params& p = ctx.params();
    const tx_params_api* api = ctx.host().params_api();
    const tx_param_node* list = p.node("strategies");
    if (list == nullptr || api->type(list) == TX_NODE_NULL) {
      // The schema's default, read through the same rules as a written list.
      const std::vector<std::string> names = tx::parse::flow_list(p.get_string("strategies"));
      for (size_t i = 0; i < names.size(); ++i) add_named(ctx, names[i], nullptr, i);
      return;
    }
    if (api->type(list) != TX_NODE_LIST) p.fail("strategies", "expected a list of strategies");
    for (size_t i = 0; i < api->size(list); ++i) {
      const tx_param_node* item = api->at(list, i);
      if (api->type(item) == TX_NODE_SCALAR) add_named(ctx, api->scalar(item), item, i);
      else add_plugin(ctx, item, tx::parse_plugin_choice(api, item).name, i);
    }
  }

  // A scalar strategy: a preset, max:/min: of a feature, or an explorer.
  void add_named(const tx::Context& ctx, const std::string& name, const tx_param_node* item, size_t index) {
    const tx_params_api* api = ctx.host().params_api();
    auto fail = [&](const std::string& why) {
      if (item) throw tx::ParameterError(tx::node_where(api, item) + ": " + why);
      ctx.params().fail("strategies", why);
    };
    for (const auto& pre : kPresets)
      if (name == pre.name) {
        Strategy s;
        s.kind = Strategy::Kind::preset;
        s.name = name;
        s.v = pre.v;
        s.n = pre.n;
        s.u = pre.u;
        s.stats = (s.v != 0 ? TX_STATS_DISAGREEMENT : 0u) | (s.n != 0 ? TX_STATS_NOVELTY : 0u) |
                  (s.u != 0 ? TX_STATS_VISITS : 0u);
        push(std::move(s));
        return;
      }
    for (const char* prefix : {"max:", "min:"}) {
      if (name.rfind(prefix, 0) != 0) continue;
      const std::string feature = name.substr(4);
      for (uint32_t i = 0; i < env_.num_features(); ++i)
        if (env_.features[i].name == feature) {
          add_feature(i, prefix[1] == 'a' ? 1.0 : -1.0);
          return;
        }
      std::string known;
      for (const auto& f : env_.features) known += (known.empty() ? "" : ", ") + f.name;
      fail("strategy '" + name + "' names no feature of env '" + env_.name + "' (features: " + known + ")");
    }
    tx::FactoryView found;
    if (!ctx.host().find_plugin(name, found) || found.kind != TX_KIND_EXPLORER)
      fail("unknown strategy '" + name + "': neither a preset (" + preset_names() +
           "), max:<feature>, min:<feature> nor an explorer plugin");
    add_plugin(ctx, item, name, index);
  }

  // `item` is the strategy's plugin choice, or null for a default strategy
  // (a bare name); `index` its place in the list.
  void add_plugin(const tx::Context& ctx, const tx_param_node* item, const std::string& name, size_t index) {
    const tx_params_api* api = ctx.host().params_api();
    const std::string where = item ? tx::node_where(api, item) : ctx.params().where("strategies");
    tx::FactoryView found;
    // A file: in the choice is loaded by create_plugin_at; a name is checked
    // here so the message names the list item.
    if ((!item || tx::parse_plugin_choice(api, item).file.empty()) &&
        (!ctx.host().find_plugin(name, found) || found.kind != TX_KIND_EXPLORER))
      throw tx::ParameterError(where + ": unknown strategy '" + name + "': neither a preset (" + preset_names() +
                               "), max:<feature>, min:<feature> nor an explorer plugin");
    Strategy s;
    s.kind = Strategy::Kind::plugin;
    s.name = name;
    const uint64_t seed = tx::derive_seed(ctx.seed(), 100 + strategies_.size());
    s.explorer = item ? ctx.create_plugin_at(TX_KIND_EXPLORER, item, seed)
                      : ctx.create_named(TX_KIND_EXPLORER, name,
                                         ctx.params().path_of("strategies") + "[" + std::to_string(index) + "]",
                                         seed);
    const tx::ExplorerRef e(s.explorer);
    if (e.objectives_ext() || e.model_view_ext())
      throw tx::ParameterError(where + ": explorer '" + name +
                               "' plans objectives or a model view of its own and cannot be a LEO strategy");
    if (const auto* ext = e.planning_reward_ext()) {
      s.has_reward_ext = true;
      s.stats = ext->stats_needed(s.explorer.c()->instance);
    } else if (e.has_bonus()) {
      s.stats = kAllStats;  // a 1.0 bonus does not say what it reads
    } else {
      s.kind = Strategy::Kind::task;
    }
    push(std::move(s));
  }

  void add_feature(uint32_t i, double sign) {
    Strategy s;
    s.kind = Strategy::Kind::feature;
    s.name = (sign > 0 ? "max:" : "min:") + env_.features[i].name;
    s.feature = i;
    s.sign = sign;
    push(std::move(s));
  }

  void push(Strategy s) {
    names_.push_back(s.name);
    strategies_.push_back(std::move(s));
  }

  // What strategy s's own policy is planned on (Alg. 6.4 line 9).
  tx::PlanningReward policy_reward(const Strategy& s, const tx::PlanningStep& step) const {
    switch (s.kind) {
      case Strategy::Kind::task: return {1.0, 0.0};
      case Strategy::Kind::plugin: {
        const tx::ExplorerRef e(s.explorer);
        if (s.has_reward_ext) return e.planning_reward(step);
        return {1.0, e.planning_bonus(step.stats ? *step.stats : tx::ModelStats{})};
      }
      case Strategy::Kind::preset: {
        const tx::ModelStats st = step.stats ? *step.stats : tx::ModelStats{};
        return {0.0, s.v * st.disagreement + s.n * st.novelty + (st.visits == 0 ? s.u : 0.0)};
      }
      case Strategy::Kind::feature: {
        const tx::Feature& f = env_.features[s.feature];
        const double span = f.max - f.min;
        const double x = span > 0 ? (step.next_state[s.feature] - f.min) / span : 0.0;
        return {0.0, s.sign * x};
      }
    }
    return {};
  }

  // --- the bandit ---------------------------------------------------------------

  // Eq. 23.
  void draw_strategy() {
    const double low = *std::min_element(weights_.begin(), weights_.end());
    double total = 0;
    std::vector<double> p(weights_.size());
    for (size_t e = 0; e < p.size(); ++e) total += p[e] = std::exp(beta_ * (weights_[e] - low));
    double x = rng_.uniform() * total;
    uint32_t chosen = static_cast<uint32_t>(p.size() - 1);
    for (size_t e = 0; e < p.size(); ++e) {
      if (x < p[e]) {
        chosen = static_cast<uint32_t>(e);
        break;
      }
      x -= p[e];
    }
    current_.store(chosen, std::memory_order_relaxed);
  }

  // Alg. 6.4 lines 2-4, then the episode's first strategy.
  void reset_episode() {
    log_sim_.assign(strategies_.size(), 0.0);
    have_policies_ = false;
    step_ = 0;
    discount_ = 1;
    ret_ = 0;
    draw_strategy();
  }

  tx::EnvSpec env_;
  double beta_, eta_, tau_, gamma_ = 0.99;
  uint32_t resample_;
  tx::Rng rng_;  // the strategy draws
  std::vector<Strategy> strategies_;
  std::vector<std::string> names_;
  std::vector<double> weights_;
  std::vector<double> log_sim_;  // log sim_e of the episode so far
  std::vector<double> log_pi_;   // log pi_e(s, a) of the last act(), e-major
  uint32_t actions_ = 0;
  bool have_policies_ = false;
  uint64_t step_ = 0;
  double discount_ = 1, ret_ = 0;  // gamma^i and J
  // b, read by the planners' execution reward while act/observe may draw anew.
  std::atomic<uint32_t> current_{0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Leo)
