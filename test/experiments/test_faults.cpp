// Bad input and faults through the texplore executable: a bad sweep path, an
// unwritable output folder, a full disk, a crashing plugin, Ctrl-C and a
// killed process. Each gives a clear message; finished trials stay on disk,
// intact, and a resume completes the experiment with the same results.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "helpers.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/rng.hpp"

namespace {

using namespace txtest;

const std::string kFixtures = std::string("--plugin-path ") + TEXPLORE_EXP_FIXTURE_DIR;

std::string flaky(const fs::path& out, const std::string& env_params, int trials, int episodes) {
  return "name: flaky\n"
         "env: {name: flaky_env, params: " + env_params + "}\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 1}}\n"
         "  planner: value_iteration\n"
         "experiment: {trials: " + std::to_string(trials) + ", episodes: " + std::to_string(episodes) +
         ", seed: 5, output: " + out.string() + "}\n";
}

void expect_every_trial_file_intact(const fs::path& trials) {
  for (const auto& e : fs::directory_iterator(trials)) {
    if (e.path().extension() != ".csv") continue;
    EXPECT_NO_THROW(texplore::parse_trial_file(read(e.path()), e.path().string())) << e.path();
  }
}

using Faults = TempDir;

TEST_F(Faults, BadSweepPathIsOneLineNamingTheSweepLineAndWritesNothing) {
  const std::string f = file("s.yaml",
                             "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                             "experiment: {output: " + (dir_ / "out").string() + "}\n"
                             "sweep:\n  grid:\n    agent.modle.params.trees: [1, 5, 10]\n");
  for (const char* cmd : {"sweep ", "run ", "check ", "sweep --list "}) {
    const CliRun r = cli(cmd + f);
    EXPECT_EQ(r.status, 1) << cmd << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find(f + ":6:5: sweep path 'agent.modle.params.trees' does not exist"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
}

TEST_F(Faults, UnwritableOutputFolderIsOneLineBeforeAnythingRuns) {
  write(dir_ / "plain-file", "not a folder");
  const std::string f = file("e.yaml", flaky(dir_ / "plain-file" / "out", "{}", 2, 2));
  const CliRun r = cli("run " + f + " " + kFixtures);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("texplore: error: " + (dir_ / "plain-file" / "out").string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Not a directory"), std::string::npos) << r.output;
}

TEST_F(Faults, FullDiskFailsTheWriteClearlyKeepsFilesIntactAndResumes) {
  // A 4 KiB file-size limit stands in for a full disk: the config and index
  // fit, a trial file of 60 episodes does not (EFBIG instead of ENOSPC).
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 2, 60));
  const CliRun r = shell("bash -c 'ulimit -f 4; exec \"$0\" \"$@\"' \"$T\" run " + f + " " + kFixtures +
                         " --quiet --jobs 1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("texplore: error: " + (dir_ / "out" / "trials" / "trial-0000.csv").string() +
                          ": write failed: File too large"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("continue with 'texplore run --resume " + (dir_ / "out").string() + "'"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 0u) << "no half-written trial";
  for (const auto& e : fs::directory_iterator(dir_ / "out" / "trials"))
    EXPECT_NE(e.path().extension(), ".tmp") << "temporary files are removed";
  EXPECT_TRUE(fs::exists(dir_ / "out" / "config.resolved.yaml"));

  const CliRun again = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 2u);
  const CliRun clean = cli("run " + file("c.yaml", flaky(dir_ / "clean", "{}", 2, 60)) + " " + kFixtures +
                                " --quiet");
  EXPECT_EQ(clean.status, 0) << clean.output;
  EXPECT_EQ(experiment_fingerprint(dir_ / "out"), experiment_fingerprint(dir_ / "clean"));
}

TEST_F(Faults, ACrashingTrialIsRecordedAsFailedAndTheOthersFinish) {
  const int trials = 8;
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{crash_mod: 2, crash_after: 2}", trials, 3));
  // Which trials crash: those whose env seed (stream 1 of the trial seed) is even.
  const texplore::Config cfg = texplore::load_config(f);
  std::vector<int> crashing;
  for (int t = 0; t < trials; ++t)
    if (tx::derive_seed(texplore::trial_seed(cfg, static_cast<uint32_t>(t)), 1) % 2 == 0) crashing.push_back(t);
  ASSERT_FALSE(crashing.empty());
  ASSERT_LT(crashing.size(), static_cast<size_t>(trials)) << "pick another seed: every trial crashes";

  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet --jobs 2");
  EXPECT_EQ(r.status, 3) << r.output;
  for (int t : crashing)
    EXPECT_NE(r.output.find("trial " + std::to_string(t + 1) + " failed after 0 episodes: "), std::string::npos)
        << r.output;
  EXPECT_NE(r.output.find("flaky_env: simulated plugin crash"), std::string::npos) << r.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), static_cast<size_t>(trials)) << "every trial is on disk";
  for (int t = 0; t < trials; ++t) {
    const auto rec = texplore::parse_trial_file(read(dir_ / "out" / "trials" / texplore::trial_file_name(t)), "t");
    const bool should_fail = std::find(crashing.begin(), crashing.end(), t) != crashing.end();
    EXPECT_EQ(rec.result.failed, should_fail) << t;
    EXPECT_EQ(rec.result.episodes.size(), should_fail ? 0u : 3u) << t;
  }
  const std::string summary = read(dir_ / "out" / "summary.json");
  EXPECT_NE(summary.find("{\"trial\": " + std::to_string(crashing[0]) + ", \"error\": "), std::string::npos)
      << summary;

