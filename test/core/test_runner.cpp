// The runner: deterministic runs repeat bit for bit, the R-MAX slice learns,
// and a misbehaving explorer fails its trial with a clear message.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"

namespace {

using namespace texplore;

std::string config_text(const std::string& architecture, const std::string& explorer = "greedy",
                        int episodes = 30) {
  return "env: two_rooms\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 3}}\n"
         "  planner: value_iteration\n"
         "  explorer: " + explorer + "\n"
         "architecture: " + architecture + "\n"
         "experiment: {episodes: " + std::to_string(episodes) + ", seed: 7}\n";
}

std::vector<double> returns(const TrialResult& r) {
  std::vector<double> v;
  for (const auto& e : r.episodes) v.push_back(e.episode_return);
  return v;
}

TEST(Runner, SequentialDeterministicRunRepeatsBitForBit) {
  const Config cfg = parse_config(config_text("{type: sequential, deterministic: true}"), "exp.yaml");
  Runtime rt1, rt2;
  const TrialResult a = run_trial(rt1, cfg, 0, nullptr, nullptr);
  const TrialResult b = run_trial(rt2, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(a.failed) << a.error;
  EXPECT_EQ(returns(a), returns(b));
  const TrialResult c = run_trial(rt1, cfg, 1, nullptr, nullptr);
  EXPECT_NE(returns(a), returns(c)) << "another trial has another seed";
}

TEST(Runner, RtmbaDeterministicRunRepeatsBitForBit) {
  const Config cfg = parse_config(config_text("{type: rtmba, deterministic: true, rollouts_per_step: 50}"), "exp.yaml");
  Runtime rt;
  const TrialResult a = run_trial(rt, cfg, 0, nullptr, nullptr);
  const TrialResult b = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(a.failed) << a.error;
  EXPECT_EQ(returns(a), returns(b));
}

TEST(Runner, RmaxSliceLearnsTwoRooms) {
  const Config cfg = parse_config(config_text("{type: sequential}", "greedy", 60), "exp.yaml");
  Runtime rt;
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.episodes.size(), 60u);
  double first = 0, last = 0;
  for (int i = 0; i < 10; ++i) first += r.episodes[i].episode_return / 10;
  for (int i = 50; i < 60; ++i) last += r.episodes[i].episode_return / 10;
  // Optimal is about -9 from the right room's average start; exploring costs more.
  EXPECT_GT(last, -16.0);
  EXPECT_GT(last, first + 10.0);
}

TEST(Runner, RtmbaRealTimeRunsAndPlansInTheBackground) {
  const Config cfg = parse_config(
      config_text("{type: rtmba, deterministic: false, action_rate_hz: 500, planning_threads: 1}", "greedy", 3),
      "exp.yaml");
  Runtime rt;
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.episodes.size(), 3u);
  uint64_t rollouts = 0, updates = 0;
  for (const auto& e : r.episodes) {
    rollouts += e.rollouts;
    updates += e.model_updates;
    EXPECT_GT(e.steps, 0u);
    EXPECT_GE(e.latency_max_us, e.latency_p99_us);
    EXPECT_GE(e.latency_p99_us, e.latency_median_us);
  }
  EXPECT_GT(rollouts, 0u);
  EXPECT_GT(updates, 0u);
}

