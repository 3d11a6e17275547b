// Nothing is lost or silently accepted, through the texplore executable: a
// folder that is not texplore's, or holds a damaged experiment, is never
// deleted or overwritten; one process owns an output folder; a trial that
// Ctrl-C cut short is not saved as finished; the quiet display shows a
// heartbeat; non-finite numbers from an env and malformed predictions from
// a learner fail their trial naming the plugin.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <sstream>

#include "helpers.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/rng.hpp"

namespace {

using namespace txtest;

const std::string kFixtures = std::string("--plugin-path ") + TEXPLORE_EXP_FIXTURE_DIR;

std::string flaky(const fs::path& out, const std::string& env_params, int trials, int episodes,
                  const std::string& extra = "") {
  return "name: flaky\n"
         "env: {name: flaky_env, params: " + env_params + "}\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 1}}\n"
         "  planner: value_iteration\n"
         "experiment: {trials: " + std::to_string(trials) + ", episodes: " + std::to_string(episodes) +
         ", seed: 5, output: " + out.string() + "}\n" + extra;
}

// Every file under `dir` with its content, to show that nothing changed
// (but the note in texplore's own lock file, which names its last owner).
std::string snapshot(const fs::path& dir) {
  std::string s;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename() != ".texplore.lock") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) s += f.string() + (fs::is_directory(f) ? "/\n" : "\n" + read(f) + "\n");
  return s;
}

// The pid and host line a lock holder writes (as texplore does).
struct HeldLock {
  int fd = -1;
  explicit HeldLock(const fs::path& dir) {
    fd = open((dir / ".texplore.lock").c_str(), O_RDWR | O_CREAT, 0644);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
    const std::string note = "pid " + std::to_string(getpid()) + " on test-host\n";
    EXPECT_EQ(ftruncate(fd, 0), 0);
    EXPECT_EQ(pwrite(fd, note.data(), note.size(), 0), static_cast<ssize_t>(note.size()));
  }
  ~HeldLock() { close(fd); }
};

// Whether another process holds the lock of `dir` now.
bool locked_by_another(const fs::path& dir) {
  const int fd = open((dir / ".texplore.lock").c_str(), O_RDWR);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);
  return held;
}

// ---- 1. data loss ------------------------------------------------------------

using DataLoss = TempDir;

TEST_F(DataLoss, AFreshRunRefusesADamagedIndexAndKeepsEveryFile) {
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 2, 2));
  ASSERT_EQ(cli("run " + f + " " + kFixtures + " --quiet").status, 0);
  const std::string index = read(dir_ / "out" / "index.json");
  write(dir_ / "out" / "index.json", index.substr(0, index.size() / 2));
  const std::string before = snapshot(dir_ / "out");

  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find((dir_ / "out" / "index.json").string() + ": damaged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was changed"), std::string::npos) << r.output;
  EXPECT_EQ(snapshot(dir_ / "out"), before) << "trials/ and every other file are kept";
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 2u);
}

TEST_F(DataLoss, AFreshRunRefusesAnExperimentThatLostARunsConfiguration) {
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 2, 2));
  ASSERT_EQ(cli("run " + f + " " + kFixtures + " --quiet").status, 0);
  fs::remove(dir_ / "out" / "config.resolved.yaml");
  const std::string before = snapshot(dir_ / "out");

  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find((dir_ / "out").string() + ": holds a damaged experiment"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("config.resolved.yaml"), std::string::npos) << r.output;
  EXPECT_EQ(snapshot(dir_ / "out"), before);
}

