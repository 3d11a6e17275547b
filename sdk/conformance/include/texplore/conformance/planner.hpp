// Conformance suite for planner plugins.
//
//   TEXPLORE_PLANNER_CONFORMANCE(MyPlannerConformance, "my_planner", "{}",
//                                "tabular_model", "{}", "two_rooms", "{}");
//
// trains the named model on random-action experience from the named
// environment (history length k = 0), plans on it, and instantiates TESTs
// .ValuesFiniteAndBounded, .SameSeedSameValues, .CopyIsIndependent,
// .ConcurrentQueries, .ConcurrentPlanning, .ModelChangedKeepsWorking,
// .BadInputRefused, .UnknownParameterRefused, .BadParameterValuesRefused,
// .Documented.
#pragma once

#include <atomic>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace planner {

constexpr uint64_t kRollouts = 48;

struct World {
  EnvHandle env;
  tx::Object model;
  std::vector<std::vector<double>> states;  // distinct visited states
  std::vector<double> start;
  double lo = -HUGE_VAL, hi = HUGE_VAL;  // bounds on any discounted return
};

inline World world(const std::string& model_name, const std::string& model_yaml,
                   const std::string& env_name, const std::string& env_yaml) {
  if (!require_plugin(TX_KIND_ENV, env_name))
    throw tx::Error(TX_ERR_NOT_FOUND, env_name + " not loaded");
  if (!require_plugin(TX_KIND_MODEL, model_name))
    throw tx::Error(TX_ERR_NOT_FOUND, model_name + " not loaded");
  World w;
  w.env = EnvHandle::make(env_name, env_yaml, 3);
  const tx::EnvSpec& s = w.env.spec;
  Recipe r;
  r.name = model_name;
  r.params_yaml = model_yaml;
  r.seed = 5;
  r.env = w.env.spec_c;
  w.model = create(TX_KIND_MODEL, r);
  const auto data = collect_experiences(w.env, 0, 300, 41);
  tx::ModelRef m(w.model);
  for (int rep = 0; rep < 3; ++rep) m.update(data);
  std::map<std::vector<double>, bool> seen;
  for (const auto& x : data)
    if (seen.emplace(x.state, true).second && w.states.size() < 12) w.states.push_back(x.state);
  w.start = data.front().state;
  if (s.discount < 1.0) {
    // A return is a discounted sum of one-step rewards within the spec's
    // bounds; an optimistic planner may reach the upper bound, not pass it.
    const double h = 1.0 / (1.0 - s.discount);
    w.lo = std::min(0.0, s.reward_min) * h;
    w.hi = std::max(0.0, s.reward_max) * h;
    const double slack = 1e-6 * (1.0 + std::fabs(w.lo) + std::fabs(w.hi));
    w.lo -= slack;
    w.hi += slack;
  }
  return w;
}

inline Recipe recipe(const std::string& name, const std::string& yaml, const World& w,
                     uint64_t seed = 1) {
  Recipe r;
  r.name = name;
  r.params_yaml = yaml;
  r.seed = seed;
  r.env = w.env.spec_c;
  r.history_length = 0;
  return r;
}

inline tx::Object make(const std::string& name, const std::string& yaml, const World& w,
                       uint64_t seed = 1) {
  if (!require_plugin(TX_KIND_PLANNER, name))
    throw tx::Error(TX_ERR_NOT_FOUND, name + " not loaded");
  return create(TX_KIND_PLANNER, recipe(name, yaml, w, seed));
}

inline uint64_t plan(const tx::PlannerRef& p, const World& w, const std::vector<double>& s,
                     uint64_t rng_seed, uint64_t rollouts = kRollouts) {
  tx::Rng rng(rng_seed);
  return p.plan(w.model.c(), nullptr, s.data(), nullptr, 0, rollouts, 0, rng);
}

inline std::vector<double> values_at(const tx::PlannerRef& p, const World& w,
                                     const std::vector<double>& s) {
  std::vector<double> v(w.env.spec.num_actions(), std::numeric_limits<double>::quiet_NaN());
  p.action_values(s.data(), nullptr, 0, v.data());
  return v;
}