TEST(Runner, OutOfRangeActionFromExplorerFailsTheTrialClearly) {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  Runtime rt(o);
  const Config cfg = parse_config(config_text("{type: sequential}", "bad_action_explorer", 3), "exp.yaml");
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_TRUE(r.failed);
  EXPECT_NE(r.error.find("explorer 'bad_action_explorer' returned action 4"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("exp.yaml:5:"), std::string::npos) << r.error;
  EXPECT_TRUE(r.episodes.empty());
}

// Alg. A.1: model learning runs beside acting. With an update that takes
// 40 ms and an action every 4 ms, an act loop that waited for the model
// would do one update per step; RTMBA instead batches the experiences that
// arrived during an update into the next one. (Counts, not clock readings,
// so a busy machine cannot make this flake.)
TEST(Runner, RtmbaActLoopDoesNotWaitForSlowModelUpdates) {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  Runtime rt(o);
  const Config cfg = parse_config(
      "env: {name: two_rooms, params: {stochastic: false, start: [4, 10]}}\n"
      "agent:\n"
      "  model: {name: slow_model, params: {delay_ms: 40}}\n"
      "  planner: {name: value_iteration, params: {max_sweeps: 2}}\n"
      "architecture: {type: rtmba, deterministic: false, action_rate_hz: 250}\n"
      "experiment: {episodes: 1, max_steps: 150, seed: 3}\n",
      "exp.yaml");
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.episodes.size(), 1u);
  const EpisodeRecord& e = r.episodes[0];
  EXPECT_GE(e.steps, 20u) << "a random walk from (4,10) needs many steps to the goal";
  EXPECT_LT(e.model_updates * 3, e.steps) << "updates batched: " << e.model_updates << " for " << e.steps;
}

// Delayed Gridworld's seeds carry the 2 actions still in flight as their
// history; an agent keeping fewer learns from the most recent ones instead
// of its model refusing the seeds (Fig. 5.15's k = 0 run).
TEST(Runner, SeedHistoriesAreCutToTheAgentsHistory) {
  for (const char* k : {"0", "1"}) {
    const Config cfg = parse_config(
        std::string("env: {name: delayed_gridworld, params: {delay: 2, seeds: book}}\n"
                    "agent:\n"
                    "  history: ") + k + "\n"
                    "  model: {name: tabular_model, params: {known_count: 1}}\n"
                    "  planner: value_iteration\n"
                    "  explorer: greedy\n"
                    "architecture: {type: sequential, deterministic: true}\n"
                    "experiment: {episodes: 2, max_steps: 50, seed: 3}\n",
        "exp.yaml");
    Runtime rt;
    if (!rt.find("delayed_gridworld")) GTEST_SKIP() << "delayed_gridworld not built";
    const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
    EXPECT_FALSE(r.failed) << "history " << k << ": " << r.error;
    EXPECT_EQ(r.episodes.size(), 2u);
  }
}

TEST(Runner, StopFlagEndsTheTrialEarly) {
  const Config cfg = parse_config(config_text("{type: sequential}", "greedy", 50), "exp.yaml");
  Runtime rt;
  std::atomic<bool> stop{false};
  int seen = 0;
  const TrialResult r = run_trial(rt, cfg, 0, [&](const EpisodeRecord&) { if (++seen == 2) stop = true; }, &stop);
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.episodes.size(), 2u);
}

