// Conformance checks for explorer plugins. The explorer is created for the
// subject's environment's spec. See checks.hpp for the list, gtest.hpp for
// TEXPLORE_EXPLORER_CONFORMANCE.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace explorer {

constexpr uint32_t kDraws = 600;

struct World {
  EnvHandle env;
  std::vector<double> state;
};

inline World world(Report& report, const Subject& s) {
  World w;
  w.env = make_env(report, s.env, s.env_params, 3);
  w.state.resize(w.env.spec.num_features());
  tx::EnvRef(w.env.object).reset(1, w.state.data());
  return w;
}

inline tx::Object make(Report& report, const Subject& s, const World& w, uint64_t seed = 1) {
  require_plugin(report, TX_KIND_EXPLORER, s.name);
  return create(TX_KIND_EXPLORER, subject_recipe(TX_KIND_EXPLORER, s, &w.env, seed));
}

inline std::vector<double> random_values(uint32_t n, tx::Rng& rng) {
  std::vector<double> v(n);
  for (auto& x : v) x = rng.normal(0.0, 5.0);
  return v;
}

inline std::vector<tx::ModelStats> stats_samples() {
  std::vector<tx::ModelStats> v;
  v.push_back({});
  v.push_back({1, 0.0, 0.0, 0.0, 100.0});
  v.push_back({5, 2.5, 0.3, 0.1, 3.0});
  v.push_back({10, 40.0, 1.5, 1.0, 0.0});
  return v;
}

// Everything the const queries return, under fixed random streams.
inline std::vector<double> answers(const tx::ExplorerRef& e, const World& w) {
  const uint32_t na = w.env.spec.num_actions();
  std::vector<double> out;
  tx::Rng values_rng(3);
  for (int i = 0; i < 40; ++i) {
    const auto v = random_values(na, values_rng);
    tx::Rng rng(200 + static_cast<uint64_t>(i));
    for (int k = 0; k < 3; ++k) out.push_back(e.choose(w.state.data(), v.data(), na, rng));
  }
  for (const auto& s : stats_samples()) out.push_back(e.planning_bonus(s));
  return out;
}

inline void chooses_valid_actions(Report& report, const Subject& s) {
  const World w = world(report, s);
  const uint32_t na = w.env.spec.num_actions();
  const uint32_t draws = s.workload.count(kDraws, 100);
  tx::Object o = make(report, s, w);
  tx::ExplorerRef e(o);
  tx::Rng rng(9), values_rng(10);
  const std::vector<double> equal(na, 1.5);
  std::vector<int> counts(na, 0);
  for (uint32_t i = 0; i < draws; ++i) {
    const auto v = random_values(na, values_rng);
    const uint32_t a = e.choose(w.state.data(), v.data(), na, rng);
    TEXPLORE_REQUIRE_CMP(report, a, <, na) << "chose an action out of range";
    const uint32_t b = e.choose(w.state.data(), equal.data(), na, rng);
    TEXPLORE_REQUIRE_CMP(report, b, <, na) << "chose an action out of range (all values equal)";
    ++counts[b];
  }
  // The book breaks ties uniformly at random (tx::argmax_random_tie).
  for (uint32_t a = 0; a < na; ++a)
    TEXPLORE_EXPECT_CMP(report, counts[a], >, 0) << "with all values equal, action " << a << " was never chosen in "
                                                 << draws << " draws: ties must be broken at random";
}

// Whatever else it does, an explorer must not avoid the best action: it picks
// it at least 80% as often as a uniformly random choice would.
inline void prefers_better_actions(Report& report, const Subject& s) {
  const World w = world(report, s);
  const uint32_t na = w.env.spec.num_actions();
  const uint32_t draws = s.workload.count(kDraws, 200);
  tx::Object o = make(report, s, w);
  tx::ExplorerRef e(o);
  tx::Rng rng(11);
  for (uint32_t best = 0; best < na && best < 4; ++best) {
    std::vector<double> v(na, 0.0);
    v[best] = 100.0;
    uint32_t hits = 0;
    for (uint32_t i = 0; i < draws; ++i) hits += e.choose(w.state.data(), v.data(), na, rng) == best;
    TEXPLORE_EXPECT_CMP(report, hits, >=, 0.8 * draws / na)
        << "the best action " << best << " (value 100, others 0) was chosen " << hits << " of " << draws << " times";
  }
}

inline void planning_bonus_well_formed(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w);
  tx::ExplorerRef e(o);
  if (!e.has_bonus()) TEXPLORE_SKIP(report) << s.name << " adds no planning bonus (optional)";
  for (const auto& st : stats_samples()) {
    const double b = e.planning_bonus(st);
    TEXPLORE_EXPECT(report, std::isfinite(b)) << "bonus " << b;
    TEXPLORE_EXPECT_CMP(report, b, ==, e.planning_bonus(st)) << "planning_bonus is not a function of its statistics";
  }
}

