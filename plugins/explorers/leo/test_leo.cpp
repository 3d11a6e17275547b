// The leo explorer through the real ABI: its objectives (pi_x on the task
// plus the drawn strategy's intrinsic reward, pi_e on each strategy's own),
// the weights after scripted episodes equal Eq. 24 (with Eq. 25's
// similarities and Eq. 26's normalised return) computed by hand, strategy
// draws follow Eq. 23 every resample_steps steps (fixed seed, 5 sigma), and
// bad strategy lists are refused naming the list item.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

constexpr uint32_t kActions = 2;

// Features x in [0, 10] and fuel in [0, 60], rewards in [-1, 1], discount 0.9.
struct Leo {
  txexplorer_test::Crafted crafted{
      txexplorer_test::grid_spec({"left", "right"}, -1, 1, {{"x", 0, 10, true}, {"fuel", 0, 60, true}})};
  tx::Object object;
  explicit Leo(const std::string& yaml, uint64_t seed = 1) : object(crafted.explorer("leo", yaml, seed)) {}
  tx::ExplorerRef ref() const { return tx::ExplorerRef(object); }
  const tx_explorer_strategies_ext* strategies() const {
    return static_cast<const tx_explorer_strategies_ext*>(object.extension(TX_EXPLORER_EXT_STRATEGIES));
  }
  uint32_t count() const { return strategies()->num_strategies(object.c()->instance); }
  double weight(uint32_t e) const { return strategies()->weight(object.c()->instance, e); }
  uint32_t current() const { return strategies()->current(object.c()->instance); }
  std::string name(uint32_t e) const { return strategies()->strategy_name(object.c()->instance, e); }
  // One step: act on `values` (objectives x actions), then observe `action`.
  void step(const std::vector<double>& values, uint32_t action, double reward) const {
    tx::Rng rng(9);
    const double s[2] = {3, 30};
    ref().act(s, values.data(), static_cast<uint32_t>(values.size() / kActions), kActions, rng);
    ref().observe(tx::Experience{{3, 30}, {}, action, {4, 29}, reward, false});
  }
};

double log_softmax_at(const std::vector<double>& q, double tau, uint32_t a) {
  double z = 0;
  for (double x : q) z += std::exp(x / tau);
  return q[a] / tau - std::log(z);
}

const char* kTwo =
    "{strategies: [greedy, {name: vanir, params: {v: 0, n: 5, task_reward: replace}}], "
    "feature_strategies: false, beta: 2, eta: 0.5, tau: 1, gamma: 0.9}";

TEST(Leo, ObjectivesAreTheExecutionPolicyAndEachStrategy) {
  Leo leo(kTwo);
  ASSERT_NE(leo.ref().objectives_ext(), nullptr);
  ASSERT_EQ(leo.count(), 2u);
  EXPECT_EQ(leo.name(0), "greedy");
  EXPECT_EQ(leo.name(1), "vanir");
  EXPECT_EQ(leo.ref().num_objectives(), 3u);
  EXPECT_EQ(leo.ref().objective_stats_needed(1), 0u);                 // greedy: the task reward
  EXPECT_EQ(leo.ref().objective_stats_needed(2), TX_STATS_NOVELTY);   // vanir n
  EXPECT_EQ(leo.ref().objective_stats_needed(0), TX_STATS_NOVELTY);   // pi_x: either
  tx::ModelStats st;
  st.novelty = 0.3;
  const double s[2] = {3, 30}, next[2] = {4, 29};
  const tx::PlanningStep step = txexplorer_test::step_of(s, next, -1, &st);
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(1, step).of(-1), -1.0);  // pi_greedy: task
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(2, step).of(-1), 1.5);   // pi_vanir: 5 delta alone
  // pi_x: task + the intrinsic reward of the strategy followed now.
  const double intrinsic_of_current = leo.current() == 1 ? 1.5 : 0.0;
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(0, step).of(-1), -1.0 + intrinsic_of_current);
}

