// Crash isolation and bounded stopping, through the texplore executable: a
// plugin that segfaults, aborts, calls exit() or hangs ends only its own
// trial, which is saved as failed with the cause, while the other trials
// finish; --resume runs only the failed ones; a call that overruns
// experiment.call_timeout fails its trial; a second Ctrl-C or SIGTERM stops
// the run even when a call never returns; isolated and in-process runs give
// the same results. Outcomes only: every wait is bounded far above the time
// the run needs, and no test measures a duration.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "helpers.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/rng.hpp"

namespace {

using namespace txtest;

// The crashes below are meant: no core files from them, and under a
// sanitizer the texplore processes this test starts leave SIGSEGV to the
// kernel (a sanitizer would report it and exit with a status instead).
[[maybe_unused]] const bool kCrashesAsIs = [] {
  const rlimit none{0, 0};
  for (const char* name : {"ASAN_OPTIONS", "TSAN_OPTIONS"}) {
    const char* old = std::getenv(name);
    setenv(name, (std::string(old ? old : "") + (old && *old ? ":" : "") + "handle_segv=0").c_str(), 1);
  }
  return setrlimit(RLIMIT_CORE, &none) == 0;
}();

const std::string kFixtures = std::string("--plugin-path ") + TEXPLORE_EXP_FIXTURE_DIR + " --plugin-path " +
                              TEXPLORE_CORE_FIXTURE_DIR;

std::string corridor(const fs::path& out, const std::string& env, int trials, int episodes,
                     const std::string& experiment_extra = "", const std::string& rest = "") {
  return "name: corridor\n"
         "env: " + env + "\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 1}}\n"
         "  planner: value_iteration\n" + rest +
         "experiment: {trials: " + std::to_string(trials) + ", episodes: " + std::to_string(episodes) +
         ", seed: 5, output: " + out.string() + experiment_extra + "}\n";
}

// The trials whose env seed `mod` divides: those a fixture's fault_mod picks.
std::vector<uint32_t> faulting_trials(const std::string& file, uint64_t mod) {
  const texplore::Config cfg = texplore::load_config(file);
  std::vector<uint32_t> out;
  for (uint32_t t = 0; t < cfg.experiment.trials; ++t)
    if (tx::derive_seed(texplore::trial_seed(cfg, t), 1) % mod == 0) out.push_back(t);
  return out;
}

bool contains(const std::vector<uint32_t>& v, uint32_t x) { return std::find(v.begin(), v.end(), x) != v.end(); }

texplore::TrialRecord trial_of(const fs::path& out, uint32_t t) {
  const fs::path f = out / "trials" / texplore::trial_file_name(t);
  return texplore::parse_trial_file(read(f), f.string());
}

// Waits for `pid` up to `seconds` (far above what the run needs); a process
// still running then is killed and reported as -2, so a hang fails the test
// instead of stalling the suite.
int wait_bounded(pid_t pid, int seconds = 120) {
  for (int i = 0; i < seconds * 20; ++i) {
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -2;
}

// Runs texplore with `args` (a hang bounded as above); output into `log`.
int run_bounded(const std::vector<std::string>& args, const fs::path& log) {
  return wait_bounded(spawn(args, log));
}

bool wait_until(const std::function<bool()>& done) {
  for (int i = 0; i < 2400; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

bool process_gone(pid_t pid) {
  if (kill(pid, 0) != 0) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string word, state;
  stat >> word >> word >> state;  // pid (comm) state
  return state == "Z";
}

std::vector<std::string> args_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string a; in >> a;) out.push_back(a);
  return out;
}

// ---- a crash ends only its trial -----------------------------------------------

struct Crash {
  const char* env;
  const char* cause;  // what the failed trial's record says
};

class CrashingEnv : public TempDir, public ::testing::WithParamInterface<Crash> {};

TEST_P(CrashingEnv, EndsOnlyItsOwnTrialWhichIsSavedWithTheCauseAndResumeRetriesOnlyIt) {
  const int trials = 6;
  const std::string env = std::string("{name: ") + GetParam().env + ", params: {fault_mod: 2, fault_step: 5}}";
  const std::string f = file("e.yaml", corridor(dir_ / "out", env, trials, 3));
  const std::vector<uint32_t> faulting = faulting_trials(f, 2);
  ASSERT_FALSE(faulting.empty());
  ASSERT_LT(faulting.size(), static_cast<size_t>(trials)) << "pick another seed: every trial misbehaves";

  // The fixtures come from outside the built-in folder: isolated by default.
  const int status = run_bounded(args_of("run " + f + " " + kFixtures + " --quiet --jobs 2"), dir_ / "log");
  const std::string log = read(dir_ / "log");
  EXPECT_EQ(status, 3) << log;
  EXPECT_NE(log.find("each trial in a process of its own"), std::string::npos) << log;
  EXPECT_NE(log.find("results: " + (dir_ / "out").string() + "/episodes.csv"), std::string::npos)
      << "the run ends as runs do: " << log;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), static_cast<size_t>(trials)) << "every trial is on disk";
  for (uint32_t t = 0; t < static_cast<uint32_t>(trials); ++t) {
    const texplore::TrialRecord rec = trial_of(dir_ / "out", t);
    if (contains(faulting, t)) {
      EXPECT_TRUE(rec.result.failed) << t;
      EXPECT_NE(rec.result.error.find(std::string(GetParam().cause) + " in env plugin '" + GetParam().env +
                                      "' step() at episode "),
                std::string::npos)
          << rec.result.error;
      EXPECT_LT(rec.result.episodes.size(), 3u) << "the episodes before the fault are kept";
    } else {
      EXPECT_FALSE(rec.result.failed) << t << ": " << rec.result.error;
      EXPECT_EQ(rec.result.episodes.size(), 3u) << t;
    }
  }
  EXPECT_NE(log.find("texplore: " + std::to_string(faulting.size()) + " of 6 trials failed ("), std::string::npos)
      << log;
  EXPECT_NE(log.find("'texplore run --resume " + (dir_ / "out").string() + "' runs only them again"),
            std::string::npos)
      << log;