inline std::vector<double> all_values(const tx::PlannerRef& p, const World& w) {
  std::vector<double> out;
  for (const auto& s : w.states) {
    const auto v = values_at(p, w, s);
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

inline void plan_everywhere(const tx::PlannerRef& p, const World& w, uint64_t seed) {
  for (size_t i = 0; i < w.states.size(); ++i) plan(p, w, w.states[i], seed + i);
}

inline void expect_bounded(const std::vector<double>& v, const World& w, const std::string& when) {
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_TRUE(std::isfinite(v[i])) << when << ": value " << i << " = " << v[i];
    EXPECT_TRUE(v[i] >= w.lo && v[i] <= w.hi)
        << when << ": value " << i << " = " << v[i] << " is no discounted return of rewards in ["
        << w.env.spec.reward_min << ", " << w.env.spec.reward_max << "] (bounds " << w.lo << ", "
        << w.hi << ")";
  }
}

inline void values_finite_and_bounded(const std::string& name, const std::string& yaml,
                                      const std::string& model, const std::string& model_yaml,
                                      const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w);
  tx::PlannerRef p(o);
  expect_bounded(all_values(p, w), w, "before planning");
  const uint64_t done = plan(p, w, w.start, 1);
  EXPECT_GT(done, 0u) << "plan() with a budget of " << kRollouts << " rollouts reported no work";
  plan_everywhere(p, w, 10);
  expect_bounded(all_values(p, w), w, "after planning");
}

inline void same_seed_same_values(const std::string& name, const std::string& yaml,
                                  const std::string& model, const std::string& model_yaml,
                                  const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object a = make(name, yaml, w, 8), b = make(name, yaml, w, 8);
  plan_everywhere(tx::PlannerRef(a), w, 20);
  plan_everywhere(tx::PlannerRef(b), w, 20);
  EXPECT_EQ(all_values(tx::PlannerRef(a), w), all_values(tx::PlannerRef(b), w))
      << "two planners made with the same seed and planning on the same model with the same "
         "random streams and rollout budgets disagree";
}

inline void copy_is_independent(const std::string& name, const std::string& yaml,
                                const std::string& model, const std::string& model_yaml,
                                const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w, 2);
  tx::PlannerRef p(o);
  plan(p, w, w.start, 30);
  const auto before = all_values(p, w);
  tx::Object c = o;
  EXPECT_EQ(all_values(tx::PlannerRef(c), w), before) << "a fresh copy answers unlike its original";
  plan_everywhere(tx::PlannerRef(c), w, 40);
  tx::PlannerRef(c).model_changed();
  plan_everywhere(tx::PlannerRef(c), w, 50);
  EXPECT_EQ(all_values(p, w), before) << "planning on a copy changed its original";
  const auto copy_after = all_values(tx::PlannerRef(c), w);
  plan_everywhere(p, w, 60);
  EXPECT_EQ(all_values(tx::PlannerRef(c), w), copy_after) << "planning on the original changed a copy";
}

// action_values is [any].
inline void concurrent_queries(const std::string& name, const std::string& yaml,
                               const std::string& model, const std::string& model_yaml,
                               const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w, 3);
  tx::PlannerRef p(o);
  plan_everywhere(p, w, 70);
  const auto reference = all_values(p, w);
  std::vector<std::vector<double>> got(kThreads);
  run_concurrently([&](int t) {
    for (int rep = 0; rep < 3; ++rep) got[t] = all_values(p, w);
  });
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(got[t], reference) << "thread " << t << " got other values than a single thread";
}

// plan is [any] too: RTMBA runs rollouts from several threads on one planner
// while the act thread reads action values. Results then depend on the
// interleaving, so only their sanity is checked (and TSan checks the rest).
inline void concurrent_planning(const std::string& name, const std::string& yaml,
                                const std::string& model, const std::string& model_yaml,
                                const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w, 4);
  tx::PlannerRef p(o);
  std::atomic<int> planners_left{kThreads - 1};
  std::vector<std::string> errors(kThreads);
  run_concurrently([&](int t) {
    try {
      if (t == 0) {  // the act thread
        do {
          for (const auto& s : w.states) values_at(p, w, s);
        } while (planners_left.load() > 0);
      } else {
        for (int rep = 0; rep < 4; ++rep)
          for (size_t i = 0; i < w.states.size(); ++i)
            plan(p, w, w.states[(i + static_cast<size_t>(t)) % w.states.size()],
                 1000 * static_cast<uint64_t>(t) + i, kRollouts / 4);
        --planners_left;
      }
    } catch (const std::exception& e) {
      errors[t] = e.what();
      if (t != 0) --planners_left;
    }
  });
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(errors[t], "") << "thread " << t;
  expect_bounded(all_values(p, w), w, "after concurrent planning");
}

