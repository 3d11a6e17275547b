// The experiment engine in-process: parallel trials equal sequential ones,
// the output layout, resume, trial files and the progress display.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "helpers.hpp"
#include "texplore/core/experiment.hpp"
#include "texplore/core/progress.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"

namespace {

using namespace texplore;
using namespace txtest;

std::string sweep_text(const fs::path& out, int trials = 3, int episodes = 6) {
  return "name: small\n"
         "env: two_rooms\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 2}}\n"
         "  planner: value_iteration\n"
         "experiment: {trials: " + std::to_string(trials) + ", episodes: " + std::to_string(episodes) +
         ", seed: 11, threshold: -40, output: " + out.string() + "}\n"
         "plot: {window: 2}\n"
         "sweep:\n"
         "  variants:\n"
         "    - {name: det, env.params.stochastic: false}\n"
         "    - {name: stoch, env.params.stochastic: true}\n";
}

struct Quiet {
  std::ostringstream out, err;
  ExperimentOptions options(unsigned jobs) {
    ExperimentOptions o;
    o.jobs = jobs;
    o.quiet = true;
    o.out = &out;
    o.err = &err;
    return o;
  }
};

std::string section(const std::string& json, const std::string& from, const std::string& to) {
  const size_t a = json.find(from), b = json.find(to, a);
  return a == std::string::npos ? "" : json.substr(a, b - a);
}

using ExperimentParallel = TempDir;

// CPU per trial over the trials that record it: one saved before the
// column existed (all 0), a failed one and an interrupted one are left out.
TEST(CostSummary, CpuPerTrialLeavesOutTrialsWithoutTheColumn) {
  auto trial = [](std::vector<double> cpu, bool failed = false, bool interrupted = false) {
    TrialResult t;
    t.failed = failed;
    t.interrupted = interrupted;
    for (double c : cpu) {
      EpisodeRecord e;
      e.cpu_time_s = c;
      t.episodes.push_back(e);
    }
    return t;
  };
  const MeanCI m = cpu_time_per_trial({trial({1, 2}), trial({2, 4}), trial({0, 0}), trial({50}, true), trial({70}, false, true)});
  EXPECT_EQ(m.n, 2u);
  EXPECT_DOUBLE_EQ(m.mean, 4.5);
}

// A run ends with a table of what each run learned (first and last 10
// episodes with 95% CIs, CPU time), and every episode records its cost.
TEST_F(ExperimentParallel, RunEndsWithWhatWasLearnedAndRecordsItsCost) {
  Quiet q;
  const auto out = run_experiment(parse_sweep(sweep_text(dir_ / "s", 3, 12), "s.yaml"), q.options(2));
  ASSERT_EQ(out.exit_code(), 0) << q.err.str();
  const std::string text = q.out.str();
  EXPECT_NE(text.find("run    trials  first 10 episodes"), std::string::npos) << text;
  for (const char* run : {"\ndet  ", "\nstoch"}) EXPECT_NE(text.find(run), std::string::npos) << text;
  EXPECT_NE(text.find(" ± "), std::string::npos) << text;
  for (const char* run : {"det", "stoch"}) {
    const fs::path csv = dir_ / "s" / run / "episodes.csv";
    const auto trials = parse_episodes_csv(read(csv), csv.string());
    ASSERT_EQ(trials.size(), 3u);
    double cpu = 0;
    for (const auto& t : trials) {
      ASSERT_EQ(t.episodes.size(), 12u);
      for (const auto& e : t.episodes) {
        EXPECT_GE(e.cpu_time_s, 0);
        EXPECT_GT(e.peak_rss_mb, 1.0);     // MiB: a process holds more than one
        EXPECT_GT(e.model_lag_max_ms, 0);  // every episode updates the model at least once
        cpu += e.cpu_time_s;
      }
    }
    EXPECT_GT(cpu, 0);
    const std::string summary = read(dir_ / "s" / run / "summary.json");
    EXPECT_NE(summary.find("\"cost\": {\"cpu_time_s_per_trial_mean\": "), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"model_lag_max_ms\": "), std::string::npos) << summary;
  }
}