  const int again = run_bounded(args_of("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet"),
                                dir_ / "log2");
  const std::string log2 = read(dir_ / "log2");
  EXPECT_EQ(again, 3) << log2;
  const size_t n = faulting.size();
  EXPECT_NE(log2.find("texplore: " + std::to_string(n) + " trial" + (n == 1 ? "" : "s") + " of 1 run (" +
                      std::to_string(trials - static_cast<int>(n)) + " already saved)"),
            std::string::npos)
      << log2;
}

INSTANTIATE_TEST_SUITE_P(
    Isolation, CrashingEnv,
    ::testing::Values(Crash{"segv_env", "the trial's process was killed by SIGSEGV (segmentation fault)"},
                      Crash{"abort_env", "the trial's process was killed by SIGABRT (abort)"},
                      Crash{"exit_env", "the trial's process exited with status 0 without a result,"}),
    [](const ::testing::TestParamInfo<Crash>& info) { return std::string(info.param.env); });

// ---- the watchdog ---------------------------------------------------------------

using Watchdog = TempDir;

TEST_F(Watchdog, AHangingStepFailsOnlyItsTrialWhenIsolated) {
  const int trials = 4;
  const fs::path pid_file = dir_ / "hang.pid";
  const std::string env = "{name: hang_env, params: {fault_mod: 2, fault_step: 3, pid_file: " + pid_file.string() + "}}";
  const std::string f = file("e.yaml", corridor(dir_ / "out", env, trials, 3, ", call_timeout: 1"));
  const std::vector<uint32_t> faulting = faulting_trials(f, 2);
  ASSERT_FALSE(faulting.empty());
  ASSERT_LT(faulting.size(), static_cast<size_t>(trials));

  const int status = run_bounded(args_of("run " + f + " " + kFixtures + " --quiet --jobs 2"), dir_ / "log");
  const std::string log = read(dir_ / "log");
  EXPECT_EQ(status, 3) << log;
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), static_cast<size_t>(trials));
  for (uint32_t t = 0; t < static_cast<uint32_t>(trials); ++t) {
    const texplore::TrialRecord rec = trial_of(dir_ / "out", t);
    EXPECT_EQ(rec.result.failed, contains(faulting, t)) << t << ": " << rec.result.error;
    if (contains(faulting, t)) {
      EXPECT_NE(rec.result.error.find("env: env plugin 'hang_env' step() took longer than 1 s "
                                      "(experiment.call_timeout) at episode "),
                std::string::npos)
          << rec.result.error;
    }
  }
  EXPECT_NE(log.find("its process was killed"), std::string::npos) << log;
  std::ifstream in(pid_file);
  pid_t hung = 0;
  ASSERT_TRUE(in >> hung) << "the env looped";
  EXPECT_TRUE(wait_until([&] { return process_gone(hung); })) << "the looping process was killed";
}