  // Failed trials are tried again on resume (a fixed plugin would pass).
  const CliRun again = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(again.status, 3) << again.output;
  EXPECT_NE(again.output.find(std::to_string(crashing.size()) + " trial"), std::string::npos) << again.output;
}

TEST_F(Faults, CtrlCStopsCleanlySavesFinishedTrialsAndSaysHowToResume) {
  const std::string slow = "{step_delay_us: 3000}";
  const std::string f = file("e.yaml", flaky(dir_ / "out", slow, 6, 6));
  const pid_t pid = spawn({"run", f, "--plugin-path", TEXPLORE_EXP_FIXTURE_DIR, "--jobs", "1", "--quiet"},
                          dir_ / "log");
  ASSERT_TRUE(wait_for_trials(dir_ / "out" / "trials", 1)) << read(dir_ / "log");
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130) << read(dir_ / "log");
  const std::string log = read(dir_ / "log");
  EXPECT_NE(log.find("texplore: interrupted: "), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: texplore run --resume " + (dir_ / "out").string()), std::string::npos) << log;
  const size_t saved = trial_files(dir_ / "out" / "trials");
  EXPECT_GE(saved, 1u);
  EXPECT_LT(saved, 6u) << "stopped early";
  expect_every_trial_file_intact(dir_ / "out" / "trials");
  std::ifstream csv(dir_ / "out" / "episodes.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 1 + static_cast<int>(saved) * 6) << "episodes.csv holds exactly the saved trials";

  const CliRun again = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(again.status, 0) << again.output;
  const CliRun clean = cli("run " + file("c.yaml", flaky(dir_ / "clean", slow, 6, 6)) + " " + kFixtures +
                                " --quiet --jobs 2");
  EXPECT_EQ(clean.status, 0) << clean.output;
  EXPECT_EQ(experiment_fingerprint(dir_ / "out"), experiment_fingerprint(dir_ / "clean"));
}

TEST_F(Faults, AKilledProcessLeavesNoDamagedFileAndResumeCompletesIt) {
  const std::string slow = "{step_delay_us: 3000}";
  const std::string f = file("e.yaml", flaky(dir_ / "out", slow, 6, 6));
  const pid_t pid = spawn({"run", f, "--plugin-path", TEXPLORE_EXP_FIXTURE_DIR, "--jobs", "2", "--quiet"},
                          dir_ / "log");
  ASSERT_TRUE(wait_for_trials(dir_ / "out" / "trials", 2)) << read(dir_ / "log");
  kill(pid, SIGKILL);
  int sig = 0;
  wait_exit(pid, &sig);
  EXPECT_EQ(sig, SIGKILL);
  expect_every_trial_file_intact(dir_ / "out" / "trials");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "index.json"));

  const CliRun again = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 6u);
  const CliRun clean = cli("run " + file("c.yaml", flaky(dir_ / "clean", slow, 6, 6)) + " " + kFixtures +
                                " --quiet");
  EXPECT_EQ(clean.status, 0) << clean.output;
  EXPECT_EQ(experiment_fingerprint(dir_ / "out"), experiment_fingerprint(dir_ / "clean"));
}

TEST_F(Faults, UsageErrorsOfTheNewCommands) {
  EXPECT_EQ(cli("run --resume").status, 2);
  EXPECT_EQ(cli("run --resume x y.yaml").status, 2);
  EXPECT_EQ(cli("run --resume x --trials 3").status, 2);
  EXPECT_EQ(cli("run x.yaml --jobs 0").status, 2);
  EXPECT_EQ(cli("sweep").status, 2);
  EXPECT_EQ(cli("plot").status, 2);
  EXPECT_EQ(cli("plot x --window 0").status, 2);
  EXPECT_EQ(cli("reproduce").status, 2);
  for (const char* c : {"sweep --help", "plot --help", "reproduce --help", "run --help"}) {
    const CliRun r = cli(c);
    EXPECT_EQ(r.status, 0) << c;
    EXPECT_NE(r.output.find("usage: texplore"), std::string::npos) << c;
  }
}

}  // namespace
