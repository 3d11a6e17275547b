// texplore plot and reproduce: images (PNG, SVG) and the HTML report exist
// and are real, heat maps come from recorded visits, and every book figure's
// file is valid.
#include <gtest/gtest.h>

#include <iterator>
#include <sstream>

#include "helpers.hpp"
#include "texplore/core/results.hpp"

namespace {

using namespace txtest;

// The episodes.csv header written before the cost columns (cpu_time_s,
// peak_rss_mb, model_lag_max_ms) existed: such folders still read.
const std::string kHeaderBeforeCostColumns =
    "trial,episode,return,steps,terminated,wall_time_s,act_latency_median_us,act_latency_p99_us,"
    "act_latency_max_us,rollouts,model_updates,deadline_misses\n";

std::string small_sweep(const fs::path& out) {
  return "name: plotme\n"
         "env: two_rooms\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 2}}\n"
         "  planner: value_iteration\n"
         "experiment: {trials: 3, episodes: 8, output: " + out.string() + ", threshold: -50}\n"
         "plot: {window: 3, title: Two rooms test, book_figure: '6.18', book_result: 'TEXPLORE-EE best'}\n"
         "sweep:\n  grid: {agent.model.params.known_count: [1, 2]}\n";
}

bool is_png(const fs::path& p) {
  const std::string s = read(p);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

void skip_without_gnuplot() {
  if (!have_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
}

using Plot = TempDir;

TEST_F(Plot, LearningAndCumulativeCurvesAsPngSvgAndAnHtmlReport) {
  skip_without_gnuplot();
  ASSERT_EQ(cli("sweep --quiet " + file("s.yaml", small_sweep(dir_ / "out"))).status, 0);
  const CliRun r = cli("plot " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path p = dir_ / "out" / "plots";
  for (const char* base : {"learning_curve", "cumulative"}) {
    EXPECT_TRUE(is_png(p / (std::string(base) + ".png"))) << base;
    EXPECT_GT(fs::file_size(p / (std::string(base) + ".png")), 10000u) << base;
    const std::string svg = read(p / (std::string(base) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("known_count=2 (3 trials)"), std::string::npos) << "legend names the runs";
    EXPECT_GT(svg.size(), 5000u);
  }
  const std::string data = read(p / "data" / "run-01.dat");
  EXPECT_NE(data.find("3-episode sliding window"), std::string::npos);
  EXPECT_EQ(std::count(data.begin(), data.end(), '\n'), 2 + 8);
  const std::string html = read(dir_ / "out" / "report.html");
  EXPECT_NE(html.find("<img src=\"plots/learning_curve.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"plots/cumulative.svg\""), std::string::npos);
  EXPECT_NE(html.find("Two rooms test"), std::string::npos);
  EXPECT_NE(html.find("Book figure 6.18:</b> TEXPLORE-EE best"), std::string::npos);
  EXPECT_NE(html.find("agent.model.params.known_count = 2"), std::string::npos);
  EXPECT_NE(html.find("max_sweeps:"), std::string::npos) << "the resolved config is shown";
  EXPECT_NE(r.output.find("report: " + (dir_ / "out").string() + "/report.html"), std::string::npos);
}

TEST_F(Plot, HeatMapsFromRecordedVisits) {
  skip_without_gnuplot();
  ASSERT_EQ(cli("run --quiet --trials 2 --episodes 4 --output " + (dir_ / "out").string() + " " +
                     file("e.yaml", "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                                    "plot: {heatmap: {episodes: 2}}\n"))
                .status,
            0);
  // Visits as the runner records them with experiment.record_visits.
  for (int t = 0; t < 2; ++t) {
    const fs::path f = dir_ / "out" / "trials" / texplore::trial_file_name(t);
    auto rec = texplore::parse_trial_file(read(f), f.string());
    rec.visits.assign(rec.result.episodes.size(), {});
    for (size_t e = 0; e < rec.visits.size(); ++e)
      for (int64_t col = 0; col <= 10; ++col) rec.visits[e].push_back({{static_cast<int64_t>(e % 5), col}, 1 + e});
    write(f, texplore::trial_file_text(rec));
  }
  const CliRun r = cli("plot " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 heat map images"), std::string::npos) << r.output;
  for (const char* phase : {"first", "last"}) {
    const fs::path png = dir_ / "out" / "plots" / (std::string("heatmap-00-") + phase + ".png");
    EXPECT_TRUE(is_png(png)) << png;
    EXPECT_GT(fs::file_size(png), 3000u);
    EXPECT_NE(read(dir_ / "out" / "plots" / (std::string("heatmap-00-") + phase + ".svg")).find("COL x ROW"),
              std::string::npos);
  }
  // Last 2 episodes (2, 3) of each trial: row 2 and row 3, 3 and 4 visits per cell.
  const std::string last = read(dir_ / "out" / "plots" / "data" / "heatmap-00-last.dat");
  EXPECT_NE(last.find("\n0 2 3\n"), std::string::npos) << last;
  EXPECT_NE(last.find("\n0 3 4\n"), std::string::npos) << last;
  EXPECT_NE(last.find("\n0 0 0\n"), std::string::npos) << last;
  EXPECT_NE(read(dir_ / "out" / "report.html").find("plots/heatmap-00-first.svg"), std::string::npos);
}

TEST_F(Plot, ModelAccuracyCurveFromTheMeasurements) {
  skip_without_gnuplot();
  ASSERT_EQ(cli("run --quiet --trials 2 --episodes 2 --output " + (dir_ / "out").string() + " " +
                     file("e.yaml", "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"))
                .status,
            0);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "plots" / "data" / "accuracy-00.dat"));
  // Measurements as the runner records them with experiment.model_accuracy:
  // trial 0 at steps 10, 20 (distances 0.5, 0.3); trial 1 at 10 only (0.7).
  for (int t = 0; t < 2; ++t) {
    const fs::path f = dir_ / "out" / "trials" / texplore::trial_file_name(t);
    auto rec = texplore::parse_trial_file(read(f), f.string());
    rec.result.episodes[0].model_accuracy = {{10, t == 0 ? 0.5 : 0.7}};
    if (t == 0) rec.result.episodes[1].model_accuracy = {{20, 0.3}};
    write(f, texplore::trial_file_text(rec));
  }
  const CliRun r = cli("plot " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string data = read(dir_ / "out" / "plots" / "data" / "accuracy-00.dat");
  // Step 10: mean of 0.5 and 0.7 over 2 trials; step 20: one trial, no interval.
  EXPECT_NE(data.find("\n10 0.6 "), std::string::npos) << data;
  EXPECT_NE(data.find(" 2\n20 0.3 0.3 0.3 1\n"), std::string::npos) << data;
  EXPECT_NE(r.output.find("model_accuracy.*"), std::string::npos) << r.output;
  EXPECT_TRUE(is_png(dir_ / "out" / "plots" / "model_accuracy.png"));
  EXPECT_NE(read(dir_ / "out" / "plots" / "model_accuracy.svg").find("model accuracy"), std::string::npos);
  EXPECT_NE(read(dir_ / "out" / "report.html").find("plots/model_accuracy.svg"), std::string::npos);
}

// LEO's weights (book Fig. 6.13): the mean over the trials of each
// strategy's weight after each episode, one line per strategy.
TEST_F(Plot, StrategyWeightsOfAnExplorerThatLearnsThem) {
  skip_without_gnuplot();
  ASSERT_EQ(cli("run --quiet --trials 2 --episodes 2 --output " + (dir_ / "out").string() + " " +
                     file("e.yaml", "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"))
                .status,
            0);
  EXPECT_EQ(cli("plot " + (dir_ / "out").string()).output.find("strategy_weights"), std::string::npos)
      << "no strategies, no figure";
  for (int t = 0; t < 2; ++t) {
    const fs::path f = dir_ / "out" / "trials" / texplore::trial_file_name(t);
    auto rec = texplore::parse_trial_file(read(f), f.string());
    rec.result.strategy_names = {"greedy", "max:COL"};
    rec.result.episodes[0].strategy_weights = {t == 0 ? 0.9 : 0.7, 1.0};
    rec.result.episodes[1].strategy_weights = {0.5, t == 0 ? 0.25 : 0.75};
    write(f, texplore::trial_file_text(rec));
  }
  const CliRun r = cli("plot " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string data = read(dir_ / "out" / "plots" / "data" / "strategies-00.dat");
  EXPECT_NE(data.find("# episode \"greedy\" \"max:COL\"\n1 0.8 1\n2 0.5 0.5\n"), std::string::npos) << data;
  EXPECT_NE(r.output.find("strategy_weights-NN.* (2 images)"), std::string::npos) << r.output;
  EXPECT_TRUE(is_png(dir_ / "out" / "plots" / "strategy_weights-00.png"));
  EXPECT_NE(read(dir_ / "out" / "plots" / "strategy_weights-00.svg").find("max:COL"), std::string::npos);
  EXPECT_NE(read(dir_ / "out" / "report.html").find("plots/strategy_weights-00.svg"), std::string::npos);
}

TEST_F(Plot, RewardAgainstWallTimeForTimedRunsOnly) {
  skip_without_gnuplot();
  const std::string agent = "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n";
  ASSERT_EQ(cli("run --quiet --trials 2 --episodes 3 --output " + (dir_ / "det").string() + " " +
                     file("d.yaml", agent))
                .status,
            0);
  CliRun r = cli("plot " + (dir_ / "det").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("reward_vs_time"), std::string::npos) << "a deterministic run's clock is not the agent's";
  EXPECT_FALSE(fs::exists(dir_ / "det" / "plots" / "reward_vs_time.png"));

  ASSERT_EQ(cli("run --quiet --trials 2 --episodes 3 --output " + (dir_ / "timed").string() + " " +
                     file("t.yaml", agent + "architecture: {type: sequential, deterministic: false, planning_time: "
                                            "0.001}\n"))
                .status,
            0);
  // Episode wall times as the runner records them: trial 0 takes 1, 2, 3 s,
  // trial 1 takes 3, 2, 1 s; by each episode's end they have taken 1 and 3,
  // 3 and 5, 6 and 6 s, so the means are 2, 4, 6 s.
  for (int t = 0; t < 2; ++t) {
    const fs::path f = dir_ / "timed" / "trials" / texplore::trial_file_name(t);
    auto rec = texplore::parse_trial_file(read(f), f.string());
    ASSERT_EQ(rec.result.episodes.size(), 3u);
    for (size_t e = 0; e < 3; ++e) rec.result.episodes[e].wall_time_s = t == 0 ? 1.0 + e : 3.0 - e;
    write(f, texplore::trial_file_text(rec));
  }
  r = cli("plot " + (dir_ / "timed").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("reward_vs_time.*"), std::string::npos) << r.output;
  const std::string data = read(dir_ / "timed" / "plots" / "data" / "run-00.dat");
  std::istringstream lines(data);
  std::string line;
  std::vector<double> elapsed;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cols(line);
    std::vector<double> v{std::istream_iterator<double>(cols), std::istream_iterator<double>()};
    ASSERT_EQ(v.size(), 9u) << line;
    elapsed.push_back(v[8]);
  }
  EXPECT_EQ(elapsed, (std::vector<double>{2, 4, 6})) << data;
  EXPECT_TRUE(is_png(dir_ / "timed" / "plots" / "reward_vs_time.png"));
  const std::string svg = read(dir_ / "timed" / "plots" / "reward_vs_time.svg");
  EXPECT_NE(svg.find("against wall time"), std::string::npos);
  EXPECT_NE(read(dir_ / "timed" / "plots" / "plots.gp").find("set logscale x"), std::string::npos);
  EXPECT_NE(read(dir_ / "timed" / "report.html").find("plots/reward_vs_time.svg"), std::string::npos);
}

TEST_F(Plot, FolderWrittenBeforeTrialFilesStillPlots) {
  skip_without_gnuplot();
  write(dir_ / "old" / "episodes.csv",
        kHeaderBeforeCostColumns + "0,0,-10,10,1,0.1,1,2,3,100,10,0\n0,1,-5,5,1,0.1,1,2,3,100,10,0\n"
                                          "1,0,-12,12,1,0.1,1,2,3,100,10,0\n1,1,-4,4,1,0.1,1,2,3,100,10,0\n");
  const CliRun r = cli("plot " + (dir_ / "old").string() + " --format png");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(is_png(dir_ / "old" / "plots" / "learning_curve.png"));
  EXPECT_FALSE(fs::exists(dir_ / "old" / "plots" / "learning_curve.svg"));
  EXPECT_NE(read(dir_ / "old" / "plots" / "data" / "run-00.dat").find("\n2 -4.5 "), std::string::npos);
}

TEST_F(Plot, NoResultsOrNoGnuplotAreClearErrors) {
  CliRun r = cli("plot " + (dir_ / "nope").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;
  r = cli("plot " + dir_.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no results to plot"), std::string::npos) << r.output;
  ASSERT_EQ(cli("run --quiet --trials 1 --episodes 2 --output " + (dir_ / "out").string() + " " +
                     file("e.yaml", "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"))
                .status,
            0);
  r = cli("plot " + (dir_ / "out").string() + " --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "plots" / "plots.gp")) << "data and script are kept";
}

using Book = TempDir;

TEST_F(Book, EveryFigureFileIsValidAndComposes) {
  const fs::path book = fs::path(TEXPLORE_SOURCE_DIR) / "experiments" / "book";
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(book)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const CliRun r = cli("check " + e.path().string());
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.output;
    const std::string text = read(e.path());
    EXPECT_NE(text.find("book_figure:"), std::string::npos) << e.path() << ": names its figure";
    EXPECT_NE(text.find("The book:"), std::string::npos) << e.path() << ": states the book's trial count";
  }
  EXPECT_GE(n, 4u);
}

// The files docs/results.md and docs/performance.md quote must keep composing
// as the plugins change.
TEST_F(Book, EveryEvidenceFileIsValidAndComposes) {
  size_t n = 0;
  for (const char* folder : {"texplore", "performance"}) {
    for (const auto& e : fs::directory_iterator(fs::path(TEXPLORE_SOURCE_DIR) / "experiments" / folder)) {
      if (e.path().extension() != ".yaml") continue;
      ++n;
      // Study files may plan on the study plugins (experiments/tools).
      const CliRun r = cli("check " + e.path().string() + " --plugin-path " + TEXPLORE_STUDY_PLUGIN_DIR);
      EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.output;
    }
  }
  EXPECT_GE(n, 6u);
}

TEST_F(Book, ReproduceListsFiguresAndRunsOneEndToEnd) {
  const CliRun list = cli("reproduce --list");
  ASSERT_EQ(list.status, 0) << list.output;
  EXPECT_NE(list.output.find("fig6_18_two_rooms"), std::string::npos) << list.output;
  EXPECT_EQ(cli("reproduce 9.99").status, 1);
  skip_without_gnuplot();
  const CliRun r = cli("reproduce 5.23 --quiet --trials 1 --episodes 2 --output " + (dir_ / "fig").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "fig" / "report.html"));
  EXPECT_TRUE(is_png(dir_ / "fig" / "plots" / "cumulative.png"));
}

}  // namespace
