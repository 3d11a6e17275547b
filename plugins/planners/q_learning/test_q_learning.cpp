// Behaviour of q_learning through the real ABI: Q-learning and SARSA(lambda)
// learning the deterministic Two Room from the experiences they observe,
// traces speeding SARSA up, Dyna-Q's simulated updates from a tabular model,
// tile coding generalising to nearby states, and the refused parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

struct Agent {
  tx::Object env, planner, model;
  std::unique_ptr<tx::EnvSpecMirror> mirror;
  tx::EnvSpec spec;
};

Agent make(const std::string& planner_params, const std::string& model = "null_model") {
  Agent a;
  texplore::CreateRequest er;
  er.params_yaml = "{stochastic: false, start: [2, 7]}";
  a.env = runtime().create(TX_KIND_ENV, "two_rooms", er);
  a.spec = tx::EnvRef(a.env).spec();
  a.mirror = std::make_unique<tx::EnvSpecMirror>(a.spec);
  texplore::CreateRequest pr;
  pr.params_yaml = planner_params;
  pr.seed = 3;
  pr.env = a.mirror->c();
  a.planner = runtime().create(TX_KIND_PLANNER, "q_learning", pr);
  texplore::CreateRequest mr;
  mr.params_yaml = model == "tabular_model" ? "{optimistic: false, nbins: [0]}" : "{}";
  mr.env = a.mirror->c();
  a.model = runtime().create(TX_KIND_MODEL, model, mr);
  return a;
}

// One epsilon-greedy episode (at most 200 steps); the planner observes it,
// and with Dyna plans after each step. Returns the steps taken.
uint32_t episode(Agent& a, tx::Rng& rng, double epsilon, uint64_t dyna = 0) {
  tx::EnvRef env(a.env);
  tx::PlannerRef p(a.planner);
  std::vector<double> s(2), next(2);
  env.reset(rng.next(), s.data());
  uint32_t steps = 0;
  for (; steps < 200; ++steps) {
    double q[4];
    p.action_values(s.data(), nullptr, 0, q);
    const uint32_t act = rng.bernoulli(epsilon) ? rng.index(4) : tx::argmax_random_tie(q, 4, rng);
    const tx::StepResult r = env.step(act, next.data());
    const tx::Experience x{s, {}, act, next, r.reward, r.terminated};
    p.observe(x);
    if (dyna) {
      tx::ModelRef(a.model).update({x});
      p.plan(a.model.c(), nullptr, next.data(), nullptr, 0, dyna, 0, rng);
    }
    s = next;
    if (r.terminated) {
      ++steps;
      break;
    }
  }
  p.episode_end();
  return steps;
}

// The greedy policy's steps from the start, 0 if it does not reach the goal.
uint32_t greedy_steps(Agent& a) {
  tx::Rng rng(1);
  return episode(a, rng, 0.0) < 200 ? episode(a, rng, 0.0) : 0;
}

// From (2, 7): six moves west to (2, 1), then south into the goal.
constexpr uint32_t kOptimalSteps = 7;

TEST(QLearning, LearnsTheShortestRouteFromObservedExperience) {
  Agent a = make("{alpha: 0.5, nbins: [0]}");
  tx::Rng rng(5);
  for (int e = 0; e < 300; ++e) episode(a, rng, 0.2);
  EXPECT_EQ(greedy_steps(a), kOptimalSteps);
  // The start's value is the discounted -1 per step, 0 on entering the goal.
  double q[4];
  const double start[2] = {2, 7};
  tx::PlannerRef(a.planner).action_values(start, nullptr, 0, q);
  double v = 0;
  for (uint32_t k = 0; k + 1 < kOptimalSteps; ++k) v -= std::pow(0.99, k);
  EXPECT_NEAR(*std::max_element(q, q + 4), v, 0.05);
}

TEST(QLearning, SarsaLambdaLearnsAndTracesSpeedItUp) {
  auto steps_to_learn = [](const std::string& params) {
    Agent a = make(params);
    tx::Rng rng(9);
    uint32_t total = 0;
    for (int e = 0; e < 40; ++e) total += episode(a, rng, 0.1);
    EXPECT_EQ(greedy_steps(a), kOptimalSteps) << params;
    return total;
  };
  const uint32_t one_step = steps_to_learn("{algorithm: sarsa, alpha: 0.5, nbins: [0]}");
  const uint32_t traces = steps_to_learn("{algorithm: sarsa, lambda: 0.9, alpha: 0.5, nbins: [0]}");
  EXPECT_LT(traces, one_step);
}

TEST(QLearning, DynaUpdatesFromTheModelLearnInFewerEpisodes) {
  Agent plain = make("{alpha: 0.5, nbins: [0]}");
  Agent dyna = make("{alpha: 0.5, nbins: [0], dyna_updates: 200}", "tabular_model");
  tx::Rng r1(4), r2(4);
  for (int e = 0; e < 5; ++e) {
    episode(plain, r1, 0.2);
    episode(dyna, r2, 0.2, 200);
  }
  EXPECT_EQ(greedy_steps(dyna), kOptimalSteps);
  EXPECT_NE(greedy_steps(plain), kOptimalSteps);
  // plan() does the given number of updates once it has seen something.
  tx::Rng rng(1);
  const double s[2] = {2, 7};
  EXPECT_EQ(tx::PlannerRef(dyna.planner).plan(dyna.model.c(), nullptr, s, nullptr, 0, 50, 0, rng), 50u);
  EXPECT_EQ(tx::PlannerRef(plain.planner).plan(plain.model.c(), nullptr, s, nullptr, 0, 50, 0, rng), 0u);
}

TEST(QLearning, TileCodingGeneralisesToNearbyStates) {
  tx::EnvSpec spec;
  spec.name = "line";
  spec.features = {{"x", 0, 10, false}};
  spec.actions = {"a", "b"};
  spec.reward_min = 0;
  spec.reward_max = 1;
  spec.discount = 0.9;
  tx::EnvSpecMirror mirror(spec);
  texplore::CreateRequest pr;
  pr.params_yaml = "{representation: tiles, tilings: 8, tiles: [10], alpha: 0.5}";
  pr.env = mirror.c();
  tx::Object p = runtime().create(TX_KIND_PLANNER, "q_learning", pr);
  tx::PlannerRef P(p);
  P.observe({{5.0}, {}, 0, {5.0}, 1.0, true});
  auto q0 = [&](double x) {
    double q[2];
    P.action_values(&x, nullptr, 0, q);
    EXPECT_EQ(q[1], 0.0);  // the other action is untouched
    return q[0];
  };
  EXPECT_NEAR(q0(5.0), 0.5, 1e-12);  // every tiling moved alpha / 8 of the error
  EXPECT_GT(q0(5.6), 0.2);           // most tilings share the tile
  EXPECT_LT(q0(5.6), 0.5);
  EXPECT_EQ(q0(8.0), 0.0);           // no tiling reaches that far
}

TEST(QLearning, RejectsBadParameters) {
  for (const char* bad : {"{lambda: 0.5}", "{algorithm: td}", "{representation: tiles, tiles: [4, 4, 4]}",
                          "{nbins: [1, 2, 3]}", "{alpha: 0}", "{gama: 0.9}"}) {
    try {
      make(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace
