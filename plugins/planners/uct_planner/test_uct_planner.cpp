// Behaviour of uct_planner through the real ABI: the optimal first action on
// a small known MDP, UCT-RESET, terminal handling, λ-returns, k-action
// histories in the table, budgets, and concurrent plan() calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t NORTH = 0, SOUTH = 1, EAST = 2, WEST = 3;  // two_rooms' order

tx::Experience exp1(std::vector<double> s, uint32_t a, std::vector<double> next, double r,
                    bool term, std::vector<uint32_t> h = {}) {
  tx::Experience e;
  e.state = std::move(s);
  e.history = std::move(h);
  e.action = a;
  e.next_state = std::move(next);
  e.reward = r;
  e.terminal = term;
  return e;
}

tx::EnvSpec one_state_spec(uint32_t actions, double discount = 0.5) {
  tx::EnvSpec s;
  s.name = "one_state";
  s.features = {{"x", 0, 2, true}};
  for (uint32_t a = 0; a < actions; ++a) s.actions.push_back("a" + std::to_string(a));
  s.reward_min = 0;
  s.reward_max = 1;
  s.discount = discount;
  return s;
}

// One state, two actions, every step terminal: model `before` pays 0 for
// both actions, `after` pays 1 for action 0; `planner` has planned on
// `before` with 2000 rollouts, so its counts are high.
struct ChangedModel {
  tx::Object before, after, planner;
};

class UctTest : public ::testing::Test {
 protected:
  bool have(const char* name) { return rt_.find(name) != nullptr; }

  tx::Object make(tx_kind kind, const char* name, const tx::EnvSpec& spec, const std::string& params,
                  uint32_t k = 0, uint64_t seed = 1) {
    mirrors_.push_back(std::make_unique<tx::EnvSpecMirror>(spec));
    texplore::CreateRequest req;
    req.params_yaml = params;
    req.seed = seed;
    req.env = mirrors_.back()->c();
    req.history_length = k;
    return rt_.create(kind, name, req);
  }
  ChangedModel changed_model_after_long_planning() {
    const auto spec = one_state_spec(2);
    ChangedModel c{model(spec), model(spec), planner(spec, "{reset_count: 2, alpha_pseudo_count: 1}")};
    tx::ModelRef(c.before).update({exp1({0}, 0, {0}, 0, true), exp1({0}, 1, {0}, 0, true)});
    tx::ModelRef(c.after).update({exp1({0}, 0, {0}, 1, true), exp1({0}, 1, {0}, 0, true)});
    const double s[1] = {0};
    tx::Rng rng(3);
    tx::PlannerRef(c.planner).plan(c.before.c(), nullptr, s, nullptr, 0, 2000, 0, rng);
    return c;
  }
  tx::Object planner(const tx::EnvSpec& spec, const std::string& params, uint32_t k = 0) {
    return make(TX_KIND_PLANNER, "uct_planner", spec, params, k);
  }
  // An exact model: the lead's tabular model, without R-MAX optimism, so
  // that unvisited state-actions are unknown rather than rewarding.
  tx::Object model(const tx::EnvSpec& spec, uint32_t k = 0,
                   const std::string& yaml = "{optimistic: false, nbins: 0}") {
    return make(TX_KIND_MODEL, "tabular_model", spec, yaml, k);
  }

  // Every transition of the deterministic Two Room (all walkable non-goal
  // cells x 4 actions), read from the env plugin itself.
  std::vector<tx::Experience> two_rooms_transitions(tx::EnvSpec& spec) {
    std::vector<tx::Experience> out;
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 11; ++c) {
        if (c == 5 && r != 2) continue;
        if (r == 1 && c == 1) continue;
        texplore::CreateRequest req;
        req.params_yaml = "{stochastic: false, start: [" + std::to_string(r) + ", " +
                          std::to_string(c) + "]}";
        tx::Object env = rt_.create(TX_KIND_ENV, "two_rooms", req);
        tx::EnvRef e(env);
        spec = e.spec();
        for (uint32_t a = 0; a < 4; ++a) {
          double s[2], next[2];
          e.reset(1, s);
          const tx::StepResult res = e.step(a, next);
          out.push_back(exp1({s[0], s[1]}, a, {next[0], next[1]}, res.reward, res.terminated));
        }
      }
    return out;
  }

  // The exact model of the deterministic Two Room, every transition known.
  tx::Object known_two_rooms(tx::EnvSpec& spec) {
    const auto data = two_rooms_transitions(spec);
    tx::Object m = model(spec);
    tx::ModelRef(m).update(data);
    return m;
  }

  texplore::Runtime rt_;
  std::vector<std::unique_ptr<tx::EnvSpecMirror>> mirrors_;
};

