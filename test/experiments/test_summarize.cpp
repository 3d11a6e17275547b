// texplore summarize: per-run mean return over a range of episodes, with the
// 95% confidence interval over trials, from real experiment folders and from
// hand-written ones whose numbers are known; and its errors.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/welch_test.hpp"

#include <cmath>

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
  EXPECT_NE(r.output.find("expected one or more experiment folders"), std::string::npos) << r.output;
}

// Student t's two-sided p against closed forms (1 and 2 degrees of freedom)
// and the 95% quantiles of the confidence intervals' table.
TEST(WelchTest, StudentTTailsMatchClosedFormsAndTheQuantileTable) {
  EXPECT_NEAR(texplore::student_t_two_sided_p(0, 7), 1.0, 1e-12);
  EXPECT_NEAR(texplore::student_t_two_sided_p(1, 1), 0.5, 1e-12);        // Cauchy: P(|T| >= 1) = 1/2
  EXPECT_NEAR(texplore::student_t_two_sided_p(-1, 1), 0.5, 1e-12);
  for (double t : {0.3, 2.0, 9.0})                                         // dof 2: 1 - t / sqrt(2 + t^2)
    EXPECT_NEAR(texplore::student_t_two_sided_p(t, 2), 1 - t / std::sqrt(2 + t * t), 1e-12) << t;
  const double t95[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228};
  for (int dof = 1; dof <= 10; ++dof) EXPECT_NEAR(texplore::student_t_two_sided_p(t95[dof - 1], dof), 0.05, 2e-4);
  EXPECT_NEAR(texplore::student_t_two_sided_p(1.96, 1e7), 0.05, 1e-4);  // the normal limit
  EXPECT_TRUE(std::isnan(texplore::student_t_two_sided_p(1, 0)));
  EXPECT_NEAR(texplore::regularized_incomplete_beta(0.3, 1, 1), 0.3, 1e-12);
  EXPECT_NEAR(texplore::regularized_incomplete_beta(0.3, 2, 1), 0.09, 1e-12);  // x^a when b = 1
  EXPECT_NEAR(texplore::regularized_incomplete_beta(0.8, 3, 1), 0.512, 1e-12);
}

TEST(WelchTest, StatisticDegreesOfFreedomAndUndefinedCases) {
  // Means 2 and 5, both variances 1, n = 3: t = -3 / sqrt(2/3), dof = 4.
  const texplore::WelchTest w = texplore::welch_test({1, 2, 3}, {4, 5, 6});
  EXPECT_NEAR(w.t, -3 / std::sqrt(2.0 / 3), 1e-12);
  EXPECT_NEAR(w.dof, 4, 1e-12);
  EXPECT_NEAR(w.p, 0.0213116411, 1e-8);  // the t(4) tail, integrated numerically
  // Unequal variances: the degrees of freedom fall below n_a + n_b - 2.
  EXPECT_LT(texplore::welch_test({0, 0.1, -0.1, 0.05}, {10, -10, 30, -30}).dof, 4);
  EXPECT_TRUE(std::isnan(texplore::welch_test({1}, {2, 3}).p));
  EXPECT_TRUE(std::isnan(texplore::welch_test({2, 2}, {3, 3}).p));
}

// --against: each run's difference to the reference and Welch's p, from a
// hand-written two-run folder; an unknown reference is a one-line error.
TEST_F(Summarize, AgainstAReferenceRunAddsTheDifferenceAndWelchsP) {
  write(dir_ / "out" / "index.json",
        R"({"runs": [{"name": "a", "dir": "a", "settings": []}, {"name": "b", "dir": "b", "settings": []}]})");
  std::string a = kHeaderBeforeCostColumns, b = kHeaderBeforeCostColumns;
  for (int t = 0; t < 3; ++t) {
    a += std::to_string(t) + ",0," + std::to_string(1 + t) + ",5,1,0.1,1,2,3,100,10,0\n";
    b += std::to_string(t) + ",0," + std::to_string(4 + t) + ",5,1,0.1,1,2,3,100,10,0\n";
  }
  write(dir_ / "out" / "a" / "episodes.csv", a);
  write(dir_ / "out" / "b" / "episodes.csv", b);
  CliRun r = cli("summarize " + (dir_ / "out").string() + " --against a");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| mean steps | 95% CI | vs a | p (Welch) |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| a | 1 | 3 | 2.00 | ± 2.48 | 5.0 | ± 0.0 | reference | |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| b | 1 | 3 | 5.00 | ± 2.48 | 5.0 | ± 0.0 | +3.00 | 0.0213 |"), std::string::npos)
      << r.output;
  // Several folders: one table, each run named FOLDER/RUN (a folder of one
  // run keeps its name), so runs saved apart are tested against each other.
  write(dir_ / "c" / "episodes.csv", a);
  r = cli("summarize " + (dir_ / "out").string() + " " + (dir_ / "c").string() + "/ --against c");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| out/a | 1 | 3 | 2.00 | ± 2.48 | 5.0 | ± 0.0 | +0.00 | 1 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| out/b | 1 | 3 | 5.00 | ± 2.48 | 5.0 | ± 0.0 | +3.00 | 0.0213 |"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("| c | 1 | 3 | 2.00 | ± 2.48 | 5.0 | ± 0.0 | reference | |"), std::string::npos) << r.output;
  r = cli("summarize " + (dir_ / "out").string() + " --against c");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("--against 'c': no run of that name"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(runs: a, b)"), std::string::npos) << r.output;
}

}  // namespace