TEST(Runner, ComposeRefusesBadPluginParametersWithTheirLocation) {
  const Config cfg = parse_config(
      "env: {name: two_rooms, params: {stochastic: maybe}}\n"
      "agent: {model: tabular_model, planner: value_iteration}\n",
      "exp.yaml");
  Runtime rt;
  try {
    compose(rt, cfg, 1);
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml:1:45: env.params.stochastic: expected true or false"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace

// experiment.model_accuracy (the book's Fig. 6.8): the learned model scored
// against the env's true model every N steps of a trial.
namespace accuracy {

const char* kOneRoom = "{stochastic: false, sensors: code, rooms: ['##D##', 'E...#', '#...L', '#####'], keyless_rooms: [0]}";

Config config(const std::string& model, const std::string& explorer, uint32_t steps, const std::string& every,
              const std::string& env = kOneRoom, const std::string& arch = "{type: sequential, deterministic: true, rollouts_per_step: 20}") {
  return parse_config("env: {name: light_world, params: " + env + "}\nagent:\n  model: " + model +
                          "\n  planner: {name: uct_planner, params: {max_depth: 5}}\n  explorer: " + explorer +
                          "\narchitecture: " + arch + "\nexperiment: {episodes: 1, max_steps: " + std::to_string(steps) +
                          ", seed: 3, model_accuracy: " + every + "}\n",
                      "exp.yaml");
}

std::vector<AccuracyPoint> points(const TrialResult& r) {
  std::vector<AccuracyPoint> v;
  for (const auto& e : r.episodes) v.insert(v.end(), e.model_accuracy.begin(), e.model_accuracy.end());
  return v;
}

}  // namespace accuracy

// In a small deterministic world a table that has tried every state-action
// is the true model: the distance falls from the untrained table's (which
// predicts staying put, right only for the steps that do not move) to 0.
TEST(ModelAccuracy, ATableThatTriedEverythingIsTheTrueModel) {
  Runtime rt;
  const TrialResult r = run_trial(
      rt, accuracy::config("{name: tabular_model, params: {known_count: 1, nbins: [0]}}",
                           "{name: epsilon_greedy, params: {epsilon: 1.0}}", 3000, "{every: 1000, samples: 300}"),
      0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  const auto p = accuracy::points(r);
  ASSERT_EQ(p.size(), 4u);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i].step, 1000 * i);
  EXPECT_GT(p[0].distance, 0.3);
  EXPECT_LT(p[0].distance, 1.0);
  EXPECT_LT(p[3].distance, 1e-9) << "every state-action tried: the table is exact";
}

// A forest before any experience predicts nothing (distance 1); measured
// through its next-state probabilities, in deterministic RTMBA as in the
// sequential architecture, and the trial file keeps every measurement.
TEST(ModelAccuracy, ScoredInBothArchitecturesAndKeptByTheTrialFile) {
  Runtime rt;
  const std::string forest = "{name: texplore_model, params: {learner: {name: random_forest, params: {trees: 3}}}}";
  const TrialResult seq = run_trial(rt, accuracy::config(forest, "greedy", 40, "{every: 20, samples: 100}"), 0, nullptr, nullptr);
  const TrialResult rtmba = run_trial(
      rt, accuracy::config(forest, "greedy", 40, "{every: 20, samples: 100}", accuracy::kOneRoom,
                           "{type: rtmba, deterministic: true, rollouts_per_step: 20}"),
      0, nullptr, nullptr);
  for (const TrialResult* r : {&seq, &rtmba}) {
    ASSERT_FALSE(r->failed) << r->error;
    const auto p = accuracy::points(*r);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].distance, 1.0);
    for (const auto& x : p) {
      EXPECT_GE(x.distance, 0.0);
      EXPECT_LE(x.distance, 1.0);
    }
    EXPECT_LT(p[2].distance, 1.0) << "after 40 steps the forest predicts something";
    const TrialRecord back = parse_trial_file(trial_file_text(trial_record(*r, "local")), "trial");
    const auto q = accuracy::points(back.result);
    ASSERT_EQ(q.size(), p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(q[i].step, p[i].step);
      EXPECT_EQ(q[i].distance, p[i].distance);
    }
  }
}

// experiment.record_actions (the book's Fig. 6.10): every use of the named
// actions with the state it was taken from, in both architectures and in
// real time, kept by the trial file.
TEST(RecordActions, EveryUseOfTheNamedActionsWithItsState) {
  const std::vector<std::string> archs = {"{type: sequential, deterministic: true, rollouts_per_step: 5}",
                                          "{type: rtmba, deterministic: true, rollouts_per_step: 5}",
                                          "{type: rtmba, deterministic: false, action_rate_hz: 500}"};
  for (const auto& arch : archs) {
    Runtime rt;
    const Config cfg = parse_config(
        std::string("env: {name: light_world, params: ") + accuracy::kOneRoom +
            "}\nagent:\n  model: {name: tabular_model, params: {nbins: [0]}}\n"
            "  planner: {name: uct_planner, params: {max_depth: 3}}\n"
            "  explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}\n"
            "architecture: " + arch + "\nexperiment: {episodes: 2, max_steps: 150, seed: 5, "
            "record_actions: [PRESS, PICKUP]}\n",
        "exp.yaml");
    const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
    ASSERT_FALSE(r.failed) << arch << ": " << r.error;
    ASSERT_EQ(r.episodes.size(), 2u) << arch;
    const tx::EnvSpec spec = compose(rt, cfg, 1).spec;
    const auto index = [&](const std::string& name) {
      return static_cast<uint32_t>(std::find(spec.actions.begin(), spec.actions.end(), name) - spec.actions.begin());
    };
    uint64_t uses = 0, last = 0, steps = 0;
    for (const auto& e : r.episodes) {
      steps += e.steps;
      for (const auto& u : e.action_uses) {
        EXPECT_TRUE(u.action == index("PRESS") || u.action == index("PICKUP")) << arch << ": action " << u.action;
        EXPECT_GT(u.step, last) << arch << ": steps of the trial, in order";
        EXPECT_LE(u.step, steps) << arch << ": within the episodes so far";
        last = u.step;
        ASSERT_EQ(u.state.size(), spec.num_features()) << arch;
        EXPECT_EQ(u.state[0], 0.0) << arch << ": one room";
        ++uses;
      }
    }
    // Uniform actions: 2 of the 6 on about a third of the 300 steps.
    EXPECT_GT(uses, 60u) << arch;
    EXPECT_LT(uses, 140u) << arch;
    const TrialRecord back = parse_trial_file(trial_file_text(trial_record(r, "local")), "trial");
    for (size_t ep = 0; ep < r.episodes.size(); ++ep) {
      const auto& a = r.episodes[ep].action_uses;
      const auto& b = back.result.episodes[ep].action_uses;
      ASSERT_EQ(a.size(), b.size()) << arch;
      for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].step, b[i].step);
        EXPECT_EQ(a[i].action, b[i].action);
        EXPECT_EQ(a[i].state, b[i].state);
      }
    }
  }
}