#define REQUIRE_PLUGIN(name) \
  if (!have(name)) GTEST_SKIP() << "plugin '" << name << "' not built yet"

// The book's UCT(λ) on an exact model of the deterministic Two Room: from
// (2, 6), east of the doorway, WEST is the only optimal first action (5 steps
// to the goal: value -(1 + .99 + .99^2 + .99^3 + .99^4) = -4.90).
void expect_optimal_two_rooms_policy(const tx::Object& m, const tx::Object& p, bool exact) {
  tx::PlannerRef P(p);
  tx::Rng rng(7);
  const double s[2] = {2, 6};
  EXPECT_EQ(P.plan(m.c(), nullptr, s, nullptr, 0, 4000, 0, rng), 4000u);
  double q[4];
  P.action_values(s, nullptr, 0, q);
  const uint32_t best = static_cast<uint32_t>(std::max_element(q, q + 4) - q);
  EXPECT_EQ(best, WEST) << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
  EXPECT_NEAR(q[WEST], -4.90, 1.0);
  for (uint32_t a : {NORTH, SOUTH, EAST}) EXPECT_LT(q[a], q[WEST] - 0.3);
  if (!exact) return;
  // Next to the goal, SOUTH enters it: value 0 for a step of reward 0.
  const double near[2] = {2, 1};
  P.plan(m.c(), nullptr, near, nullptr, 0, 500, 0, rng);
  P.action_values(near, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), SOUTH);
  EXPECT_NEAR(q[SOUTH], 0.0, 1e-9);
}

TEST_F(UctTest, FindsOptimalFirstActionOnTwoRooms) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("tabular_model");
  tx::EnvSpec spec;
  const auto data = two_rooms_transitions(spec);
  ASSERT_EQ(data.size(), 50u * 4u);
  tx::Object m = model(spec);
  tx::ModelRef(m).update(data);
  expect_optimal_two_rooms_policy(m, planner(spec, "{max_depth: 40, nbins: 0}"), true);
}

// The same on TEXPLORE's own model, learnt by C4.5 trees from every
// transition. The trees need not be exact next to the goal (a leaf may keep
// two cells whose rewards differ), so only the first action is checked.
TEST_F(UctTest, FindsOptimalFirstActionOnLearnedTexploreModel) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("c45_tree");
  tx::EnvSpec spec;
  const auto data = two_rooms_transitions(spec);
  tx::Object m = make(TX_KIND_MODEL, "texplore_model", spec, "{learner: c45_tree}");
  tx::ModelRef(m).update(data);
  expect_optimal_two_rooms_policy(m, planner(spec, "{max_depth: 40, nbins: 0}"), false);
}

// UCT-RESET: after many rollouts the counts are high and a running-average
// update barely moves; after model_changed() the counts are reset_count and
// the values follow a changed model within a few rollouts.
TEST_F(UctTest, ResetLowersCounts) {
  REQUIRE_PLUGIN("tabular_model");
  ChangedModel c = changed_model_after_long_planning();
  tx::Object& p = c.planner;
  tx::Object& b = c.after;
  const double s[1] = {0};
  tx::Object reset = p;  // deep copy through the host, counts included
  tx::PlannerRef(reset).model_changed();
  double q_keep[2], q_reset[2];
  tx::PlannerRef(p).action_values(s, nullptr, 0, q_keep);
  tx::PlannerRef(reset).action_values(s, nullptr, 0, q_reset);
  EXPECT_EQ(q_keep[0], q_reset[0]);  // a reset keeps the values
  EXPECT_EQ(q_keep[0], 0.0);
  tx::Rng r1(9), r2(9);
  tx::PlannerRef(p).plan(b.c(), nullptr, s, nullptr, 0, 20, 0, r1);
  tx::PlannerRef(reset).plan(b.c(), nullptr, s, nullptr, 0, 20, 0, r2);
  tx::PlannerRef(p).action_values(s, nullptr, 0, q_keep);
  tx::PlannerRef(reset).action_values(s, nullptr, 0, q_reset);
  // A running average (alpha_pseudo_count 1): about 10 / 1010 without the
  // reset, about 10 / 12 after it.
  EXPECT_LT(q_keep[0], 0.05);
  EXPECT_GT(q_reset[0], 0.5);
  EXPECT_EQ(q_keep[1], 0.0);
  EXPECT_EQ(q_reset[1], 0.0);
}