TEST_F(ExperimentParallel, ConcurrentTrialsEqualSequentialBitForBit) {
  Quiet q1, q3;
  const auto one = run_experiment(parse_sweep(sweep_text(dir_ / "one", 4, 8), "s.yaml"), q1.options(1));
  const auto three = run_experiment(parse_sweep(sweep_text(dir_ / "three", 4, 8), "s.yaml"), q3.options(3));
  EXPECT_EQ(one.exit_code(), 0) << q1.err.str();
  EXPECT_EQ(three.exit_code(), 0) << q3.err.str();
  EXPECT_EQ(one.saved, 8u);
  EXPECT_EQ(three.ran, 8u);
  const std::string a = experiment_fingerprint(dir_ / "one"), b = experiment_fingerprint(dir_ / "three");
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, b);
  for (const char* run : {"det", "stoch"}) {
    const std::string sa = read(dir_ / "one" / run / "summary.json"), sb = read(dir_ / "three" / run / "summary.json");
    EXPECT_EQ(section(sa, "\"return_per_episode\"", "\"time_to_threshold\""),
              section(sb, "\"return_per_episode\"", "\"time_to_threshold\""));
  }
}

// Real-time trials run side by side in one process (--jobs) share TBB's
// workers, and a planning slice chain never leaves its arena: with fewer
// workers than the trials' planning threads, a trial planned nothing until
// another ended. More trials than this machine has hardware threads, each a
// fixed 30 steps (Stock Trading never ends earlier), must all plan. 10 Hz
// gives each trial 3 s: at 50 Hz a trial under TSan on a loaded machine could
// end its 0.6 s before its first rollout, with or without the defect.
TEST_F(ExperimentParallel, ConcurrentRealTimeTrialsEachGetTheirPlanningWorkers) {
  const unsigned trials = std::max(2u, std::thread::hardware_concurrency()) + 1;
  const std::string f = file("rt.yaml",
                             "env: stock_trading\n"
                             "agent: {model: tabular_model, planner: uct_planner}\n"
                             "architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}\n"
                             "experiment: {trials: " + std::to_string(trials) + ", episodes: 1, max_steps: 30, "
                             "output: " + (dir_ / "rt").string() + "}\n");
  const CliRun r = cli("run --quiet --no-isolate --jobs " + std::to_string(trials) + " " + f);
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path csv = dir_ / "rt" / "episodes.csv";
  const auto results = texplore::parse_episodes_csv(read(csv), csv.string());
  ASSERT_EQ(results.size(), trials);
  for (size_t t = 0; t < results.size(); ++t) {
    ASSERT_EQ(results[t].episodes.size(), 1u);
    EXPECT_EQ(results[t].episodes[0].steps, 30u);
    EXPECT_GT(results[t].episodes[0].rollouts, 0u) << "trial " << t << " never planned";
  }
}

using ExperimentOutputs = TempDir;

TEST_F(ExperimentOutputs, SweepLayoutIndexResolvedConfigsTrialsAndSummaries) {
  Quiet q;
  const auto res = run_experiment(parse_sweep(sweep_text(dir_ / "out"), "s.yaml"), q.options(2));
  ASSERT_EQ(res.exit_code(), 0) << q.err.str();
  const YAML::Node index = YAML::LoadFile((dir_ / "out" / "index.json").string());
  EXPECT_EQ(index["name"].as<std::string>(), "small");
  EXPECT_EQ(index["trials"].as<int>(), 6);
  EXPECT_EQ(index["saved"].as<int>(), 6);
  ASSERT_EQ(index["runs"].size(), 2u);
  EXPECT_EQ(index["runs"][1]["dir"].as<std::string>(), "stoch");
  EXPECT_EQ(index["runs"][1]["settings"][0]["path"].as<std::string>(), "env.params.stochastic");
  EXPECT_EQ(index["runs"][1]["spec"]["features"][1]["name"].as<std::string>(), "COL");
  for (const char* run : {"det", "stoch"}) {
    const fs::path d = dir_ / "out" / run;
    const std::string resolved = read(d / "config.resolved.yaml");
    EXPECT_NE(resolved.find("max_sweeps:"), std::string::npos) << "planner defaults filled in";
    EXPECT_NE(resolved.find(std::string("stochastic: ") + (run[0] == 'd' ? "false" : "true")), std::string::npos);
    const Config back = parse_config(resolved, "r.yaml");
    EXPECT_EQ(back.experiment.output, d.string());
    for (int t = 0; t < 3; ++t) EXPECT_TRUE(fs::exists(d / "trials" / trial_file_name(t))) << t;
    std::ifstream csv(d / "episodes.csv");
    int lines = 0;
    for (std::string l; std::getline(csv, l);) ++lines;
    EXPECT_EQ(lines, 1 + 3 * 6);
    const std::string summary = read(d / "summary.json");
    EXPECT_NE(summary.find("\"cumulative_mean\""), std::string::npos);
    EXPECT_NE(summary.find("\"threshold\": -40"), std::string::npos);
    EXPECT_NE(summary.find("\"time_to_threshold\": {\"window\": 2"), std::string::npos) << summary;
  }
  EXPECT_TRUE(q.out.str().find("plot with: texplore plot") != std::string::npos) << q.out.str();
}