// In this process a call cannot be stopped: the trial is saved as failed and
// the run stops, saying what is saved; --resume --isolate then completes it.
// Two trials at a time, so the watchdog reads one trial's calls while
// another trial's thread runs (TSan runs it: "Concurren").
TEST_F(Watchdog, InProcessAHangingStepStopsTheRunOfConcurrentTrialsAndIsSavedAsFailed) {
  const int trials = 6;
  const std::string env = "{name: hang_env, params: {fault_mod: 2, fault_step: 3}}";
  const std::string f = file("e.yaml", corridor(dir_ / "out", env, trials, 3, ", call_timeout: 1"));
  const std::vector<uint32_t> faulting = faulting_trials(f, 2);
  ASSERT_FALSE(faulting.empty());
  ASSERT_LT(faulting.size(), static_cast<size_t>(trials));

  const int status =
      run_bounded(args_of("run " + f + " " + kFixtures + " --quiet --jobs 2 --no-isolate"), dir_ / "log");
  const std::string log = read(dir_ / "log");
  EXPECT_EQ(status, 3) << log;
  EXPECT_NE(log.find("step() took longer than 1 s (experiment.call_timeout)"), std::string::npos) << log;
  EXPECT_NE(log.find("a call cannot be stopped inside the texplore process, so the run stops"), std::string::npos)
      << log;
  EXPECT_NE(log.find("is stuck in a plugin call (see above): "), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: texplore run --resume " + (dir_ / "out").string()), std::string::npos) << log;
  size_t failed = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "out" / "trials")) {
    if (e.path().extension() != ".csv") continue;
    const auto rec = texplore::parse_trial_file(read(e.path()), e.path().string());
    EXPECT_EQ(rec.result.failed, contains(faulting, rec.result.trial)) << e.path();
    failed += rec.result.failed ? 1 : 0;
  }
  EXPECT_GE(failed, 1u) << "the stuck trial is saved as failed";

  const int again = run_bounded(
      args_of("run --resume " + (dir_ / "out").string() + " " + kFixtures + " --quiet --isolate"), dir_ / "log2");
  EXPECT_EQ(again, 3) << read(dir_ / "log2");
  EXPECT_EQ(trial_files(dir_ / "out" / "trials"), static_cast<size_t>(trials)) << read(dir_ / "log2");
  for (uint32_t t = 0; t < static_cast<uint32_t>(trials); ++t)
    EXPECT_EQ(trial_of(dir_ / "out", t).result.failed, contains(faulting, t)) << t;
}

// RTMBA's model thread: a model update that overruns fails the trial, naming
// the model, while the act thread has long finished its episodes.
TEST_F(Watchdog, AnOverrunningModelUpdateOnRtmbasModelThreadFailsItsTrial) {
  const std::string f = file(
      "e.yaml", "name: slow\nenv: {name: flaky_env}\n"
                "agent:\n  model: {name: slow_model, params: {delay_ms: 20000}}\n  planner: uct_planner\n"
                "architecture: {type: rtmba, deterministic: false, action_rate_hz: 100}\n"
                "experiment: {trials: 1, episodes: 2, max_steps: 10, call_timeout: 1, output: " +
                    (dir_ / "out").string() + "}\n");
  const int status = run_bounded(args_of("run " + f + " " + kFixtures + " --quiet"), dir_ / "log");
  EXPECT_EQ(status, 3) << read(dir_ / "log");
  const texplore::TrialRecord rec = trial_of(dir_ / "out", 0);
  EXPECT_TRUE(rec.result.failed);
  EXPECT_NE(rec.result.error.find("agent.model: model plugin 'slow_model' update() took longer than 1 s"),
            std::string::npos)
      << rec.result.error;
}