// UCT-RESET is applied lazily, when an entry is next used: a reset that is
// still pending travels with a copy, and resetting twice equals resetting once.
TEST_F(UctTest, PendingResetSurvivesCopyAndRepeatsAreIdempotent) {
  REQUIRE_PLUGIN("tabular_model");
  ChangedModel c = changed_model_after_long_planning();
  tx::Object& once = c.planner;
  tx::Object& b = c.after;
  const double s[1] = {0};
  tx::Object twice = once;
  tx::PlannerRef(once).model_changed();
  tx::PlannerRef(twice).model_changed();
  tx::PlannerRef(twice).model_changed();
  tx::Object copied = once;  // copied with its reset not yet applied to any entry
  double q_once[2], q_twice[2], q_copied[2];
  tx::Rng r1(9), r2(9), r3(9);
  tx::PlannerRef(once).plan(b.c(), nullptr, s, nullptr, 0, 20, 0, r1);
  tx::PlannerRef(twice).plan(b.c(), nullptr, s, nullptr, 0, 20, 0, r2);
  tx::PlannerRef(copied).plan(b.c(), nullptr, s, nullptr, 0, 20, 0, r3);
  tx::PlannerRef(once).action_values(s, nullptr, 0, q_once);
  tx::PlannerRef(twice).action_values(s, nullptr, 0, q_twice);
  tx::PlannerRef(copied).action_values(s, nullptr, 0, q_copied);
  EXPECT_GT(q_once[0], 0.5);  // the reset took effect (about 10 / 12)
  EXPECT_EQ(q_once[0], q_twice[0]);
  EXPECT_EQ(q_once[0], q_copied[0]);
  EXPECT_EQ(q_once[1], q_copied[1]);
}

// A predicted terminal ends the rollout with nothing after it: with alpha 1
// the value of the terminating action is its reward exactly.
TEST_F(UctTest, TerminalEndsRollout) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object b = model(spec);
  tx::ModelRef(b).update({exp1({0}, 0, {0}, 1, true), exp1({0}, 1, {0}, 0, false)});
  tx::Object p = planner(spec, "{alpha: 1, max_depth: 50}");
  const double s[1] = {0};
  tx::Rng rng(1);
  tx::PlannerRef(p).plan(b.c(), nullptr, s, nullptr, 0, 300, 0, rng);
  double q[2];
  tx::PlannerRef(p).action_values(s, nullptr, 0, q);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  // Action 1 loops in place with reward 0; its value is γ times the λ-return
  // from the same state, which lies between 0 and γ * 1.
  EXPECT_GT(q[1], 0.0);
  EXPECT_LE(q[1], 0.5 + 1e-12);
}

// Alg. A.2 line 39 on a two-step chain: state 0 -> state 1 (r = 0), then at
// state 1 action 0 ends with r = 1, action 1 ends with r = 0. With alpha 1
// the root's value is γ times the last λ-return from state 1: either
// λ·1 + (1-λ)·1 (action 0 taken) or λ·0 + (1-λ)·max Q(1) = (1-λ).
TEST_F(UctTest, LambdaReturn) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec);
  tx::ModelRef(m).update({exp1({0}, 0, {1}, 0, false), exp1({0}, 1, {1}, 0, false),
                          exp1({1}, 0, {1}, 1, true), exp1({1}, 1, {1}, 0, true)});
  for (double lambda : {0.0, 0.5, 1.0}) {
    tx::Object p = planner(spec, "{alpha: 1, lambda: " + std::to_string(lambda) + "}");
    const double s0[1] = {0}, s1[1] = {1};
    tx::Rng rng(5);
    tx::PlannerRef(p).plan(m.c(), nullptr, s0, nullptr, 0, 200, 0, rng);
    double q0[2], q1[2];
    tx::PlannerRef(p).action_values(s1, nullptr, 0, q1);
    EXPECT_DOUBLE_EQ(q1[0], 1.0);
    EXPECT_DOUBLE_EQ(q1[1], 0.0);
    tx::PlannerRef(p).action_values(s0, nullptr, 0, q0);
    for (double v : q0) {
      const bool ok = std::fabs(v - 0.5) < 1e-12 || std::fabs(v - 0.5 * (1 - lambda)) < 1e-12;
      EXPECT_TRUE(ok) << "lambda " << lambda << ": " << v;
    }
  }
}

