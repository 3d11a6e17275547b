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

// ---- --strategies -----------------------------------------------------------------

// A run of trial files with the given weights per trial (one list per
// episode), named like LEO's strategies.
void write_strategy_trials(const fs::path& run, const std::vector<std::vector<std::vector<double>>>& weights) {
  for (uint32_t t = 0; t < weights.size(); ++t) {
    texplore::TrialRecord rec;
    rec.result.trial = t;
    rec.result.strategy_names = {"greedy", "vanir_novelty_only", "max:X", "min:X"};
    for (uint32_t e = 0; e < weights[t].size(); ++e) {
      texplore::EpisodeRecord ep;
      ep.trial = t;
      ep.episode = e;
      ep.episode_return = -5;
      ep.steps = 5;
      ep.strategy_weights = weights[t][e];
      rec.result.episodes.push_back(ep);
    }
    write(run / "trials" / texplore::trial_file_name(t), texplore::trial_file_text(rec));
  }
}

// The weights after the range's last episode and Eq. 23's chances, from
// hand-written trials whose numbers are worked out by hand: after episode 2,
// trial 0 has w = (1, 0.99, 1, 0.98) and trial 1 (0.9, 1, 1, 0.95); at
// beta = 100 Eq. 23 gives trial 0 P = (0.3995, 0.1470, 0.3995, 0.0541) and
// trial 1 P = (2.26e-5, 0.4983, 0.4983, 0.0034). Trial 2 stops after one
// episode and is left out.
TEST_F(Summarize, StrategiesGivesTheWeightsAfterAnEpisodeAndEq23sChances) {
  write_strategy_trials(dir_ / "s", {{{1, 1, 1, 1}, {1.0, 0.99, 1.0, 0.98}},
                                     {{1, 1, 1, 1}, {0.9, 1.0, 1.0, 0.95}},
                                     {{0.5, 0.5, 0.5, 0.5}}});
  CliRun r = cli("summarize " + (dir_ / "s").string() + " --strategies --episodes 2 --beta 100 --group greedy,vanir_");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| run | after episode | trials | strategy | mean weight | 95% CI | Eq. 23 chance (beta) | "
                          "by trial |"),
            std::string::npos)
      << r.output;
  // Means over 2 trials; half-widths t(0.975, 1) = 12.706 times sd / sqrt(2).
  for (const char* row : {"| s | 2 | 2 (1 without weights left out) | greedy | 0.950 | ± 0.635 | 0.200 (100) | 2.3e-05–0.399 |",
                          "| s | 2 | 2 (1 without weights left out) | vanir_novelty_only | 0.995 | ± 0.064 | 0.323 (100) | 0.147–0.498 |",
                          "| s | 2 | 2 (1 without weights left out) | max:X | 1.000 | ± 0.000 | 0.449 (100) | 0.399–0.498 |",
                          "| s | 2 | 2 (1 without weights left out) | min:X | 0.965 | ± 0.191 | 0.029 (100) | 0.003–0.054 |",
                          "| s | 2 | 2 (1 without weights left out) | all max:/min: feature strategies |  |  | 0.478 (100) | 0.454–0.502 |",
                          "| s | 2 | 2 (1 without weights left out) | strategies named greedy* or vanir_* |  |  | 0.522 (100) | 0.498–0.546 |"})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
    // After episode 1 every trial has weights; all are equal, so Eq. 23 is uniform.
  r = cli("summarize " + (dir_ / "s").string() + " --strategies --episodes 1 --beta 100");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| s | 1 | 3 | greedy | 0.833 | "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| s | 1 | 3 | greedy | 0.833 | ± 0.717 | 0.250 (100) | 0.250–0.250 |"), std::string::npos)
      << r.output;
  // No config says which explorer learnt the weights: no beta, no chance.
  r = cli("summarize " + (dir_ / "s").string() + " --strategies");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| s | 2 | 2 (1 without weights left out) | greedy | 0.950 | ± 0.635 | n/a (give --beta) | |"),
            std::string::npos)
      << r.output;
}

// A real LEO run: every strategy gets a row, beta comes from the run's
// resolved config (the plugin's default, or the file's), and the weights are
// those of the trial files.
TEST_F(Summarize, StrategiesOfARealLeoRunTakeBetaFromItsConfig) {
  auto yaml = [&](const std::string& params, const std::string& out) {
    return "name: leo\nenv: {name: two_rooms, params: {stochastic: false}}\n"
           "agent: {model: {name: tabular_model, params: {nbins: [0]}}, planner: {name: uct_planner, params: "
           "{max_depth: 10}}, explorer: {name: leo, params: {strategies: [greedy, vanir_unvisited_only]" + params +
           "}}}\n"
           "architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}\n"
           "experiment: {trials: 2, episodes: 3, max_steps: 30, output: " + (dir_ / out).string() + "}\n";
  };
  ASSERT_EQ(cli("run --quiet " + file("a.yaml", yaml("", "a"))).status, 0);
  ASSERT_EQ(cli("run --quiet " + file("b.yaml", yaml(", beta: 5", "b"))).status, 0);
  const CliRun r = cli("summarize " + (dir_ / "a").string() + " " + (dir_ / "b").string() + " --strategies");
  ASSERT_EQ(r.status, 0) << r.output;
  const texplore::TrialResult t0 =
      texplore::parse_trial_file(read(dir_ / "a" / "trials" / texplore::trial_file_name(0)), "t0").result;
  const texplore::TrialResult t1 =
      texplore::parse_trial_file(read(dir_ / "a" / "trials" / texplore::trial_file_name(1)), "t1").result;
  ASSERT_FALSE(t0.strategy_names.empty());
  ASSERT_EQ(t0.episodes.size(), 3u);
  for (size_t i = 0; i < t0.strategy_names.size(); ++i) {
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.3f",
                  (t0.episodes[2].strategy_weights[i] + t1.episodes[2].strategy_weights[i]) / 2);
    const std::string row = "| a/leo | 3 | 2 | " + t0.strategy_names[i] + " | " + mean + " | ";
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
  }
  EXPECT_NE(r.output.find("| a/leo | 3 | 2 | all max:/min: feature strategies |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" (100) | "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| b/leo | 3 | 2 | greedy | "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" (5) | "), std::string::npos) << r.output;
}

TEST_F(Summarize, StrategiesErrorsAreOneLine) {
  write(dir_ / "r" / "episodes.csv", three_trials());
  CliRun r = cli("summarize " + (dir_ / "r").string() + " --strategies");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("--strategies: no run has strategy weights"), std::string::npos) << r.output;
  write_strategy_trials(dir_ / "s", {{{1, 1, 1, 1}}});
  r = cli("summarize " + (dir_ / "s").string() + " --strategies --group task,foo");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("--group: no strategy is named task* or foo* (it has greedy, vanir_novelty_only"),
            std::string::npos)
      << r.output;
  r = cli("summarize " + (dir_ / "s").string() + " --strategies --episodes 4");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no run has strategy weights after episode 4"), std::string::npos) << r.output;
  for (const char* bad : {"--strategies --beta 0", "--strategies --beta x", "--strategies --beta inf",
                          "--strategies --group ,", "--strategies --against s", "--beta 5", "--group vanir_"}) {
    r = cli("summarize " + (dir_ / "s").string() + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
  }
}

}  // namespace