// ---- bounded stop -----------------------------------------------------------------

struct Mode {
  const char* name;
  const char* option;
};

class BoundedStop : public TempDir, public ::testing::WithParamInterface<Mode> {
 protected:
  // Starts a run whose faulting trials loop forever in step() (no watchdog)
  // and waits until the other trials are saved and one loops.
  pid_t start_stuck_run(size_t& saved) {
    const int trials = 4;
    const fs::path pid_file = dir_ / "hang.pid";
    const std::string env =
        "{name: hang_env, params: {fault_mod: 2, fault_step: 3, pid_file: " + pid_file.string() + "}}";
    const std::string f = file("e.yaml", corridor(dir_ / "out", env, trials, 3, ", call_timeout: 0"));
    const std::vector<uint32_t> faulting = faulting_trials(f, 2);
    EXPECT_FALSE(faulting.empty());
    saved = trials - faulting.size();
    const pid_t pid = spawn({"run", f, "--plugin-path", TEXPLORE_EXP_FIXTURE_DIR, "--jobs", "4", "--quiet",
                             GetParam().option},
                            dir_ / "log");
    EXPECT_TRUE(wait_until([&] { return trial_files(dir_ / "out" / "trials") >= saved && fs::exists(pid_file); }))
        << read(dir_ / "log");
    return pid;
  }
  void expect_saved_and_resumable(size_t saved) {
    const std::string log = read(dir_ / "log");
    EXPECT_NE(log.find(std::to_string(saved) + " of 4 trials saved in " + (dir_ / "out").string() + " (trial"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("continue with: texplore run --resume " + (dir_ / "out").string()), std::string::npos) << log;
    EXPECT_EQ(trial_files(dir_ / "out" / "trials"), saved);
    for (const auto& e : fs::directory_iterator(dir_ / "out" / "trials")) {
      if (e.path().extension() != ".csv") continue;
      EXPECT_FALSE(texplore::parse_trial_file(read(e.path()), e.path().string()).result.failed) << e.path();
    }
    if (std::string(GetParam().option) == "--isolate") {
      std::ifstream in(dir_ / "hang.pid");
      pid_t hung = 0;
      ASSERT_TRUE(in >> hung);
      EXPECT_TRUE(wait_until([&] { return process_gone(hung); })) << "the looping trial process was killed";
    }
  }
};

TEST_P(BoundedStop, SigtermStopsARunStuckInAPluginCallAndSaysWhatIsSaved) {
  size_t saved = 0;
  const pid_t pid = start_stuck_run(saved);
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_bounded(pid), 130) << read(dir_ / "log");
  expect_saved_and_resumable(saved);
}

TEST_P(BoundedStop, ASecondCtrlCStopsARunStuckInAPluginCall) {
  size_t saved = 0;
  const pid_t pid = start_stuck_run(saved);
  kill(pid, SIGINT);
  ASSERT_TRUE(wait_until([&] { return read(dir_ / "log").find("stopping after the current step") != std::string::npos; }))
      << read(dir_ / "log");
  kill(pid, SIGINT);
  EXPECT_EQ(wait_bounded(pid), 130) << read(dir_ / "log");
  expect_saved_and_resumable(saved);
}

INSTANTIATE_TEST_SUITE_P(Isolation, BoundedStop,
                         ::testing::Values(Mode{"isolated", "--isolate"}, Mode{"in_process", "--no-isolate"}),
                         [](const ::testing::TestParamInfo<Mode>& info) { return std::string(info.param.name); });

// ---- the same results either way -------------------------------------------------

// A trial file without the values that measure real time (wall time, act
// latencies: columns 6 to 9 of an episode row).
std::string without_timing(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("e ", 0) == 0) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      // Wall time and latencies (5-8); CPU time, peak memory, model lag (12-14).
      for (size_t i = 5; i < cells.size(); ++i)
        if (i <= 8 || i >= 12) cells[i] = "-";
      line.clear();
      for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    }
    out += line + "\n";
  }
  return out;
}