// The learning-rate schedule m / (c + m) (c before the visit), and the
// code's first-visit-only variant, on a one-action self-loop with reward 1
// (γ = 0.5, λ = 1, max_depth 3): the sampled returns are 1, 1.5 and 1.75,
// applied deepest first.
TEST_F(UctTest, LearningRateScheduleAndFirstVisitOnly) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(1);
  tx::Object m = model(spec);
  tx::ModelRef(m).update({exp1({0}, 0, {0}, 1, false)});
  const double s[1] = {0};
  auto value = [&](const std::string& params) {
    tx::Object p = planner(spec, params);
    tx::Rng rng(1);
    tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 1, 0, rng);
    double q[1];
    tx::PlannerRef(p).action_values(s, nullptr, 0, q);
    return q[0];
  };
  // m = 1: alphas 1/2, 1/3, 1/4.
  const double every = ((0.5 + (1.5 - 0.5) / 3.0) * 3.0 / 4.0) + 1.75 / 4.0;
  EXPECT_NEAR(value("{lambda: 1, max_depth: 3, alpha_pseudo_count: 1}"), every, 1e-12);
  // First occurrence only: the root's single update, alpha 1/2.
  EXPECT_NEAR(value("{lambda: 1, max_depth: 3, alpha_pseudo_count: 1, first_visit_only: true}"),
              0.875, 1e-12);
  // The code's m = 10: alphas 10/11, 10/12, 10/13.
  double q = 0, c = 1;
  for (double ret : {1.0, 1.5, 1.75}) {
    q += 10.0 / (c + 10.0) * (ret - q);
    c += 1;
  }
  EXPECT_NEAR(value("{lambda: 1, max_depth: 3}"), q, 1e-12);
}

// At max_depth the book's value is 0; the code's variant bootstraps from
// max_a Q there. Action 1 ends with reward 1, action 0 loops with reward 0.
TEST_F(UctTest, MaxDepthValue) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec);
  tx::ModelRef(m).update({exp1({0}, 0, {0}, 0, false), exp1({0}, 1, {0}, 1, true)});
  const double s[1] = {0};
  for (const char* mode : {"zero", "max_q"}) {
    tx::Object p = planner(spec, std::string("{alpha: 1, max_depth: 1, max_depth_value: ") + mode + "}");
    tx::Rng rng(3);
    tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 100, 0, rng);
    double q[2];
    tx::PlannerRef(p).action_values(s, nullptr, 0, q);
    EXPECT_EQ(q[1], 1.0) << mode;
    EXPECT_EQ(q[0], std::string(mode) == "zero" ? 0.0 : 0.5) << mode;
  }
}

// The table is keyed by (DISCRETIZE(s), h): values planned with one history
// are not those of another, nor of the short history.
TEST_F(UctTest, HistoryIsPartOfTheState) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec, 1);
  tx::ModelRef(m).update({exp1({0}, 0, {0}, 1, true, {0}), exp1({0}, 1, {0}, 0, true, {0}),
                          exp1({0}, 0, {0}, 1, true, {1}), exp1({0}, 1, {0}, 0, true, {1})});
  tx::Object p = planner(spec, "{alpha: 1}", 1);
  const double s[1] = {0};
  const uint32_t h0[1] = {0}, h1[1] = {1};
  tx::Rng rng(2);
  tx::PlannerRef(p).plan(m.c(), nullptr, s, h1, 1, 50, 0, rng);
  double q[2];
  tx::PlannerRef(p).action_values(s, h1, 1, q);
  EXPECT_EQ(q[0], 1.0);
  tx::PlannerRef(p).action_values(s, h0, 1, q);
  EXPECT_EQ(q[0], 0.0);
  tx::PlannerRef(p).action_values(s, nullptr, 0, q);
  EXPECT_EQ(q[0], 0.0);
}