TEST_F(DataLoss, AFreshRunRefusesAFolderThatIsNotTexploresAndPutsNothingIntoIt) {
  write(dir_ / "mine" / "notes.txt", "my notes");
  write(dir_ / "mine" / "trials" / "keep.csv", "1,2,3");
  const std::string before = snapshot(dir_ / "mine");
  const CliRun r = cli("run " + file("e.yaml", flaky(dir_ / "mine", "{}", 1, 1)) + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find((dir_ / "mine").string() + ": not a texplore results folder"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'notes.txt'"), std::string::npos) << r.output;
  EXPECT_EQ(snapshot(dir_ / "mine"), before) << "not even a lock file";
}

TEST_F(DataLoss, AForeignIndexIsNeitherResumedNorReplaced) {
  const std::string foreign = "{\"name\": \"mine\", \"runs\": []}\n";
  write(dir_ / "mine" / "index.json", foreign);
  for (const std::string& cmd : std::vector<std::string>{"run --resume " + (dir_ / "mine").string(),
                                "run " + file("e.yaml", flaky(dir_ / "mine", "{}", 1, 1))}) {
    const CliRun r = cli(cmd + " " + kFixtures + " --quiet");
    EXPECT_EQ(r.status, 1) << cmd << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find((dir_ / "mine" / "index.json").string() + ": not a texplore index"), std::string::npos)
        << r.output;
    EXPECT_EQ(read(dir_ / "mine" / "index.json"), foreign);
    EXPECT_FALSE(fs::exists(dir_ / "mine" / ".texplore.lock"));
  }
}

TEST_F(DataLoss, AFinishedExperimentIsStillReplaced) {
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 2, 2));
  ASSERT_EQ(cli("run " + f + " " + kFixtures + " --quiet").status, 0);
  const CliRun again = cli("run " + f + " " + kFixtures + " --quiet --trials 1");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 1u);
  // ... but not silently: one line says what is removed.
  EXPECT_NE(again.output.find("texplore: replacing the finished experiment in " + (dir_ / "out").string() +
                              " (2 saved trials of 1 run are removed"),
            std::string::npos)
      << again.output;
}