// Every trial file of an experiment, without timing, its folder's name
// (which the error messages' locations hold) replaced by "OUT".
std::string trial_files_without_timing(const fs::path& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().parent_path().filename() == "trials" && e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string s;
  for (const auto& f : files) s += "== " + fs::relative(f, out).string() + "\n" + without_timing(read(f));
  for (size_t at = s.find(out.string()); at != std::string::npos; at = s.find(out.string(), at))
    s.replace(at, out.string().size(), "OUT");
  return s;
}

using SameResults = TempDir;

TEST_F(SameResults, IsolatedAndInProcessTrialFilesAreIdenticalButForTiming) {
  // Both architectures' deterministic modes, visits recorded, and a run whose
  // trials fail (a NaN observation), each in both modes.
  const std::string sweep =
      "sweep:\n  variants:\n    - name: sequential\n    - name: rtmba\n      set: {architecture.type: rtmba}\n"
      "    - name: nan\n      set: {env: {name: nan_env, params: {bad_after: 7}}}\n";
  for (const char* mode : {"isolate", "no-isolate"}) {
    const std::string f =
        file(std::string(mode) + ".yaml", corridor(dir_ / mode, "flaky_env", 3, 4, ", record_visits: true") + sweep);
    const int status = run_bounded(args_of("sweep " + f + " " + kFixtures + " --quiet --jobs 2 --" + mode),
                                   dir_ / (std::string(mode) + ".log"));
    EXPECT_EQ(status, 3) << read(dir_ / (std::string(mode) + ".log"));
  }
  const std::string isolated = trial_files_without_timing(dir_ / "isolate");
  EXPECT_NE(isolated.find("\nv 0 "), std::string::npos) << "visits are recorded";
  EXPECT_NE(isolated.find("non-finite observation at episode"), std::string::npos) << isolated;
  EXPECT_EQ(isolated, trial_files_without_timing(dir_ / "no-isolate"));
  EXPECT_NE(isolated.find("== nan/trials/trial-0002.csv"), std::string::npos) << isolated;
}

// LEO's weights travel in the trial file, so a trial in a process of its own
// gives the same strategies.csv as one in the runner's.
TEST_F(SameResults, LearntStrategyWeightsAreTheSameIsolatedOrNot) {
  std::string csv[2];
  int i = 0;
  for (const char* mode : {"isolate", "no-isolate"}) {
    const fs::path out = dir_ / mode;
    const std::string f = file(std::string(mode) + ".yaml",
                               "env: {name: two_rooms, params: {stochastic: false}}\n"
                               "agent: {model: {name: tabular_model, params: {nbins: [0]}}, planner: {name: "
                               "uct_planner, params: {max_depth: 10}}, explorer: {name: leo, params: {strategies: "
                               "[greedy, vanir_unvisited_only], feature_strategies: false}}}\n"
                               "architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}\n"
                               "experiment: {trials: 2, episodes: 3, max_steps: 40, output: " + out.string() + "}\n");
    const CliRun r = cli("run " + f + " --quiet --jobs 2 --" + mode);
    ASSERT_EQ(r.status, 0) << r.output;
    csv[i++] = read(out / "strategies.csv");
  }
  EXPECT_EQ(std::count(csv[0].begin(), csv[0].end(), '\n'), 1 + 2 * 3 * 2) << csv[0];
  EXPECT_NE(csv[0].find("\n1,2,vanir_unvisited_only,"), std::string::npos) << csv[0];
  EXPECT_EQ(csv[0], csv[1]);
}