// Alg. A.2 lines 31-34: the action just taken becomes the most recent entry
// of the history and the oldest one falls off (k = 2).
TEST_F(UctTest, RolloutsPushActionsOntoTheHistory) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec, 2);
  std::vector<tx::Experience> data;
  for (uint32_t a = 0; a < 2; ++a) {
    data.push_back(exp1({0}, a, {1}, 0, false, {1, 0}));
    data.push_back(exp1({1}, 0, {1}, 1, true, {a, 1}));  // after (0, [1, 0]) and action a
    data.push_back(exp1({1}, 1, {1}, 0, true, {a, 1}));
  }
  tx::ModelRef(m).update(data);
  tx::Object p = planner(spec, "{alpha: 1}", 2);
  const double s0[1] = {0}, s1[1] = {1};
  const uint32_t h[2] = {1, 0};
  tx::Rng rng(4);
  tx::PlannerRef(p).plan(m.c(), nullptr, s0, h, 2, 100, 0, rng);
  double q[2];
  for (uint32_t a = 0; a < 2; ++a) {
    const uint32_t after[2] = {a, 1};
    tx::PlannerRef(p).action_values(s1, after, 2, q);
    EXPECT_EQ(q[0], 1.0) << "history [" << a << ", 1]";
  }
  tx::PlannerRef(p).action_values(s1, h, 2, q);
  EXPECT_EQ(q[0], 0.0);
}

// DISCRETIZE: states in the same bin share values, states in other bins do not.
TEST_F(UctTest, ContinuousStatesShareBins) {
  REQUIRE_PLUGIN("tabular_model");
  tx::EnvSpec spec = one_state_spec(2);
  spec.features = {{"x", 0, 1, false}};
  tx::Object m = model(spec, 0, "{optimistic: false, nbins: 10}");
  tx::ModelRef(m).update({exp1({0.52}, 0, {0.52}, 1, true), exp1({0.52}, 1, {0.52}, 0, true)});
  tx::Object p = planner(spec, "{alpha: 1, nbins: 10}");
  const double s[1] = {0.52}, same_bin[1] = {0.58}, other_bin[1] = {0.61};
  tx::Rng rng(2);
  tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 30, 0, rng);
  double q[2];
  tx::PlannerRef(p).action_values(same_bin, nullptr, 0, q);
  EXPECT_EQ(q[0], 1.0);
  tx::PlannerRef(p).action_values(other_bin, nullptr, 0, q);
  EXPECT_EQ(q[0], 0.0);
}

TEST_F(UctTest, UnknownModelLeavesValuesAtZero) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec);  // never trained
  tx::Object p = planner(spec, "{}");
  const double s[1] = {0};
  tx::Rng rng(2);
  EXPECT_EQ(tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 25, 0, rng), 25u);
  double q[2] = {5, 5};
  tx::PlannerRef(p).action_values(s, nullptr, 0, q);
  EXPECT_EQ(q[0], 0.0);
  EXPECT_EQ(q[1], 0.0);
}

// Budgets on the host clock; the virtual clock makes this deterministic.
TEST_F(UctTest, DeadlineBudget) {
  REQUIRE_PLUGIN("tabular_model");
  rt_.use_virtual_clock(true);
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec);
  tx::ModelRef(m).update({exp1({0}, 0, {0}, 1, true), exp1({0}, 1, {0}, 0, true)});
  tx::Object p = planner(spec, "{}");
  const double s[1] = {0};
  tx::Rng rng(2);
  const uint64_t now = rt_.now_ns();
  EXPECT_EQ(tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 0, now, rng), 0u);
  EXPECT_EQ(tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 7, now + 1000, rng), 7u);
  EXPECT_THROW(tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 0, 0, rng), tx::Error);
}

// Parallel rollouts (RTMBA's planning threads) on one planner while the act
// thread reads values and the model thread resets counts.
TEST_F(UctTest, ConcurrentPlanIsSafeAndSensible) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("tabular_model");
  tx::EnvSpec spec;
  tx::Object m = known_two_rooms(spec);
  tx::Object p = planner(spec, "{max_depth: 40, nbins: 0}");
  const double s[2] = {2, 6};
  std::atomic<bool> stop{false};
  std::atomic<int> finished{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      tx::Rng rng(100 + t);
      for (int round = 0; round < 4; ++round)
        tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 600, 0, rng);
      ++finished;
    });
  std::thread actor([&] {
    double q[4];
    while (!stop.load()) {
      tx::PlannerRef(p).action_values(s, nullptr, 0, q);
      for (double v : q) ASSERT_TRUE(std::isfinite(v));
      std::this_thread::yield();
    }
  });
  std::thread learner([&] {
    for (int i = 0; i < 3 && finished.load() < 2; ++i) {
      tx::PlannerRef(p).model_changed();
      std::this_thread::yield();
    }
  });
  for (auto& th : threads) th.join();
  learner.join();
  stop = true;
  actor.join();
  double q[4];
  tx::PlannerRef(p).action_values(s, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), WEST)
      << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
  for (double v : q) {
    EXPECT_LE(v, 0.0);
    EXPECT_GE(v, -100.0);
  }
}

