// Conformance checks for planner plugins. They train the subject's model on
// random-action experience from the subject's environment (history length
// k = 0) and plan on it. See checks.hpp for the list, gtest.hpp for
// TEXPLORE_PLANNER_CONFORMANCE.
#pragma once

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace planner {

constexpr uint64_t kRollouts = 48;
constexpr uint32_t kExperience = 300;

struct World {
  EnvHandle env;
  tx::Object model;
  std::vector<std::vector<double>> states;  // distinct visited states
  std::vector<double> start;
  double lo = -HUGE_VAL, hi = HUGE_VAL;  // bounds on any discounted return
  uint64_t rollouts = kRollouts;         // the budget of one plan() call
};

inline World world(Report& report, const Subject& subject) {
  require_plugin(report, TX_KIND_MODEL, subject.model);
  World w;
  w.env = make_env(report, subject.env, subject.env_params, 3);
  const tx::EnvSpec& s = w.env.spec;
  Recipe r;
  r.name = subject.model;
  r.params_yaml = subject.model_params.yaml;
  r.params_origin = subject.model_params.origin;
  r.seed = 5;
  r.env = w.env.spec_c;
  w.model = create(TX_KIND_MODEL, r);
  const auto data = collect_experiences(w.env, 0, subject.workload.count(kExperience, 100), 41);
  tx::ModelRef m(w.model);
  for (int rep = 0; rep < 3; ++rep) m.update(data);
  std::map<std::vector<double>, bool> seen;
  for (const auto& x : data)
    if (seen.emplace(x.state, true).second && w.states.size() < 12) w.states.push_back(x.state);
  TEXPLORE_REQUIRE(report, !data.empty()) << "no experience collected from " << subject.env;
  w.start = data.front().state;
  w.rollouts = subject.workload.count(kRollouts, 8);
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

inline tx::Object make(Report& report, const Subject& s, const World& w, uint64_t seed = 1) {
  require_plugin(report, TX_KIND_PLANNER, s.name);
  return create(TX_KIND_PLANNER, subject_recipe(TX_KIND_PLANNER, s, &w.env, seed));
}

inline uint64_t plan(const tx::PlannerRef& p, const World& w, const std::vector<double>& s, uint64_t rng_seed,
                     uint64_t rollouts) {
  tx::Rng rng(rng_seed);
  return p.plan(w.model.c(), nullptr, s.data(), nullptr, 0, rollouts, 0, rng);
}

inline uint64_t plan(const tx::PlannerRef& p, const World& w, const std::vector<double>& s, uint64_t rng_seed) {
  return plan(p, w, s, rng_seed, w.rollouts);
}

inline std::vector<double> values_at(const tx::PlannerRef& p, const World& w, const std::vector<double>& s) {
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

inline void expect_bounded(Report& report, const std::vector<double>& v, const World& w, const std::string& when) {
  for (size_t i = 0; i < v.size(); ++i) {
    TEXPLORE_EXPECT(report, std::isfinite(v[i])) << when << ": value " << i << " = " << v[i];
    TEXPLORE_EXPECT(report, v[i] >= w.lo && v[i] <= w.hi)
        << when << ": value " << i << " = " << v[i] << " is no discounted return of rewards in ["
        << w.env.spec.reward_min << ", " << w.env.spec.reward_max << "] (bounds " << w.lo << ", " << w.hi << ")";
  }
}

inline void values_finite_and_bounded(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w);
  tx::PlannerRef p(o);
  expect_bounded(report, all_values(p, w), w, "before planning");
  const uint64_t done = plan(p, w, w.start, 1);
  // A model-free planner (TX_PLANNER_EXT_OBSERVER) learns from observed
  // experience and may have nothing to plan before it has seen any.
  if (!p.observer_ext()) {
    TEXPLORE_EXPECT_CMP(report, done, >, 0u) << "plan() with a budget of " << w.rollouts << " rollouts reported no work";
  }
  plan_everywhere(p, w, 10);
  expect_bounded(report, all_values(p, w), w, "after planning");
}

inline void same_seed_same_values(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object a = make(report, s, w, 8), b = make(report, s, w, 8);
  plan_everywhere(tx::PlannerRef(a), w, 20);
  plan_everywhere(tx::PlannerRef(b), w, 20);
  TEXPLORE_EXPECT(report, all_values(tx::PlannerRef(a), w) == all_values(tx::PlannerRef(b), w))
      << "two planners made with the same seed and planning on the same model with the same random streams and "
         "rollout budgets disagree";
}

inline void copy_is_independent(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w, 2);
  tx::PlannerRef p(o);
  plan(p, w, w.start, 30);
  const auto before = all_values(p, w);
  tx::Object c = o;
  TEXPLORE_EXPECT(report, all_values(tx::PlannerRef(c), w) == before) << "a fresh copy answers unlike its original";
  plan_everywhere(tx::PlannerRef(c), w, 40);
  tx::PlannerRef(c).model_changed();
  plan_everywhere(tx::PlannerRef(c), w, 50);
  TEXPLORE_EXPECT(report, all_values(p, w) == before) << "planning on a copy changed its original";
  const auto copy_after = all_values(tx::PlannerRef(c), w);
  plan_everywhere(p, w, 60);
  TEXPLORE_EXPECT(report, all_values(tx::PlannerRef(c), w) == copy_after) << "planning on the original changed a copy";
}

// action_values is [any].
inline void concurrent_queries(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w, 3);
  tx::PlannerRef p(o);
  plan_everywhere(p, w, 70);
  const auto reference = all_values(p, w);
  const size_t threads = static_cast<size_t>(s.workload.threads);
  std::vector<std::vector<double>> got(threads);
  std::vector<std::string> errors(threads);
  run_concurrently(s.workload.threads, [&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep) got[t] = all_values(p, w);
    } catch (const std::exception& e) {
      errors[t] = e.what();
    }
  });
  for (size_t t = 0; t < threads; ++t) {
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
    TEXPLORE_EXPECT(report, got[t] == reference) << "thread " << t << " got other values than a single thread";
  }
}