// experiment.record_actions: <run>/actions.csv names the action and the
// state's features; the resolved configuration keeps the list.
TEST_F(ExperimentOutputs, RecordedActionsGoToActionsCsv) {
  Quiet q;
  const std::string text =
      "name: acts\nenv: {name: two_rooms, params: {stochastic: false}}\n"
      "agent: {model: {name: tabular_model, params: {nbins: [0]}}, planner: {name: uct_planner, params: "
      "{max_depth: 3}}, explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}}\n"
      "architecture: {rollouts_per_step: 5}\n"
      "experiment: {trials: 2, episodes: 2, max_steps: 30, record_actions: [NORTH], output: " +
      (dir_ / "acts").string() + "}\n";
  const auto res = run_experiment(parse_sweep(text, "a.yaml"), q.options(2));
  ASSERT_EQ(res.exit_code(), 0) << q.err.str();
  std::ifstream csv(dir_ / "acts" / "actions.csv");
  std::string header;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_EQ(header, "trial,episode,step,action,ROW,COL");
  int rows = 0;
  std::set<std::string> trials;
  for (std::string l; std::getline(csv, l); ++rows) {
    EXPECT_NE(l.find(",NORTH,"), std::string::npos) << l;
    trials.insert(l.substr(0, l.find(',')));
  }
  EXPECT_GT(rows, 5) << "uniform actions over 4 x 30 steps";
  EXPECT_EQ(trials.size(), 2u);
  EXPECT_NE(read(dir_ / "acts" / "config.resolved.yaml").find("record_actions: [NORTH]"), std::string::npos);
}