TEST(RecordActions, AnActionTheEnvLacksOrABadListRefusedWithItsPlace) {
  Runtime rt;
  try {
    compose(rt, parse_config("env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                             "experiment: {record_actions: [NORTH, JUMP]}\n",
                             "exp.yaml"),
            1);
    ADD_FAILURE() << "two_rooms has no JUMP";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exp.yaml:3:38: experiment.record_actions[1]: env 'two_rooms' has no action 'JUMP' (its "
                        "actions: "),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  for (const auto& [bad, why] : std::vector<std::pair<std::string, std::string>>{
           {"NORTH", "expected a list of action names"},
           {"[NORTH, NORTH]", "action 'NORTH' is listed twice"},
           {"[{a: 1}]", "exp.yaml:3:"}}) {
    try {
      parse_config("env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                   "experiment: {record_actions: " + bad + "}\n",
                   "exp.yaml");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const tx::Error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << bad << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("exp.yaml:3:"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelAccuracy, RefusedWhereItCannotBeMeasured) {
  Runtime rt;
  try {
    compose(rt, parse_config("env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                             "experiment: {model_accuracy: {every: 10}}\n",
                             "exp.yaml"),
            1);
    ADD_FAILURE() << "two_rooms has no true model";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml:3:30: experiment.model_accuracy: env 'two_rooms' offers no true model"),
              std::string::npos)
        << e.what();
  }
  try {
    accuracy::config("tabular_model", "greedy", 10, "{every: 5}", accuracy::kOneRoom,
                     "{type: rtmba, deterministic: false}");
    ADD_FAILURE() << "real time";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("model_accuracy: real-time RTMBA cannot stop to measure"), std::string::npos)
        << e.what();
  }
  try {
    accuracy::config("tabular_model", "greedy", 10, "{every: 5, sample: 3}");
    ADD_FAILURE() << "unknown key";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("sample"), std::string::npos) << e.what();
  }
}

// A plugin that a plugin creates by a bare name (a DECORATE member) and that
// does not exist: the one-line error still starts with the file and line.
TEST(Compose, AnUnknownNestedPluginIsNamedWithTheFileAndLine) {
  Runtime rt;
  try {
    compose(rt,
            parse_config("env: two_rooms\nagent:\n  model: {name: texplore_model, params: {learner: {name: decorate, "
                         "params: {member: nope_tree}}}}\n  planner: uct_planner\n",
                         "exp.yaml"),
            1);
    ADD_FAILURE() << "an unknown member learner was accepted";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("exp.yaml:3:", 0), 0u) << what;
    EXPECT_NE(what.find("unknown learner plugin 'nope_tree'"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}
