// texplore summarize: per-run mean return over a range of episodes, with the
// 95% confidence interval over trials, from real experiment folders and from
// hand-written ones whose numbers are known; and its errors.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "texplore/core/results.hpp"

namespace {

using namespace txtest;

// The episodes.csv header written before the cost columns (cpu_time_s,
// peak_rss_mb, model_lag_max_ms) existed: such folders still read.
const std::string kHeaderBeforeCostColumns =
    "trial,episode,return,steps,terminated,wall_time_s,act_latency_median_us,act_latency_p99_us,"
    "act_latency_max_us,rollouts,model_updates,deadline_misses\n";
using Summarize = TempDir;

// Three trials; the third stops after 2 episodes. Steps equal -return.
std::string three_trials() {
  std::string csv = kHeaderBeforeCostColumns;
  const int returns[3][3] = {{-10, -6, -2}, {-12, -8, -4}, {-14, -10, 0}};
  for (int t = 0; t < 3; ++t)
    for (int e = 0; e < (t == 2 ? 2 : 3); ++e)
      csv += std::to_string(t) + "," + std::to_string(e) + "," + std::to_string(returns[t][e]) + "," +
             std::to_string(-returns[t][e]) + ",1,0.1,1,2,3,100,10,0\n";
  return csv;
}

TEST_F(Summarize, MeansOverTheRangePerTrialThenAcrossTrialsWithStudentT) {
  write(dir_ / "r" / "episodes.csv", three_trials());
  CliRun r = cli("summarize " + (dir_ / "r").string() + " --episodes 2-3");
  ASSERT_EQ(r.status, 0) << r.output;
  // Trial means -4 and -6 (the short trial is left out): mean -5, sd sqrt(2),
  // t(0.975, 1) = 12.706, half-width 12.706 * sqrt(2) / sqrt(2).
  EXPECT_NE(r.output.find("| r | 2–3 | 2 (1 shorter left out) | -5.00 | ± 12.71 | 5.0 | ± 12.7 |"),
            std::string::npos)
      << r.output;
  r = cli("summarize " + (dir_ / "r").string() + " --episodes 1");
  ASSERT_EQ(r.status, 0) << r.output;
  // -10, -12, -14: mean -12, sd 2, t(0.975, 2) = 4.303, half-width 4.303 * 2 / sqrt(3).
  EXPECT_NE(r.output.find("| r | 1 | 3 | -12.00 | ± 4.97 |"), std::string::npos) << r.output;
  r = cli("summarize " + (dir_ / "r").string() + " --episodes last:2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| r | 2–3 | 2 (1 shorter left out) | -5.00 |"), std::string::npos) << r.output;
  r = cli("summarize " + (dir_ / "r").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| r | 1–3 | 2 (1 shorter left out) | -7.00 |"), std::string::npos) << r.output;
}

TEST_F(Summarize, OneRowPerRunOfASweep) {
  const std::string yaml =
      "name: sum\nenv: two_rooms\n"
      "agent: {model: {name: tabular_model, params: {known_count: 2}}, planner: value_iteration}\n"
      "experiment: {trials: 3, episodes: 6, output: " + (dir_ / "out").string() + "}\n"
      "sweep:\n  grid: {agent.model.params.known_count: [1, 2]}\n";
  ASSERT_EQ(cli("sweep --quiet " + file("s.yaml", yaml)).status, 0);
  const CliRun r = cli("summarize " + (dir_ / "out").string() + " --episodes 4-6");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| run | episodes | trials | mean return | 95% CI | mean steps | 95% CI |"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("| known_count=1 | 4–6 | 3 | -"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| known_count=2 | 4–6 | 3 | -"), std::string::npos) << r.output;
}

// experiment.model_accuracy: a second table, the mean distance per step over
// the trials, from a real run; runs without measurements print none.
TEST_F(Summarize, ModelAccuracyPerStepWhenMeasured) {
  const std::string yaml =
      "name: acc\nenv: {name: light_world, params: {stochastic: false, sensors: code, rooms: ['##D##', 'E...#', "
      "'#...L', '#####'], keyless_rooms: [0]}}\n"
      "agent: {model: {name: tabular_model, params: {nbins: [0]}}, planner: {name: uct_planner, params: {max_depth: 5}},"
      " explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}}\n"
      "architecture: {rollouts_per_step: 10}\n"
      "experiment: {trials: 3, episodes: 1, max_steps: 40, model_accuracy: {every: 20, samples: 50}, output: " +
      (dir_ / "acc").string() + "}\n";
  ASSERT_EQ(cli("run --quiet " + file("a.yaml", yaml)).status, 0);
  const CliRun r = cli("summarize " + (dir_ / "acc").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| run | step | trials | mean variational distance | 95% CI |"), std::string::npos)
      << r.output;
  for (const char* step : {"| acc | 0 | 3 | ", "| acc | 20 | 3 | ", "| acc | 40 | 3 | "})
    EXPECT_NE(r.output.find(step), std::string::npos) << step << "\n" << r.output;
  write(dir_ / "r" / "episodes.csv", three_trials());
  EXPECT_EQ(cli("summarize " + (dir_ / "r").string()).output.find("variational"), std::string::npos);
}

TEST_F(Summarize, BadFoldersAndRangesAreOneLineErrors) {
  CliRun r = cli("summarize " + (dir_ / "nope").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;
  r = cli("summarize " + dir_.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("no results"), std::string::npos) << r.output;
  write(dir_ / "r" / "episodes.csv", three_trials());
  r = cli("summarize " + (dir_ / "r").string() + " --episodes 9-");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("at most 3 episodes"), std::string::npos) << r.output;
  for (const char* bad : {"3-2", "0-3", "x", "last:", "-4"}) {
    r = cli("summarize " + (dir_ / "r").string() + " --episodes " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find("--episodes"), std::string::npos) << r.output;
  }
  r = cli("summarize");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("expected one experiment folder"), std::string::npos) << r.output;
}

}  // namespace