// Two scripted episodes from the start weight w0; after each, the weights
// equal Eq. 24 worked by hand.
void expect_weights_follow_equation24(const std::string& yaml, double w0) {
  Leo leo(yaml);
  const double tau = 1, eta = 0.5, gamma = 0.9, rmin = -1, rmax = 1;
  // Per step: the values of pi_x, pi_greedy and pi_vanir, the action taken, the reward.
  struct Step {
    std::vector<double> x, greedy, vanir;
    uint32_t action;
    double reward;
  };
  const std::vector<Step> episode1 = {{{0, 1}, {2.0, -1.0}, {0.5, 0.0}, 0, -1.0},
                                      {{0, 1}, {0.0, 0.3}, {-2.0, 1.0}, 1, 0.5},
                                      {{3, 1}, {1.0, 1.0}, {0.0, 4.0}, 1, 1.0}};
  const std::vector<Step> episode2 = {{{0, 0}, {-1.0, 3.0}, {2.0, 2.5}, 0, -0.5},
                                      {{0, 0}, {0.0, 0.0}, {5.0, -5.0}, 0, -1.0}};
  std::vector<double> w = {w0, w0};  // Alg. 6.3 line 2
  EXPECT_EQ(leo.weight(0), w0);
  EXPECT_EQ(leo.weight(1), w0);
  for (const auto* episode : {&episode1, &episode2}) {
    double sim_greedy = 1, sim_vanir = 1, J = 0, discount = 1;
    for (const Step& st : *episode) {
      std::vector<double> values = st.x;
      values.insert(values.end(), st.greedy.begin(), st.greedy.end());
      values.insert(values.end(), st.vanir.begin(), st.vanir.end());
      leo.step(values, st.action, st.reward);
      sim_greedy *= std::exp(log_softmax_at(st.greedy, tau, st.action));  // Eq. 25
      sim_vanir *= std::exp(log_softmax_at(st.vanir, tau, st.action));
      J += discount * st.reward;  // Alg. 6.4 line 16
      discount *= gamma;
    }
    leo.ref().episode_end(J);
    const double lo = rmin / (1 - gamma), hi = rmax / (1 - gamma);
    const double j_hat = (J - lo) / (hi - lo);  // Eq. 26
    const double total = sim_greedy + sim_vanir;
    w[0] += eta * sim_greedy / total * (j_hat - w[0]);  // Eq. 24
    w[1] += eta * sim_vanir / total * (j_hat - w[1]);
    EXPECT_NEAR(leo.weight(0), w[0], 1e-12);
    EXPECT_NEAR(leo.weight(1), w[1], 1e-12);
  }
  EXPECT_NE(w[0], w[1]) << "the script must separate the weights for the test to mean anything";
}

TEST(Leo, WeightsAfterScriptedEpisodesAreEquation24) { expect_weights_follow_equation24(kTwo, 1.0); }

// From a start below the episodes' J-hat, Eq. 24 raises the followed
// strategy's weight instead of lowering it.
TEST(Leo, InitialWeightIsTheStartOfEquation24) {
  std::string yaml = kTwo;
  yaml.insert(yaml.size() - 1, ", initial_weight: 0.2");
  expect_weights_follow_equation24(yaml, 0.2);
  Leo from_zero("{strategies: [greedy, boltzmann], feature_strategies: false, eta: 0.5, tau: 1, gamma: 0.9, "
                "initial_weight: 0}");
  from_zero.step({0, 0, 5, -5, 0, 0}, 0, 1.0);  // greedy's policy is the action taken
  from_zero.ref().episode_end(1.0);
  EXPECT_GT(from_zero.weight(0), from_zero.weight(1));
  EXPECT_GT(from_zero.weight(1), 0.0);
}