inline void model_changed_keeps_working(const std::string& name, const std::string& yaml,
                                        const std::string& model, const std::string& model_yaml,
                                        const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w);
  tx::PlannerRef p(o);
  plan_everywhere(p, w, 80);
  p.model_changed();
  expect_bounded(all_values(p, w), w, "after model_changed");
  plan_everywhere(p, w, 90);
  expect_bounded(all_values(p, w), w, "after model_changed and planning");
}

inline void bad_input_refused(const std::string& name, const std::string& yaml,
                              const std::string& model, const std::string& model_yaml,
                              const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  tx::Object o = make(name, yaml, w);
  tx::PlannerRef p(o);
  const uint32_t h[2] = {0, 0};
  std::vector<double> v(w.env.spec.num_actions());
  expect_refused([&] { p.action_values(w.start.data(), h, 2, v.data()); },
                 TX_ERR_INVALID_ARGUMENT, "history",
                 "action_values with a history of 2 actions for k = 0");
  expect_refused(
      [&] {
        tx::Rng rng(1);
        p.plan(w.model.c(), nullptr, w.start.data(), h, 2, kRollouts, 0, rng);
      },
      TX_ERR_INVALID_ARGUMENT, "history", "plan with a history of 2 actions for k = 0");
  expect_refused(
      [&] {
        tx::Rng rng(1);
        p.plan(w.model.c(), nullptr, w.start.data(), nullptr, 0, 0, 0, rng);
      },
      TX_ERR_INVALID_ARGUMENT, "budget", "plan with neither max_rollouts nor deadline_ns");
}

inline void unknown_key_refused(const std::string& name, const std::string& yaml,
                                const std::string& model, const std::string& model_yaml,
                                const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  check_unknown_key_refused(TX_KIND_PLANNER, recipe(name, yaml, w));
}

inline void bad_values_refused(const std::string& name, const std::string& yaml,
                               const std::string& model, const std::string& model_yaml,
                               const std::string& env, const std::string& env_yaml) {
  const World w = world(model, model_yaml, env, env_yaml);
  check_bad_values_refused(TX_KIND_PLANNER, recipe(name, yaml, w));
}

}  // namespace planner
}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, TESTNAME, FN, NAME, PARAMS, MODEL, MODEL_PARAMS, \
                                           ENV, ENV_PARAMS)                                        \
  TEST(SUITE, TESTNAME) {                                                                          \
    ::texplore::conformance::planner::FN(NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS);      \
  }

#define TEXPLORE_PLANNER_CONFORMANCE(SUITE, NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)    \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, ValuesFiniteAndBounded, values_finite_and_bounded,     \
                                     NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)           \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, SameSeedSameValues, same_seed_same_values, NAME,       \
                                     PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                 \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, CopyIsIndependent, copy_is_independent, NAME, PARAMS,  \
                                     MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                         \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, ConcurrentQueries, concurrent_queries, NAME, PARAMS,   \
                                     MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                         \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, ConcurrentPlanning, concurrent_planning, NAME, PARAMS, \
                                     MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                         \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, ModelChangedKeepsWorking, model_changed_keeps_working, \
                                     NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)           \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, BadInputRefused, bad_input_refused, NAME, PARAMS,      \
                                     MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                         \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, UnknownParameterRefused, unknown_key_refused, NAME,    \
                                     PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                 \
  TEXPLORE_PLANNER_CONFORMANCE_TEST_(SUITE, BadParameterValuesRefused, bad_values_refused, NAME,   \
                                     PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)                 \
  TEST(SUITE, Documented) { ::texplore::conformance::check_documented(TX_KIND_PLANNER, NAME); }     \
  static_assert(true, "")