// An explorer that learns strategy weights (LEO, book Alg. 6.3): every
// episode's weights go to the trial file and <run>/strategies.csv, after the
// explorer's episode_end. With one strategy Eq. 24's similarity share is 1,
// so w <- w + eta (J-hat - w) from w = 1, and on Two Rooms (-1 per step, 0
// entering the goal, rmin -1, rmax 0) Eq. 26's J-hat is gamma^(steps - 1)
// for an episode that reached the goal and gamma^steps for one cut short.
TEST_F(ExperimentOutputs, LearntStrategyWeightsGoToStrategiesCsvAndFollowEq24) {
  Quiet q;
  auto text = [&](const std::string& explorer, const std::string& out) {
    return "name: leo_weights\nenv: {name: two_rooms, params: {stochastic: false}}\n"
           "agent: {model: {name: tabular_model, params: {nbins: [0]}}, planner: {name: uct_planner, params: "
           "{max_depth: 10}}, explorer: " + explorer + "}\n"
           "architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}\n"
           "experiment: {trials: 2, episodes: 4, max_steps: 40, output: " + (dir_ / out).string() + "}\n";
  };
  const std::string leo = "{name: leo, params: {strategies: [greedy], feature_strategies: false, eta: 0.25}}";
  ASSERT_EQ(run_experiment(parse_sweep(text(leo, "leo"), "l.yaml"), q.options(2)).exit_code(), 0) << q.err.str();
  std::vector<TrialResult> trials;
  for (uint32_t t = 0; t < 2; ++t)
    trials.push_back(parse_trial_file(read(dir_ / "leo" / "trials" / trial_file_name(t)), "trial").result);
  const double gamma = 0.99, eta = 0.25;
  std::ostringstream expected;
  expected << "trial,episode,strategy,weight\n";
  for (const auto& t : trials) {
    ASSERT_EQ(t.strategy_names, std::vector<std::string>{"greedy"});
    ASSERT_EQ(t.episodes.size(), 4u);
    double w = 1.0;
    for (const auto& e : t.episodes) {
      const double j_hat = std::pow(gamma, e.terminated ? e.steps - 1.0 : e.steps);
      w += eta * (j_hat - w);
      ASSERT_EQ(e.strategy_weights.size(), 1u);
      EXPECT_NEAR(e.strategy_weights[0], w, 1e-12) << "trial " << t.trial << " episode " << e.episode;
    }
  }
  const std::string csv = read(dir_ / "leo" / "strategies.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4) << csv;
  EXPECT_EQ(csv.rfind("trial,episode,strategy,weight\n0,0,greedy,", 0), 0u) << csv;
  // An explorer without strategies writes no such file and no weights.
  ASSERT_EQ(run_experiment(parse_sweep(text("greedy", "greedy"), "g.yaml"), q.options(2)).exit_code(), 0);
  EXPECT_FALSE(fs::exists(dir_ / "greedy" / "strategies.csv"));
  EXPECT_EQ(read(dir_ / "greedy" / "trials" / trial_file_name(0)).find("\nw "), std::string::npos);
}

// A trial file's weights must match its strategies, one per strategy line.
TEST(TrialFiles, StrategyWeightsRoundTripAndAMismatchIsRefusedWithItsLine) {
  TrialResult r;
  r.trial = 3;
  r.strategy_names = {"greedy", "max:COL, scaled"};
  EpisodeRecord e;
  e.trial = 3;
  e.strategy_weights = {0.75, 1.0 / 3.0};
  r.episodes.push_back(e);
  const std::string text = trial_file_text(trial_record(r, "local"));
  const TrialResult back = parse_trial_file(text, "t.csv").result;
  EXPECT_EQ(back.strategy_names, r.strategy_names);
  ASSERT_EQ(back.episodes.size(), 1u);
  EXPECT_EQ(back.episodes[0].strategy_weights, e.strategy_weights);
  EXPECT_EQ(strategies_csv({r}), "trial,episode,strategy,weight\n3,0,greedy,0.75\n3,0,\"max:COL, scaled\","
                                 "0.33333333333333331\n");
  std::string bad = text;
  bad.replace(bad.find("\nw 0 "), 6, "\nw 0 0.5 ");
  try {
    parse_trial_file(bad, "t.csv");
    FAIL() << "three weights for two strategies accepted";
  } catch (const tx::Error& err) {
    EXPECT_NE(std::string(err.what()).find("t.csv:"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("3 weights, expected 2"), std::string::npos) << err.what();
  }
}

TEST_F(ExperimentOutputs, ResolvedConfigIsExactAndAFixedPoint) {
  const Config c = parse_config(
      "env: {name: two_rooms, params: {stochastic: false}}\n"
      "agent: {model: tabular_model, planner: value_iteration}\n"
      "architecture: {planning_time: 0.0123456789012345, planning_slice: 0.003}\n"
      "experiment: {threshold: -12.5, record_visits: true, output: 'a b'}\n"
      "plot: {window: 5, title: 'Fig: \"x\"', heatmap: {x: COL, y: ROW, episodes: 20}, book_figure: '5.5'}\n",
      "c.yaml");
  Runtime rt;
  const std::string once = resolved_config_yaml(c, &rt);
  const Config back = parse_config(once, "r.yaml");
  EXPECT_EQ(back.architecture.planning_time, 0.0123456789012345);
  EXPECT_EQ(back.experiment.threshold, -12.5);
  EXPECT_TRUE(back.experiment.record_visits);
  EXPECT_EQ(back.experiment.output, "a b");
  EXPECT_EQ(back.plot.title, "Fig: \"x\"");
  EXPECT_EQ(back.plot.heatmap_x, "COL");
  EXPECT_EQ(back.plot.heatmap_episodes, 20u);
  EXPECT_EQ(resolved_config_yaml(back, &rt), once);
}

TEST(TrialFiles, RoundTripKeepsEveryDigit) {
  TrialRecord rec;
  rec.worker = "rank 1 of 2 on \"host\"";
  rec.result.trial = 7;
  rec.result.seed = 18446744073709551557ull;
  rec.result.failed = true;
  rec.result.error = "line 1\nline, 2";
  for (uint32_t e = 0; e < 3; ++e) {
    EpisodeRecord r;
    r.trial = 7;
    r.episode = e;
    r.episode_return = 0.1 + 0.2 * e - 1e-17;
    r.steps = 10 + e;
    r.terminated = e % 2;
    r.wall_time_s = 1.0 / 3.0;
    r.latency_p99_us = 12.345678901234567;
    r.rollouts = 1000000000000ull;
    rec.result.episodes.push_back(r);
  }
  rec.visits = {{{{1, 2}, 3}}, {}, {{{-1, 0}, 1}, {{4, 5}, 2}}};
  const std::string text = trial_file_text(rec);
  const TrialRecord back = parse_trial_file(text, "t.csv");
  EXPECT_EQ(trial_file_text(back), text);
  EXPECT_EQ(back.result.seed, rec.result.seed);
  EXPECT_EQ(back.result.error, rec.result.error);
  EXPECT_EQ(back.worker, rec.worker);
  EXPECT_EQ(back.result.episodes[2].episode_return, rec.result.episodes[2].episode_return);
  EXPECT_EQ(back.result.episodes[1].latency_p99_us, rec.result.episodes[1].latency_p99_us);
  ASSERT_EQ(back.visits.size(), 3u);
  EXPECT_EQ(back.visits[2][1].state, (std::vector<int64_t>{4, 5}));
  EXPECT_EQ(back.visits[2][1].count, 2u);
}

TEST(TrialFiles, DamagedFilesAreRefused) {
  TrialRecord rec;
  rec.result.trial = 1;
  EpisodeRecord r;
  r.trial = 1;
  rec.result.episodes = {r, r};
  const std::string text = trial_file_text(rec);
  auto error = [](const std::string& t) {
    try {
      parse_trial_file(t, "t.csv");
    } catch (const tx::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(text.substr(0, text.size() - 4)).find("truncated"), std::string::npos);
  EXPECT_NE(error(text.substr(0, text.size() / 2)).find("t.csv:"), std::string::npos);
  EXPECT_NE(error("garbage\n").find("not a texplore trial file"), std::string::npos);
  std::string fewer = text;
  fewer.replace(fewer.find("episodes 2"), 10, "episodes 3");
  EXPECT_NE(error(fewer).find("declares 3 episodes but has 2"), std::string::npos);
}

using Resume = TempDir;

TEST_F(Resume, RunsOnlyTheMissingTrialsAndLosesNothing) {
  Quiet q;
  ASSERT_EQ(run_experiment(parse_sweep(sweep_text(dir_ / "full"), "s.yaml"), q.options(2)).exit_code(), 0);
  ASSERT_EQ(run_experiment(parse_sweep(sweep_text(dir_ / "part"), "s.yaml"), q.options(2)).exit_code(), 0);
  // As if interrupted: two trials never finished, and the derived files are stale.
  fs::remove(dir_ / "part" / "det" / "trials" / trial_file_name(1));
  fs::remove(dir_ / "part" / "stoch" / "trials" / trial_file_name(2));
  const std::string kept = read(dir_ / "part" / "det" / "trials" / trial_file_name(0));
  EXPECT_EQ(inspect_experiment((dir_ / "part").string()).saved, 4u);

  // A fresh run must not silently replace the unfinished experiment.
  try {
    run_experiment(parse_sweep(sweep_text(dir_ / "part"), "s.yaml"), q.options(2));
    FAIL() << "replaced an unfinished experiment";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("texplore run --resume " + (dir_ / "part").string()), std::string::npos)
        << e.what();
  }

  Quiet r;
  const auto res = resume_experiment((dir_ / "part").string(), r.options(2));
  EXPECT_EQ(res.exit_code(), 0) << r.err.str();
  EXPECT_EQ(res.ran, 2u);
  EXPECT_EQ(res.saved, 6u);
  EXPECT_NE(r.out.str().find("2 trials of 2 runs (4 already saved)"), std::string::npos) << r.out.str();
  EXPECT_EQ(read(dir_ / "part" / "det" / "trials" / trial_file_name(0)), kept) << "a saved trial is never rewritten";
  EXPECT_EQ(experiment_fingerprint(dir_ / "part"), experiment_fingerprint(dir_ / "full"));

  // Nothing left: resuming again runs nothing and changes nothing.
  Quiet again;
  const auto none = resume_experiment((dir_ / "part").string(), again.options(2));
  EXPECT_EQ(none.ran, 0u);
  EXPECT_EQ(experiment_fingerprint(dir_ / "part"), experiment_fingerprint(dir_ / "full"));
}

using PartialRun = TempDir;

SweepPlan chosen(const std::string& text, const std::vector<std::string>& names) {
  SweepPlan p = parse_sweep(text, "s.yaml");
  select_runs(p, names);
  return p;
}

// --run: the runs of a sweep one at a time into one folder give the folder
// the whole sweep gives, trial for trial (each run's seeds are the file's).
TEST_F(PartialRun, RunsOneAtATimeEqualTheWholeSweep) {
  Quiet q;
  ASSERT_EQ(run_experiment(parse_sweep(sweep_text(dir_ / "full"), "s.yaml"), q.options(2)).exit_code(), 0);
  Quiet a;
  ASSERT_EQ(run_experiment(chosen(sweep_text(dir_ / "part"), {"det"}), a.options(2)).exit_code(), 0);
  EXPECT_FALSE(fs::exists(dir_ / "part" / "stoch")) << "an unchosen run is not started";
  EXPECT_EQ(inspect_experiment((dir_ / "part").string()).runs, 1u);
  const std::string kept = read(dir_ / "part" / "det" / "trials" / trial_file_name(0));

  Quiet b;
  const auto res = run_experiment(chosen(sweep_text(dir_ / "part"), {"stoch"}), b.options(2));
  EXPECT_EQ(res.exit_code(), 0) << b.err.str();
  EXPECT_EQ(res.ran, 3u);
  EXPECT_NE(b.err.str().find("texplore: keeping the other 1 of the 1 runs in " + (dir_ / "part").string()),
            std::string::npos)
      << b.err.str();
  EXPECT_NE(b.out.str().find("3 trials of 2 runs (3 already saved)"), std::string::npos) << b.out.str();
  EXPECT_EQ(read(dir_ / "part" / "det" / "trials" / trial_file_name(0)), kept) << "a kept run is untouched";
  EXPECT_EQ(section(read(dir_ / "part" / "index.json"), "\"runs\"", "\"spec\""),
            section(read(dir_ / "full" / "index.json"), "\"runs\"", "\"spec\""))
      << "the runs in the file's order";
  EXPECT_EQ(experiment_fingerprint(dir_ / "part"), experiment_fingerprint(dir_ / "full"));

  // Choosing a run again replaces it alone, and says so.
  Quiet c;
  ASSERT_EQ(run_experiment(chosen(sweep_text(dir_ / "part", 2), {"stoch"}), c.options(2)).exit_code(), 0);
  EXPECT_NE(c.err.str().find("replacing stoch (3 saved trials are removed)"), std::string::npos) << c.err.str();
  EXPECT_EQ(read(dir_ / "part" / "det" / "trials" / trial_file_name(0)), kept);
  EXPECT_FALSE(fs::exists(dir_ / "part" / "stoch" / "trials" / trial_file_name(2)));
  EXPECT_EQ(inspect_experiment((dir_ / "part").string()).saved, 5u);

  // The whole file again replaces the whole folder, as before.
  Quiet d;
  ASSERT_EQ(run_experiment(parse_sweep(sweep_text(dir_ / "part"), "s.yaml"), d.options(2)).exit_code(), 0);
  EXPECT_NE(d.err.str().find("replacing the finished experiment"), std::string::npos) << d.err.str();
  EXPECT_EQ(experiment_fingerprint(dir_ / "part"), experiment_fingerprint(dir_ / "full"));
}

TEST_F(PartialRun, AnUnfinishedFolderOrAnotherExperimentIsNotMerged) {
  Quiet q;
  ASSERT_EQ(run_experiment(chosen(sweep_text(dir_ / "out"), {"det"}), q.options(1)).exit_code(), 0);
  fs::remove(dir_ / "out" / "det" / "trials" / trial_file_name(1));
  try {
    run_experiment(chosen(sweep_text(dir_ / "out"), {"stoch"}), q.options(1));
    FAIL() << "merged into an unfinished experiment";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("texplore run --resume " + (dir_ / "out").string()), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "out" / "stoch"));
  // A folder holding another experiment (another name) is replaced, not merged.
  ASSERT_EQ(resume_experiment((dir_ / "out").string(), q.options(1)).exit_code(), 0);
  std::string other = sweep_text(dir_ / "out");
  other.replace(other.find("name: small"), 11, "name: other");
  Quiet r;
  ASSERT_EQ(run_experiment(chosen(other, {"stoch"}), r.options(1)).exit_code(), 0);
  EXPECT_NE(r.err.str().find("replacing the finished experiment"), std::string::npos) << r.err.str();
  EXPECT_EQ(inspect_experiment((dir_ / "out").string()).runs, 1u);
}

TEST_F(PartialRun, CommandLine) {
  const std::string f = file("s.yaml", sweep_text(dir_ / "out", 1, 2));
  CliRun r = cli("run " + f + " --run stoch --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "stoch" / "trials" / trial_file_name(0)));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "det"));
  r = cli("sweep --list " + f + " --run det --run stoch");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 runs"), std::string::npos) << r.output;
  r = cli("check " + f + " --run det");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("run stoch"), std::string::npos) << r.output;
  r = cli("run " + f + " --run nope --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find(f + ": --run 'nope': no run or variant of that name (the runs: det, stoch)"),
            std::string::npos)
      << r.output;
  r = cli("run --resume " + (dir_ / "out").string() + " --run det");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--run cannot be given with --resume"), std::string::npos) << r.output;
}

TEST_F(Resume, ADamagedTrialFileIsRunAgain) {
  Quiet q;
  ASSERT_EQ(run_experiment(parse_sweep(sweep_text(dir_ / "out"), "s.yaml"), q.options(2)).exit_code(), 0);
  const std::string before = experiment_fingerprint(dir_ / "out");
  const fs::path f = dir_ / "out" / "stoch" / "trials" / trial_file_name(0);
  const std::string text = read(f);
  write(f, text.substr(0, text.size() / 2));
  Quiet r;
  const auto res = resume_experiment((dir_ / "out").string(), r.options(1));
  EXPECT_EQ(res.ran, 1u);
  EXPECT_NE(r.err.str().find("(the trial will run again)"), std::string::npos) << r.err.str();
  EXPECT_NO_THROW(parse_trial_file(read(f), f.string()));
  EXPECT_EQ(experiment_fingerprint(dir_ / "out"), before);
}

TEST_F(Resume, AFolderWithoutIndexIsRefused) {
  Quiet q;
  try {
    resume_experiment(dir_.string(), q.options(1));
    FAIL();
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no index.json here"), std::string::npos) << e.what();
  }
}

TEST(Progress, LiveStatusLineShowsRunsTrialsEpisodesEtaAndReturn) {
  std::ostringstream out, err;
  Progress p(Progress::Mode::live, out, err);
  p.begin({{"a", 2, 4, 0}, {"b", 1, 4, 0}});
  p.trial_started(0, 0);
  EpisodeRecord r;
  r.trial = 0;
  r.episode_return = -12;
  p.episode(0, r);
  r.episode = 1;
  r.episode_return = -8;
  p.episode(0, r);
  const std::string s = p.status_line();
  EXPECT_NE(s.find("runs 0/2 | trials 0/3 (1 running) | episodes 2/12 | ETA "), std::string::npos) << s;
  EXPECT_NE(s.find("a: latest mean return -8 (1 trial)"), std::string::npos) << s;
  TrialResult t;
  t.trial = 0;
  t.episodes.assign(4, r);
  p.trial_finished(0, t, false);
  EXPECT_NE(out.str().find("\r\033[K"), std::string::npos) << "redraws in place";
  EXPECT_NE(out.str().find("[a] trial 1/2 done: 4 episodes"), std::string::npos) << out.str();
  t.failed = true;
  t.error = "boom";
  p.trial_finished(0, t, false);
  EXPECT_NE(p.status_line().find("runs 1/2 | trials 2/3 (1 failed)"), std::string::npos) << p.status_line();
  EXPECT_NE(err.str().find("[a] trial 1 failed after 4 episodes: boom"), std::string::npos) << err.str();
  p.end();
}

TEST(Progress, PlainIsOneLinePerEpisodeQuietOnePerTrial) {
  for (auto mode : {Progress::Mode::plain, Progress::Mode::quiet}) {
    std::ostringstream out, err;
    Progress p(mode, out, err);
    p.begin({{"a", 1, 2, 0}});
    EpisodeRecord r;
    p.episode(0, r);
    p.episode(0, r);
    TrialResult t;
    t.episodes.assign(2, r);
    p.trial_finished(0, t, false);
    p.end();
    const std::string s = out.str();
    EXPECT_EQ(s.find('\r'), std::string::npos);
    const size_t lines = static_cast<size_t>(std::count(s.begin(), s.end(), '\n'));
    EXPECT_EQ(lines, mode == Progress::Mode::plain ? 3u : 1u) << s;
    EXPECT_NE(s.find("trial 1/1 done: 2 episodes"), std::string::npos) << s;
  }
}

TEST(Progress, HeartbeatSaysWhichTrialsRunAndInWhichEpisode) {
  std::ostringstream out, err;
  Progress p(Progress::Mode::quiet, out, err);
  p.begin({{"a", 3, 10, 0}});
  p.trial_started(0, 0);
  p.trial_started(0, 2);
  EpisodeRecord r;
  r.trial = 2;
  r.episode = 4;
  p.episode(0, r);
  const std::string line = p.heartbeat_line();
  EXPECT_EQ(line.rfind("texplore: running for ", 0), 0u) << line;
  EXPECT_NE(line.find(": trials 0/3 done, 2 running (trial 1 in episode 1/10 for "), std::string::npos) << line;
  EXPECT_NE(line.find(", trial 3 in episode 6/10 for "), std::string::npos) << line;
  EXPECT_NE(line.find(") | episodes 1/30"), std::string::npos) << line;
  EXPECT_EQ(out.str(), "") << "not due yet (30 s by default)";
  p.set_heartbeat(1e-9);
  p.heartbeat();
  EXPECT_NE(out.str().find(": trials 0/3 done, 2 running"), std::string::npos) << out.str();

  std::ostringstream live_out, live_err;
  Progress live(Progress::Mode::live, live_out, live_err);
  live.begin({{"a", 1, 1, 0}});
  live.set_heartbeat(1e-9);
  const std::string drawn = live_out.str();
  live.heartbeat();
  EXPECT_EQ(live_out.str(), drawn) << "the live line already shows the state";
}

// A failed trial's episodes stop part way: averaged in, they bias every
// mean from the episode it failed at on.
TEST(Summary, FailedAndInterruptedTrialsAreCountedButNotAveraged) {
  const Config c = parse_config("env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n", "c.yaml");
  auto trial = [](uint32_t id, const std::vector<double>& returns) {
    TrialResult t;
    t.trial = id;
    for (size_t e = 0; e < returns.size(); ++e) {
      EpisodeRecord r;
      r.trial = id;
      r.episode = static_cast<uint32_t>(e);
      r.episode_return = returns[e];
      t.episodes.push_back(r);
    }
    return t;
  };
  TrialResult ok = trial(0, {-1, -3}), failed = trial(1, {-100}), cut = trial(2, {-50});
  failed.failed = true;
  failed.error = "boom";
  cut.interrupted = true;
  const std::string json = summary_json(c, {ok, failed, cut});
  EXPECT_NE(json.find("\"trials\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"failed_trials\": [{\"trial\": 1, \"error\": \"boom\"}]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"averaged_trials\": 1, \"excluded_trials\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"episode\": 0, \"mean\": -1, \"ci95\": 0, \"n\": 1,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"cumulative_return_mean\": -4,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"first10_mean\": -2,"), std::string::npos) << json;
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(12.4), "12s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
}

}  // namespace