// The targeted-exploration extensions (abi.h), those offered: planning
// rewards finite and functions of the step; a fixed objective count, every
// objective's reward finite and a function of the step, act() choosing valid
// actions from random values; observe() taking real steps; a known model
// view kind and view members within the member count.
inline void exploration_extensions_well_formed(Report& report, const Subject& s) {
  const World w = world(report, s);
  const uint32_t na = w.env.spec.num_actions();
  tx::Object o = make(report, s, w);
  tx::ExplorerRef e(o);
  const bool reward = e.planning_reward_ext() != nullptr, objectives = e.objectives_ext() != nullptr;
  const bool observer = e.observer_ext() != nullptr, view = e.model_view_ext() != nullptr;
  if (!reward && !objectives && !observer && !view)
    TEXPLORE_SKIP(report) << s.name << " offers none of the targeted-exploration extensions (optional)";
  std::vector<tx::PlanningStep> steps;
  const auto stats = stats_samples();
  for (const auto& st : stats) {
    tx::PlanningStep step;
    step.state = w.state.data();
    step.next_state = w.state.data();
    step.action = na - 1;
    step.reward = -1;
    step.stats = &st;
    steps.push_back(step);
  }
  auto same = [](const tx::PlanningReward& a, const tx::PlanningReward& b) {
    return a.task_weight == b.task_weight && a.intrinsic == b.intrinsic;
  };
  if (reward) {
    for (const auto& step : steps) {
      TEXPLORE_EXPECT(report, same(e.planning_reward(step), e.planning_reward(step)))
          << "the planning reward is not a function of its step";
    }
  }
  if (objectives) {
    const uint32_t k = e.num_objectives();
    TEXPLORE_REQUIRE_CMP(report, k, >=, 1u) << "no objectives";
    TEXPLORE_EXPECT_CMP(report, e.num_objectives(), ==, k) << "the objective count changed";
    for (uint32_t j = 0; j < k; ++j) {
      for (const auto& step : steps) {
        TEXPLORE_EXPECT(report, same(e.objective_reward(j, step), e.objective_reward(j, step)))
            << "objective " << j << "'s reward is not a function of its step";
      }
    }
    tx::Rng rng(13), values_rng(14);
    for (int i = 0; i < 50; ++i) {
      const auto values = random_values(k * na, values_rng);
      const uint32_t a = e.act(w.state.data(), values.data(), k, na, rng);
      TEXPLORE_REQUIRE_CMP(report, a, <, na) << "act chose an action out of range";
    }
  }
  if (observer) {
    for (uint32_t i = 0; i < 3; ++i) e.observe(tx::Experience{w.state, {}, i % na, w.state, -1.0, false});
  }
  if (view) {
    const uint32_t kind = e.view_kind();
    TEXPLORE_EXPECT(report, kind == TX_MODEL_VIEW_AGGREGATE || kind == TX_MODEL_VIEW_MEMBER ||
                                kind == TX_MODEL_VIEW_OPTIMISTIC)
        << "unknown model view kind " << kind;
    for (uint32_t m : {1u, 2u, 5u}) {
      TEXPLORE_EXPECT_CMP(report, e.view_member(m), <, m) << "view member of " << m;
    }
  }
}

inline void same_seed_same_choices(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object a = make(report, s, w, 7), b = make(report, s, w, 7);
  TEXPLORE_EXPECT(report, answers(tx::ExplorerRef(a), w) == answers(tx::ExplorerRef(b), w))
      << "two explorers made with the same seed choose differently under the same random streams";
  TEXPLORE_EXPECT(report, answers(tx::ExplorerRef(a), w) == answers(tx::ExplorerRef(a), w))
      << "asked twice with the same random streams, an explorer answers differently: const queries must draw "
         "only from the tx::Rng they are given";
}

inline void copy_is_independent(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w, 2);
  tx::ExplorerRef e(o);
  e.episode_end(1.0);
  const auto before = answers(e, w);
  tx::Object c = o;
  TEXPLORE_EXPECT(report, answers(tx::ExplorerRef(c), w) == before) << "a fresh copy answers unlike its original";
  for (int i = 0; i < 20; ++i) tx::ExplorerRef(c).episode_end(i % 2 ? 100.0 : -100.0);
  TEXPLORE_EXPECT(report, answers(e, w) == before) << "episode feedback to a copy changed its original";
  const auto copy_after = answers(tx::ExplorerRef(c), w);
  for (int i = 0; i < 20; ++i) e.episode_end(i % 3 ? -50.0 : 75.0);
  TEXPLORE_EXPECT(report, answers(tx::ExplorerRef(c), w) == copy_after)
      << "episode feedback to the original changed a copy";
}

// choose and planning_bonus are [const].
inline void concurrent_queries(Report& report, const Subject& s) {
  const World w = world(report, s);
  tx::Object o = make(report, s, w, 3);
  tx::ExplorerRef e(o);
  const auto reference = answers(e, w);
  const size_t threads = static_cast<size_t>(s.workload.threads);
  std::vector<std::vector<double>> got(threads);
  std::vector<std::string> errors(threads);
  run_concurrently(s.workload.threads, [&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep) got[t] = answers(e, w);
    } catch (const std::exception& x) {
      errors[t] = x.what();
    }
  });
  for (size_t t = 0; t < threads; ++t) {
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
    TEXPLORE_EXPECT(report, got[t] == reference) << "thread " << t << " got other answers than a single thread";
  }
}

}  // namespace explorer
}  // namespace conformance
}  // namespace texplore