// The runner's own checks give the same failed trial in a process of its
// own: an explorer's action out of range, refused before the env sees it.
TEST_F(SameResults, AnOutOfRangeActionFailsItsTrialAlikeIsolatedOrNot) {
  std::string error[2];
  int i = 0;
  for (const char* mode : {"isolate", "no-isolate"}) {
    const fs::path out = dir_ / mode;
    const std::string f =
        file(std::string(mode) + ".yaml",
             corridor(out, "flaky_env", 2, 2, "", "  explorer: bad_action_explorer\n"));
    const int status =
        run_bounded(args_of("run " + f + " " + kFixtures + " --quiet --" + mode), dir_ / (std::string(mode) + ".log"));
    EXPECT_EQ(status, 3) << read(dir_ / (std::string(mode) + ".log"));
    const auto rec = trial_of(out, 1);
    EXPECT_TRUE(rec.result.failed);
    error[i++] = rec.result.error.substr(rec.result.error.find("explorer 'bad_action_explorer'"));
  }
  EXPECT_NE(error[0].find("returned action 2, but env 'flaky_env' has 2 actions"), std::string::npos) << error[0];
  EXPECT_EQ(error[0], error[1]);
}

// ---- the keys and options -------------------------------------------------------

using IsolationKeys = TempDir;

TEST_F(IsolationKeys, IsolateAndCallTimeoutAreReadCheckedAndResolved) {
  const std::string head = "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n";
  const texplore::Config d = texplore::load_config(file("d.yaml", head));
  EXPECT_EQ(d.experiment.isolate, texplore::Isolation::automatic);
  EXPECT_EQ(d.experiment.call_timeout, texplore::kDeterministicCallTimeout);
  const texplore::Config rt = texplore::load_config(file("rt.yaml", head + "architecture: {deterministic: false}\n"));
  EXPECT_EQ(rt.experiment.call_timeout, texplore::kRealTimeCallTimeout);
  const texplore::Config set =
      texplore::load_config(file("s.yaml", head + "experiment: {isolate: true, call_timeout: 2.5}\n"));
  EXPECT_EQ(set.experiment.isolate, texplore::Isolation::isolated);
  EXPECT_EQ(set.experiment.call_timeout, 2.5);
  const std::string resolved = texplore::resolved_config_yaml(set, nullptr);
  EXPECT_NE(resolved.find("  isolate: true\n  call_timeout: 2.5\n"), std::string::npos) << resolved;
  const texplore::Config back = texplore::parse_config(resolved, "resolved");
  EXPECT_EQ(back.experiment.isolate, set.experiment.isolate);
  EXPECT_EQ(back.experiment.call_timeout, set.experiment.call_timeout);

  const std::string bad = file("b.yaml", head + "experiment:\n  isolate: maybe\n");
  try {
    texplore::load_config(bad);
    ADD_FAILURE() << "accepted isolate: maybe";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":4:12: experiment.isolate: expected true, false or auto, got 'maybe'"),
              std::string::npos)
        << e.what();
  }
  const CliRun r = cli("check " + file("n.yaml", head + "experiment:\n  call_timeout: -1\n"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find(":4:17: experiment.call_timeout: value -1 is outside [0, 1e+06]"), std::string::npos)
      << r.output;
}

TEST_F(IsolationKeys, IsolateAndNoIsolateTogetherAreAUsageError) {
  const CliRun r = cli("run x.yaml --isolate --no-isolate");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--isolate and --no-isolate exclude each other"), std::string::npos) << r.output;
}

// Built-in plugins only: trials stay in the texplore process unless asked.
TEST_F(IsolationKeys, RunsOfBuiltInPluginsAreNotIsolatedUnlessAsked) {
  const std::string base = "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                           "architecture: {rollouts_per_step: 10}\n";
  const std::string a = file("a.yaml", base + "experiment: {trials: 1, episodes: 1, max_steps: 5, output: " +
                                           (dir_ / "a").string() + "}\n");
  const CliRun in = cli("run " + a + " --quiet");
  EXPECT_EQ(in.status, 0) << in.output;
  EXPECT_EQ(in.output.find("process of its own"), std::string::npos) << in.output;
  const std::string b = file("b.yaml", base + "experiment: {trials: 1, episodes: 1, max_steps: 5, isolate: true, "
                                              "output: " + (dir_ / "b").string() + "}\n");
  const CliRun iso = cli("run " + b + " --quiet");
  EXPECT_EQ(iso.status, 0) << iso.output;
  EXPECT_NE(iso.output.find("each trial in a process of its own"), std::string::npos) << iso.output;
}

}  // namespace
