// Sweep expansion: grids and variants become readable runs, every path is
// checked, and errors name the sweep file's line.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "texplore/core/experiment.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/sdk/error.hpp"

namespace {

using namespace texplore;

const char* kBase =
    "name: base\n"
    "env: two_rooms\n"
    "agent:\n"
    "  model: {name: tabular_model, params: {known_count: 3}}\n"
    "  planner: value_iteration\n"
    "experiment: {trials: 2, episodes: 3, output: /tmp/x}\n";

std::string error_of(const std::string& text) {
  try {
    parse_sweep(text, "sweep.yaml");
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, FileWithoutSweepIsOneRunInTheOutputFolder) {
  const SweepPlan p = parse_sweep(kBase, "sweep.yaml");
  EXPECT_FALSE(p.is_sweep);
  ASSERT_EQ(p.runs.size(), 1u);
  EXPECT_EQ(p.runs[0].name, "base");
  EXPECT_EQ(p.output, "/tmp/x");
  EXPECT_EQ(p.runs[0].config.experiment.output, "/tmp/x");
}

TEST(Sweep, GridTimesVariantsWithReadableNames) {
  const SweepPlan p = parse_sweep(std::string(kBase) +
                                      "sweep:\n"
                                      "  grid:\n"
                                      "    agent.model.params.known_count: [1, 5]\n"
                                      "    env.params.stochastic: [true, false]\n"
                                      "  variants:\n"
                                      "    - {name: a, set: {experiment.episodes: 4}}\n"
                                      "    - {name: b, agent.planner.params.epsilon: 0.5}\n",
                                  "sweep.yaml");
  EXPECT_TRUE(p.is_sweep);
  ASSERT_EQ(p.runs.size(), 8u);
  EXPECT_EQ(p.runs[0].name, "a,known_count=1,stochastic=true");
  EXPECT_EQ(p.runs[1].name, "a,known_count=1,stochastic=false");
  EXPECT_EQ(p.runs[7].name, "b,known_count=5,stochastic=false");
  EXPECT_EQ(p.runs[0].config.experiment.episodes, 4u);
  EXPECT_EQ(p.runs[7].config.experiment.episodes, 3u);
  EXPECT_EQ(p.runs[7].config.planner.params->get("epsilon")->scalar, "0.5");
  EXPECT_EQ(p.runs[7].config.model.params->get("known_count")->scalar, "5");
  EXPECT_EQ(p.runs[2].config.env.params->get("stochastic")->scalar, "true");
  EXPECT_EQ(p.runs[2].config.env.name, "two_rooms") << "scalar plugin choice became {name, params}";
  EXPECT_EQ(p.runs[3].config.experiment.output, "/tmp/x/a,known_count=5,stochastic=false");
  ASSERT_EQ(p.runs[3].assignments.size(), 3u);
  EXPECT_EQ(p.runs[3].assignments[0].first, "experiment.episodes");
  EXPECT_EQ(p.runs[3].assignments[1].first, "agent.model.params.known_count");
  EXPECT_EQ(p.runs[3].assignments[1].second, "5");
}

TEST(Sweep, ShorthandGridAndSameLeafNamesDisambiguated) {
  const SweepPlan p = parse_sweep(std::string(kBase) +
                                      "sweep:\n"
                                      "  agent.model.params.gamma: [0.9]\n"
                                      "  agent.planner.params.gamma: [0.95, 0.99]\n",
                                  "sweep.yaml");
  ASSERT_EQ(p.runs.size(), 2u);
  EXPECT_EQ(p.runs[0].name, "model.params.gamma=0.9,planner.params.gamma=0.95");
}

TEST(Sweep, WholeSubtreeVariant) {
  const SweepPlan p = parse_sweep(std::string(kBase) +
                                      "sweep:\n  variants:\n"
                                      "    - {name: eps, set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.2}}}}\n",
                                  "sweep.yaml");
  ASSERT_EQ(p.runs.size(), 1u);
  EXPECT_EQ(p.runs[0].config.explorer.name, "epsilon_greedy");
  EXPECT_EQ(p.runs[0].config.explorer.params->get("epsilon")->path, "agent.explorer.params.epsilon");
}

TEST(Sweep, MissingParentIsAnErrorAtTheSweepLine) {
  const std::string e = error_of(std::string(kBase) + "sweep:\n  grid:\n    agent.modle.params.trees: [1, 5]\n");
  EXPECT_NE(e.find("sweep.yaml:9:5"), std::string::npos) << e;
  EXPECT_NE(e.find("sweep path 'agent.modle.params.trees' does not exist"), std::string::npos) << e;
  EXPECT_NE(e.find("'agent' has no key 'modle' (it has: model, planner)"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(Sweep, UnknownStructuralLeafIsRejectedByTheFileRules) {
  const std::string e = error_of(std::string(kBase) + "sweep:\n  experiment.episdoes: [1, 5]\n");
  EXPECT_NE(e.find("sweep.yaml:8:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'episdoes'"), std::string::npos) << e;
  EXPECT_NE(e.find("in sweep run"), std::string::npos) << e;
}

TEST(Sweep, UnknownPluginParameterIsRejectedWhenComposed) {
  // The leaf may be a plugin default, so it passes the load, and the
  // plugin's schema refuses it when every run is composed before running.
  const SweepPlan p = parse_sweep(std::string(kBase) + "sweep:\n  agent.model.params.known_cuont: [1]\n",
                                  "sweep.yaml");
  try {
    check_plan(p, {});
    FAIL() << "accepted an unknown parameter";
  } catch (const tx::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sweep.yaml:8:3"), std::string::npos) << m;
    EXPECT_NE(m.find("known_cuont"), std::string::npos) << m;
    EXPECT_NE(m.find("in sweep run 'known_cuont=1'"), std::string::npos) << m;
  }
}

TEST(Sweep, CheckPlanDescribesEveryRunInOrder) {
  const SweepPlan p = parse_sweep(std::string(kBase) + "sweep:\n  env.params.stochastic: [true, false]\n", "sweep.yaml");
  const std::vector<RunCheck> checks = check_plan(p, {});
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].run, "stochastic=true");
  EXPECT_EQ(checks[1].run, "stochastic=false");
  for (const RunCheck& c : checks) {
    EXPECT_EQ(c.spec.name, "two_rooms");
    EXPECT_EQ(c.spec.num_features(), 2u);
    EXPECT_EQ(c.spec.num_actions(), 4u);
  }
}

TEST(Sweep, BadValueNamesTheSweepValue) {
  const std::string e = error_of(std::string(kBase) + "sweep:\n  experiment.trials: [2, lots]\n");
  EXPECT_NE(e.find("sweep.yaml:8:26"), std::string::npos) << e;
  EXPECT_NE(e.find("experiment.trials: expected an integer, got 'lots'"), std::string::npos) << e;
}

TEST(Sweep, StructuralErrors) {
  EXPECT_NE(error_of(std::string(kBase) + "sweep: [1]\n").find("sweep: expected a map"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {}\n").find("needs a grid or variants"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {experiment.trials: []}\n").find("non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {experiment.output: [a, b]}\n").find("cannot be swept"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {variants: [{set: {experiment.trials: 1}}]}\n")
                .find("a variant needs a name"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {variants: [{name: a/b, experiment.trials: 1}]}\n")
                .find("names a folder"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {variants: [{name: a}, {name: a}]}\n").find("duplicate variant"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {agent.model.params.known_count.x: [1]}\n").find("not a map"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "sweep: {\"experiment..trials\": [1]}\n").find("empty part"),
            std::string::npos);
}

TEST(Sweep, MissingSectionsAndParamsAreCreated) {
  const SweepPlan p = parse_sweep(
      "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
      "sweep: {architecture.rollouts_per_step: [10], agent.planner.params.epsilon: [0.1], plot.window: [5]}\n",
      "sweep.yaml");
  ASSERT_EQ(p.runs.size(), 1u);
  EXPECT_EQ(p.runs[0].config.architecture.rollouts_per_step, 10u);
  EXPECT_EQ(p.runs[0].config.plot.window, 5u);
  EXPECT_EQ(p.runs[0].config.planner.params->get("epsilon")->scalar, "0.1");
}

std::string select_error(SweepPlan& p, const std::vector<std::string>& names) {
  try {
    select_runs(p, names);
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, RunsChosenByNameOrVariantInTheFilesOrder) {
  const std::string text = std::string(kBase) +
                           "sweep:\n"
                           "  grid: {agent.model.params.known_count: [1, 5]}\n"
                           "  variants:\n"
                           "    - {name: a, set: {experiment.episodes: 4}}\n"
                           "    - {name: b, set: {experiment.episodes: 5}}\n";
  SweepPlan all = parse_sweep(text, "sweep.yaml");
  select_runs(all, {});
  EXPECT_FALSE(all.partial) << "no --run: every run";
  EXPECT_EQ(all.runs.size(), 4u);

  SweepPlan p = parse_sweep(text, "sweep.yaml");
  select_runs(p, {"b,known_count=5", "a"});  // a variant: both its grid points
  ASSERT_EQ(p.runs.size(), 3u);
  EXPECT_TRUE(p.partial);
  EXPECT_EQ(p.runs[0].name, "a,known_count=1");
  EXPECT_EQ(p.runs[1].name, "a,known_count=5");
  EXPECT_EQ(p.runs[2].name, "b,known_count=5");
  EXPECT_EQ(p.runs[2].config.experiment.episodes, 5u);
  EXPECT_EQ(p.runs[2].config.experiment.output, "/tmp/x/b,known_count=5") << "the folder of the whole sweep's run";
  EXPECT_EQ(p.file_runs, (std::vector<std::string>{"a,known_count=1", "a,known_count=5", "b,known_count=1",
                                                   "b,known_count=5"}));

  SweepPlan q = parse_sweep(text, "sweep.yaml");
  select_runs(q, {"a", "b"});
  EXPECT_FALSE(q.partial) << "every run chosen is the whole sweep";

  SweepPlan bad = parse_sweep(text, "sweep.yaml");
  EXPECT_EQ(select_error(bad, {"a", "c"}),
            "sweep.yaml: --run 'c': no run or variant of that name (the runs: a,known_count=1, a,known_count=5, "
            "b,known_count=1, b,known_count=5)");
  SweepPlan prefix = parse_sweep(text, "sweep.yaml");
  EXPECT_NE(select_error(prefix, {"a,known"}), "") << "a name matches whole parts only";
  SweepPlan single = parse_sweep(kBase, "sweep.yaml");
  EXPECT_EQ(select_error(single, {"base"}),
            "sweep.yaml: --run 'base': the file has no sweep: block, so no runs to choose from");
}

TEST(Sweep, SafeNames) {
  EXPECT_EQ(safe_name("a/b c"), "a_b_c");
  EXPECT_EQ(safe_name(".."), "_..");
  EXPECT_EQ(safe_name("k=[1, 2]"), "k=_1,_2_");
}

}  // namespace