// Eq. 23 from the learnt weights, one draw every resample_steps steps.
TEST(Leo, StrategiesAreDrawnByEquation23EveryResampleSteps) {
  Leo leo("{strategies: [greedy, boltzmann, vanir_novelty_only], feature_strategies: false, beta: 3, eta: 0.9, "
          "tau: 1, gamma: 0.9, resample_steps: 4}",
          21);
  // Separate the weights with one scripted episode.
  leo.step({0, 0, 5, -5, 0, 0, -5, 5}, 0, 1.0);
  leo.ref().episode_end(0);
  std::vector<double> w(3);
  for (uint32_t e = 0; e < 3; ++e) w[e] = leo.weight(e);
  ASSERT_GT(std::fabs(w[0] - w[1]), 0.1);
  const double low = std::min({w[0], w[1], w[2]});
  std::vector<double> p(3);
  double z = 0;
  for (uint32_t e = 0; e < 3; ++e) z += p[e] = std::exp(3 * (w[e] - low));
  for (double& x : p) x /= z;
  constexpr int kDraws = 20000;
  std::vector<int> counts(3, 0);
  uint32_t last = leo.current();
  int changes_between = 0;
  for (int d = 0; d < kDraws; ++d) {
    for (int i = 0; i < 4; ++i) {
      if (i > 0) changes_between += leo.current() != last;
      leo.ref().observe(tx::Experience{{3, 30}, {}, 0, {4, 29}, 0.0, false});
    }
    last = leo.current();
    ++counts[last];
  }
  EXPECT_EQ(changes_between, 0) << "the strategy changed between draws";
  for (uint32_t e = 0; e < 3; ++e) {
    const double sd = std::sqrt(kDraws * p[e] * (1 - p[e]));
    EXPECT_NEAR(counts[e], kDraws * p[e], 5 * sd) << "strategy " << e << " p " << p[e];
  }
}

TEST(Leo, DefaultsAreTheBooksStrategiesAndFeatureStrategies) {
  Leo leo("{}");
  ASSERT_EQ(leo.count(), 8u);  // 4 + 2n, n = 2
  const std::vector<std::string> names = {"greedy", "vanir_variance_only", "vanir_novelty_only",
                                          "vanir_unvisited_only", "max:x", "min:x", "max:fuel", "min:fuel"};
  for (uint32_t e = 0; e < 8; ++e) EXPECT_EQ(leo.name(e), names[e]);
  for (uint32_t e = 0; e < 8; ++e) EXPECT_EQ(leo.weight(e), 1.0);
  // A feature strategy rewards the next state's normalised feature value.
  const double s[2] = {3, 30}, next[2] = {4, 15};
  tx::ModelStats st;
  const tx::PlanningStep step = txexplorer_test::step_of(s, next, -1, &st);
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(1 + 6, step).of(-1), 0.25);
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(1 + 5, step).of(-1), -0.4);
  // The presets' intrinsic rewards: UNVISITED only pays 5 for an unvisited state-action.
  st.visits = 0;
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(1 + 3, step).of(-1), 5.0);
  st.visits = 2;
  EXPECT_DOUBLE_EQ(leo.ref().objective_reward(1 + 3, step).of(-1), 0.0);
}

void expect_refused(const std::string& yaml, const std::vector<std::string>& parts) {
  try {
    Leo leo(yaml);
    ADD_FAILURE() << "accepted " << yaml;
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "no '" << p << "' in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(Leo, BadStrategiesRefusedNamingTheListItem) {
  expect_refused("{strategies: [greedy, vanir_medium_vn]}",
                 {"agent.explorer parameters:1:", "strategies[1]", "unknown strategy 'vanir_medium_vn'", "vanir_low_vn"});
  expect_refused("{strategies: [greedy, {name: no_such_explorer}]}",
                 {"strategies[1]", "unknown strategy 'no_such_explorer'"});
  expect_refused("{strategies: [max:height]}", {"strategies[0]", "no feature", "x, fuel"});
  expect_refused("{strategies: [greedy, leo]}", {"strategies[1]", "cannot be a LEO strategy"});
  expect_refused("{strategies: [{name: texplore_ee, params: {v_min: 0}}]}", {"strategies[0]", "texplore_ee"});
  expect_refused("{strategies: [], feature_strategies: false}", {"strategies", "no strategies"});
  expect_refused("{gamma: 1}", {"gamma", "gamma < 1"});
  expect_refused("{initial_weight: 1.5}", {"initial_weight"});
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(LeoConformance, "leo", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(LeoPluginsConformance, "leo",
                              "{strategies: [boltzmann, {name: variance_bonus, params: {v: 10}}], "
                              "feature_strategies: false}",
                              "fuel_world", "{}");