// An explorer without a planning bonus (greedy) leaves the rollouts exactly
// as without an explorer. (Explorers with a bonus are tested with them.)
TEST_F(UctTest, ExplorerWithoutBonusChangesNothing) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("tabular_model");
  REQUIRE_PLUGIN("greedy");
  tx::EnvSpec spec;
  const auto data = two_rooms_transitions(spec);
  tx::Object m = model(spec);
  tx::ModelRef(m).update(data);
  tx::Object ex = make(TX_KIND_EXPLORER, "greedy", spec, "{}");
  tx::Object a = planner(spec, "{max_depth: 40, nbins: 0}");
  tx::Object b = planner(spec, "{max_depth: 40, nbins: 0}");
  const double s[2] = {2, 6};
  tx::Rng r1(5), r2(5);
  tx::PlannerRef(a).plan(m.c(), nullptr, s, nullptr, 0, 300, 0, r1);
  tx::PlannerRef(b).plan(m.c(), ex.c(), s, nullptr, 0, 300, 0, r2);
  double qa[4], qb[4];
  tx::PlannerRef(a).action_values(s, nullptr, 0, qa);
  tx::PlannerRef(b).action_values(s, nullptr, 0, qb);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(qa[i], qb[i]);
}

// The stats of a repeated (s, h, a) are reused within one plan() call; the
// values must be those of asking the model at every simulated step.
TEST_F(UctTest, CachedStatsPlanExactlyAsAskingEveryStep) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("texplore_model");
  REQUIRE_PLUGIN("random_forest");
  REQUIRE_PLUGIN("vanir");
  tx::EnvSpec spec;
  auto data = two_rooms_transitions(spec);
  data.resize(data.size() / 3);  // a partial model: the members disagree
  tx::Object m = make(TX_KIND_MODEL, "texplore_model", spec,
                      "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6}}}");
  tx::ModelRef(m).update(data);
  tx::Object ex = make(TX_KIND_EXPLORER, "vanir", spec, "{v: 5, n: 5, u: 1}");
  tx::Object cached = planner(spec, "{max_depth: 40}");
  tx::Object asking = planner(spec, "{max_depth: 40, stats_cache: false}");
  const std::array<std::array<double, 2>, 2> starts{{{2, 6}, {4, 9}}};
  for (const auto& start : starts) {
    const double* s = start.data();
    tx::Rng r1(11), r2(11);
    tx::PlannerRef(cached).plan(m.c(), ex.c(), s, nullptr, 0, 400, 0, r1);
    tx::PlannerRef(asking).plan(m.c(), ex.c(), s, nullptr, 0, 400, 0, r2);
    double qc[4], qa[4];
    tx::PlannerRef(cached).action_values(s, nullptr, 0, qc);
    tx::PlannerRef(asking).action_values(s, nullptr, 0, qa);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(qc[i], qa[i]) << "action " << i;
    EXPECT_NE(*std::max_element(qc, qc + 4), 0.0);  // the intrinsic reward reached the values
  }
}

// One thread computes the per-step algorithm whatever share_every is: its
// copies of the records are exactly what the shared table would hold, so
// writing them back after every rollout or after 1000 gives the same values,
// also across a UCT-RESET and with k-action histories in the table.
TEST_F(UctTest, OneThreadPlansTheSameForAnyShareEvery) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("tabular_model");
  tx::EnvSpec spec;
  const auto data = two_rooms_transitions(spec);
  tx::Object m = model(spec, 1);
  std::vector<tx::Experience> with_history;  // every transition after every action
  for (uint32_t before : {NORTH, SOUTH, EAST, WEST})
    for (tx::Experience x : data) {
      x.history = {before};
      with_history.push_back(x);
    }
  tx::ModelRef(m).update(with_history);
  const double s[2] = {2, 6}, t[2] = {4, 9};
  const uint32_t h[1] = {EAST};
  std::vector<std::vector<double>> seen;
  for (const char* every : {"1", "7", "1000"}) {
    tx::Object p = planner(spec, std::string("{max_depth: 40, nbins: 0, first_visit_only: true, share_every: ") +
                                     every + "}", 1);
    tx::PlannerRef P(p);
    tx::Rng rng(21);
    P.plan(m.c(), nullptr, s, h, 1, 350, 0, rng);
    P.model_changed();
    P.plan(m.c(), nullptr, t, nullptr, 0, 250, 0, rng);
    std::vector<double> q(8);
    P.action_values(s, h, 1, q.data());
    P.action_values(t, nullptr, 0, q.data() + 4);
    seen.push_back(q);
  }
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_EQ(seen[0], seen[2]);
  EXPECT_NE(seen[0], std::vector<double>(8, 0.0));
}