TEST_F(DataLoss, AnEmptyOutputFolderIsAUsageOrConfigurationError) {
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 1, 1));
  for (const std::string& cmd : std::vector<std::string>{"run " + f + " --output ''", "sweep " + f + " --output ''", "run --resume ''"}) {
    const CliRun r = cli(cmd + " " + kFixtures + " --quiet");
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find("expects a folder, got ''"), std::string::npos) << r.output;
  }
  const std::string g = file("g.yaml",
                             "env: flaky_env\nagent: {model: tabular_model, planner: value_iteration}\n"
                             "experiment:\n  output: ''\n");
  for (const char* cmd : {"check ", "run "}) {
    const CliRun r = cli(cmd + g + " " + kFixtures);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find(g + ":4:11: experiment.output: expected a folder"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// ---- 2. one process per folder -------------------------------------------------

using FolderOwner = TempDir;

TEST_F(FolderOwner, AHeldLockRefusesRunAndResumeNamingTheOwnersPid) {
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{}", 2, 2));
  ASSERT_EQ(cli("run " + f + " " + kFixtures + " --quiet --trials 1").status, 0);
  {
    HeldLock held(dir_ / "out");
    const std::string before = snapshot(dir_ / "out");
    for (const std::string& cmd : std::vector<std::string>{"run --resume " + (dir_ / "out").string(), "run " + f, "sweep " + f}) {
      const CliRun r = cli(cmd + " " + kFixtures + " --quiet");
      EXPECT_EQ(r.status, 1) << cmd << ": " << r.output;
      EXPECT_TRUE(one_line(r.output)) << r.output;
      EXPECT_NE(r.output.find((dir_ / "out").string() + ": in use by another texplore process (pid " +
                              std::to_string(getpid()) + " on test-host"),
                std::string::npos)
          << r.output;
      EXPECT_EQ(snapshot(dir_ / "out"), before) << cmd;
    }
  }
  // The holder is gone: the note it left does not block.
  const CliRun r = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
}

// Waits (up to two minutes: never a timing assertion) until another process
// holds the lock of `dir`.
bool wait_for_owner(const fs::path& dir) {
  for (int i = 0; i < 2400; ++i) {
    if (locked_by_another(dir)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST_F(FolderOwner, ARunningProcessOwnsItsFolderUntilItDies) {
  // The run's env waits in every step while `gate` exists: it runs as long as the test needs.
  const fs::path gate = dir_ / "gate";
  write(gate, "");
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{hold_while: " + gate.string() + "}", 4, 8));
  const pid_t pid = spawn({"run", f, "--plugin-path", TEXPLORE_EXP_FIXTURE_DIR, "--jobs", "1", "--quiet"},
                          dir_ / "log");
  ASSERT_TRUE(wait_for_owner(dir_ / "out")) << read(dir_ / "log");
  const std::string owner = "(pid " + std::to_string(pid) + " on ";
  for (const std::string& cmd : std::vector<std::string>{"run --resume " + (dir_ / "out").string(), "run " + f}) {
    const CliRun r = cli(cmd + " " + kFixtures + " --quiet");
    EXPECT_EQ(r.status, 1) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("in use by another texplore process " + owner), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("--resume"), std::string::npos) << "not told to resume a folder being written";
  }
  kill(pid, SIGKILL);
  wait_exit(pid);
  EXPECT_FALSE(locked_by_another(dir_ / "out")) << "the kernel dropped the dead owner's lock";
  fs::remove(gate);
  const CliRun r = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 4u);
}

// ---- 3. a trial cut short ------------------------------------------------------

struct Architecture {
  const char* name;
  const char* yaml;
};

class CutShort : public TempDir, public ::testing::WithParamInterface<Architecture> {};

TEST_P(CutShort, CtrlCInTheLastEpisodeSavesNothingAndResumeRunsTheTrial) {
  // The env raises SIGINT (as Ctrl-C would) in the first step of episode 3 of 3.
  const std::string arch = std::string("architecture: ") + GetParam().yaml + "\n";
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{interrupt_episode: 3}", 1, 3, arch));
  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_NE(r.output.find("texplore: interrupted: 0 of 1 trials saved"), std::string::npos) << r.output;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), 0u) << "a trial cut short is not saved";

  // Resumed, the trial runs whole (the env interrupts again: its episode 3
  // comes again), so resume without the interruption to complete it.
  std::string resolved = read(dir_ / "out" / "config.resolved.yaml");
  const size_t at = resolved.find("interrupt_episode: 3");
  ASSERT_NE(at, std::string::npos) << resolved;
  resolved.replace(at, 20, "interrupt_episode: 0");
  write(dir_ / "out" / "config.resolved.yaml", resolved);
  const CliRun again = cli("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("1 trial of 1 run"), std::string::npos) << again.output;
  const auto rec = texplore::parse_trial_file(read(dir_ / "out" / "trials" / texplore::trial_file_name(0)), "t");
  EXPECT_FALSE(rec.result.failed);
  ASSERT_EQ(rec.result.episodes.size(), 3u);
  for (const auto& e : rec.result.episodes) EXPECT_TRUE(e.terminated || e.steps == 50) << e.episode;
}

INSTANTIATE_TEST_SUITE_P(
    Architectures, CutShort,
    ::testing::Values(Architecture{"sequential", "{type: sequential}"},
                      Architecture{"rtmba_deterministic", "{type: rtmba}"},
                      Architecture{"rtmba_real_time", "{type: rtmba, deterministic: false, action_rate_hz: 500}"}),
    [](const ::testing::TestParamInfo<Architecture>& info) { return std::string(info.param.name); });

using Heartbeat = TempDir;

TEST_F(Heartbeat, AQuietRunSaysWhatIsRunningWhileNothingFinishes) {
  // One trial of at least 6 x 4 steps x 20 ms: well over the 0.05 s heartbeat.
  const std::string f = file("e.yaml", flaky(dir_ / "out", "{step_delay_us: 20000}", 1, 6));
  const CliRun r = shell("TEXPLORE_HEARTBEAT_SECONDS=0.05 \"$T\" run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("texplore: running for "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": trials 0/1 done, 1 running (trial 1 in episode "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/6 for "), std::string::npos) << r.output;

  const CliRun bad = shell("TEXPLORE_HEARTBEAT_SECONDS=soon \"$T\" run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("TEXPLORE_HEARTBEAT_SECONDS must be a number of seconds > 0, got 'soon'"),
            std::string::npos)
      << bad.output;
}

// ---- 4. bad numbers from plugins -------------------------------------------------

struct BadNumber {
  const char* name;
  const char* env_params;
  const char* architecture;
  const char* expect;
};

void PrintTo(const BadNumber& c, std::ostream* os) { *os << c.name; }

class NonFiniteEnv : public TempDir, public ::testing::WithParamInterface<BadNumber> {};

TEST_P(NonFiniteEnv, FailsTheTrialNamingTheEnvTheStepAndTheFeature) {
  const std::string f = file("e.yaml", std::string("env: {name: nan_env, params: ") + GetParam().env_params +
                                           "}\nagent: {model: tabular_model, planner: value_iteration}\n"
                                           "architecture: " + GetParam().architecture + "\n"
                                           "experiment: {trials: 1, episodes: 2, output: " +
                                           (dir_ / "out").string() + "}\n");
  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 3) << r.output;
  // Trials run the resolved configuration, so its place is named.
  const std::string expect = (dir_ / "out" / "config.resolved.yaml").string() + ":4:3: env: env plugin 'nan_env' " +
                             GetParam().expect;
  EXPECT_NE(r.output.find("trial 1 failed after 0 episodes: " + expect), std::string::npos) << r.output;
  const auto rec = texplore::parse_trial_file(read(dir_ / "out" / "trials" / texplore::trial_file_name(0)), "t");
  EXPECT_TRUE(rec.result.failed);
  EXPECT_EQ(rec.result.error.find(expect), 0u) << rec.result.error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NonFiniteEnv,
    ::testing::Values(
        BadNumber{"observation", "{bad_after: 0}", "{type: sequential}",
                  "returned a non-finite observation at episode 1, step 1: feature 1 'Y' = nan"},
        BadNumber{"reward_inf", "{bad_after: 0, bad_in: reward, bad_value: inf}", "{type: sequential}",
                  "returned a non-finite reward (inf) at episode 1, step 1"},
        BadNumber{"seed_experience", "{bad_in: seed}", "{type: sequential}",
                  "returned a non-finite seed experience 0: next_state[1] ('Y') = nan"},
        BadNumber{"observation_rtmba", "{bad_after: 0}", "{type: rtmba}",
                  "returned a non-finite observation at episode 1, step 1: feature 1 'Y' = nan"},
        BadNumber{"observation_rtmba_real_time", "{bad_after: 0}",
                  "{type: rtmba, deterministic: false, action_rate_hz: 500}",
                  "returned a non-finite observation at episode 1, step 1: feature 1 'Y' = nan"}),
    [](const ::testing::TestParamInfo<BadNumber>& info) { return std::string(info.param.name); });

struct BadPrediction {
  const char* fault;
  const char* expect;
};

class MalformedPrediction : public TempDir, public ::testing::WithParamInterface<BadPrediction> {};

TEST_P(MalformedPrediction, FailsTheTrialNamingTheLearner) {
  const std::string f = file("e.yaml", std::string("env: flaky_env\n"
                                                   "agent:\n"
                                                   "  model: {name: texplore_model, params: {learner: {name: "
                                                   "bad_learner, params: {fault: ") +
                                           GetParam().fault + "}}}}\n"
                                           "  planner: value_iteration\n"
                                           "experiment: {trials: 1, episodes: 2, output: " +
                                           (dir_ / "out").string() + "}\n");
  const CliRun r = cli("run " + f + " " + kFixtures + " --quiet");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("learner 'agent.model.params.learner (feature X)' predicted a malformed distribution: " +
                          std::string(GetParam().expect)),
            std::string::npos)
      << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Faults, MalformedPrediction,
    ::testing::Values(BadPrediction{"nan_probability", "outcome 1 has the probability nan, outside [0, 1]"},
                      BadPrediction{"negative_probability", "outcome 0 has the probability -0.5, outside [0, 1]"},
                      BadPrediction{"unnormalised", "its probabilities sum to 1.1, not 1"},
                      BadPrediction{"nan_value", "outcome 1 has the value nan"}),
    [](const ::testing::TestParamInfo<BadPrediction>& info) { return std::string(info.param.fault); });