// plan is [any] too: RTMBA runs rollouts from several threads on one planner
// while the act thread reads action values. Results then depend on the
// interleaving, so only their sanity is checked (and TSan checks the rest).
inline void concurrent_planning(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w, 4);
  tx::PlannerRef p(o);
  const int threads = std::max(2, s.workload.threads);
  std::atomic<int> planners_left{threads - 1};
  std::vector<std::string> errors(static_cast<size_t>(threads));
  run_concurrently(threads, [&](int t) {
    try {
      if (t == 0) {  // the act thread
        do {
          for (const auto& st : w.states) values_at(p, w, st);
        } while (planners_left.load() > 0);
      } else {
        for (int rep = 0; rep < 4; ++rep)
          for (size_t i = 0; i < w.states.size(); ++i)
            plan(p, w, w.states[(i + static_cast<size_t>(t)) % w.states.size()], 1000 * static_cast<uint64_t>(t) + i,
                 std::max<uint64_t>(1, w.rollouts / 4));
        --planners_left;
      }
    } catch (const std::exception& e) {
      errors[t] = e.what();
      if (t != 0) --planners_left;
    }
  });
  for (size_t t = 0; t < errors.size(); ++t)
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
  expect_bounded(report, all_values(p, w), w, "after concurrent planning");
}

inline void model_changed_keeps_working(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w);
  tx::PlannerRef p(o);
  plan_everywhere(p, w, 80);
  p.model_changed();
  expect_bounded(report, all_values(p, w), w, "after model_changed");
  plan_everywhere(p, w, 90);
  expect_bounded(report, all_values(p, w), w, "after model_changed and planning");
}

inline void bad_input_refused(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w);
  tx::PlannerRef p(o);
  const uint32_t h[2] = {0, 0};
  std::vector<double> v(w.env.spec.num_actions());
  expect_refused(
      report, [&] { p.action_values(w.start.data(), h, 2, v.data()); }, TX_ERR_INVALID_ARGUMENT, "history",
      "action_values with a history of 2 actions for k = 0");
  expect_refused(
      report,
      [&] {
        tx::Rng rng(1);
        p.plan(w.model.c(), nullptr, w.start.data(), h, 2, w.rollouts, 0, rng);
      },
      TX_ERR_INVALID_ARGUMENT, "history", "plan with a history of 2 actions for k = 0");
  expect_refused(
      report,
      [&] {
        tx::Rng rng(1);
        p.plan(w.model.c(), nullptr, w.start.data(), nullptr, 0, 0, 0, rng);
      },
      TX_ERR_INVALID_ARGUMENT, "budget", "plan with neither max_rollouts nor deadline_ns");
}

}  // namespace planner
}  // namespace conformance
}  // namespace texplore