// A copy taken while two threads plan on the original is a consistent table
// (TSan checks the reads) and plans on by itself.
TEST_F(UctTest, CopyWhileThreadsPlanIsConsistent) {
  REQUIRE_PLUGIN("two_rooms");
  REQUIRE_PLUGIN("tabular_model");
  tx::EnvSpec spec;
  tx::Object m = known_two_rooms(spec);
  tx::Object p = planner(spec, "{max_depth: 40, nbins: 0, share_every: 3}");
  const double s[2] = {2, 6};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      tx::Rng rng(40 + t);
      tx::PlannerRef(p).plan(m.c(), nullptr, s, nullptr, 0, 1500, 0, rng);
    });
  tx::Object copy(p);  // deep copy through the ABI
  for (auto& th : threads) th.join();
  tx::Rng rng(9);
  tx::PlannerRef(copy).plan(m.c(), nullptr, s, nullptr, 0, 1500, 0, rng);
  double q[4];
  tx::PlannerRef(copy).action_values(s, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), WEST);
  for (double v : q) EXPECT_TRUE(std::isfinite(v) && v <= 0.0) << v;
}

// A history naming an action the env does not have is refused, not packed
// into another state-history's key.
TEST_F(UctTest, RefusesOutOfRangeHistoryActions) {
  REQUIRE_PLUGIN("tabular_model");
  const auto spec = one_state_spec(2);
  tx::Object m = model(spec, 1);
  tx::Object p = planner(spec, "{}", 1);
  const double s[1] = {0};
  const uint32_t bad[1] = {2};
  tx::Rng rng(1);
  double q[2];
  try {
    tx::PlannerRef(p).action_values(s, bad, 1, q);
    FAIL() << "accepted history action 2 of 2 actions";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("history action 2 at position 0 is out of range"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(tx::PlannerRef(p).plan(m.c(), nullptr, s, bad, 1, 5, 0, rng), tx::Error);
}

TEST_F(UctTest, RejectsBadParameters) {
  tx::EnvSpec spec = one_state_spec(2);
  spec.features = {{"x", 0, 1, false}, {"n", 0, 3, true}};
  EXPECT_NO_THROW(planner(spec, "{nbins: [5, 0]}"));
  EXPECT_NO_THROW(planner(spec, "{nbins: 7}"));
  EXPECT_THROW(planner(spec, "{nbins: [5, 0, 3]}"), tx::Error);
  EXPECT_THROW(planner(spec, "{nbins: [0, 4]}"), tx::Error);  // 0 on a continuous feature
  EXPECT_THROW(planner(spec, "{nbins: 0}"), tx::Error);
  EXPECT_THROW(planner(spec, "{gamma: -0.5}"), tx::Error);
  EXPECT_THROW(planner(spec, "{lambda: 2}"), tx::Error);
  EXPECT_THROW(planner(spec, "{reset_count: 0}"), tx::Error);
  EXPECT_THROW(planner(spec, "{alpha_pseudo_count: 0}"), tx::Error);
  EXPECT_THROW(planner(spec, "{max_depth_value: one}"), tx::Error);
  EXPECT_THROW(planner(spec, "{max_depth: 0}"), tx::Error);
  EXPECT_THROW(planner(spec, "{share_every: 0}"), tx::Error);
  EXPECT_THROW(planner(spec, "{unknown: 1}"), tx::Error);
}

}  // namespace

TEXPLORE_PLANNER_CONFORMANCE(UctPlannerConformance, "uct_planner", "{max_depth: 30, nbins: 0}",
                             "tabular_model", "{nbins: 0}", "two_rooms", "{}");