// ---- 4. reasons for what used to pass without one ----------------------------------

using Reasons = TempDir;

TEST_F(Reasons, AMissingPluginFolderIsAWarningNotAFailure) {
  const CliRun r = cli("plugins --plugin-path " + (dir_ / "nowhere").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("texplore: warning: --plugin-path '" + (dir_ / "nowhere").string() +
                          "' is not a folder; no plugins are loaded from it\n"),
            std::string::npos)
      << r.output;
  const std::string f = file("e.yaml", "plugins:\n  paths: [nowhere]\nenv: two_rooms\n"
                                       "agent: {model: tabular_model, planner: value_iteration}\n");
  const CliRun c = cli("check " + f);
  EXPECT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("texplore: warning: " + f + ":2:11: plugins.paths: '" + (dir_ / "nowhere").string() +
                          "' is not a folder"),
            std::string::npos)
      << c.output;
}

TEST_F(Reasons, AFailingGnuplotIsReportedWithItsExitStatus) {
  ASSERT_EQ(cli("run " + file("e.yaml", flaky(dir_ / "out", "{}", 1, 2)) + " " + kFixtures + " --quiet").status, 0);
  const CliRun r = cli("plot " + (dir_ / "out").string() + " --gnuplot /bin/false");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find("'/bin/false' exited with status 1 and printed nothing"), std::string::npos) << r.output;
  const std::string noisy = file("noisy.sh", "#!/bin/sh\necho 'first line' >&2\necho 'line 2: bad plot' >&2\nexit 4\n");
  fs::permissions(noisy, fs::perms::owner_all);
  const CliRun says = cli("plot " + (dir_ / "out").string() + " --gnuplot " + noisy);
  EXPECT_EQ(says.status, 1) << says.output;
  EXPECT_TRUE(one_line(says.output)) << says.output;
  EXPECT_NE(says.output.find("'" + noisy + "' exited with status 4: line 2: bad plot (see "), std::string::npos)
      << says.output;
}

}  // namespace
