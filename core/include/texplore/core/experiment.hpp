// Running experiments at scale: every trial of every run of a sweep, in
// parallel, saved as each finishes, resumable, and distributed over MPI
// ranks when launched by mpirun.
//
// The output folder of an experiment holds:
//   index.json                 the runs (name, folder, sweep settings, counts)
//   <run>/config.resolved.yaml the run's configuration, every default filled in
//   <run>/trials/trial-NNNN.csv each finished trial, written atomically
//   <run>/episodes.csv         every episode of every saved trial, by trial
//   <run>/summary.json         mean and 95% CI per episode, cumulative, threshold
// where <run> is the output folder itself for a file without a sweep, and a
// subfolder named after the run for a sweep.
#pragma once

#include <atomic>
#include <cstddef>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/sdk/spec.hpp"

namespace texplore {

struct ExperimentOptions {
  unsigned jobs = 0;  // concurrent trials; 0 = the cores (shared by MPI ranks on one host)
  bool quiet = false;
  bool live = false;  // force the live display (default: when stdout is a terminal)
  std::vector<std::string> plugin_paths;
  // Set by a signal handler to stop; the engine also sets it on a fatal
  // error (e.g. a full disk) so every trial stops.
  std::atomic<bool>* stop = nullptr;
  // Set by a signal handler to stop at once (a second Ctrl-C, SIGTERM):
  // trial processes are killed, and trials still running in this process
  // after a second are left: the engine says what is saved and ends the
  // process (exit status 130) without waiting for them.
  const std::atomic<bool>* stop_now = nullptr;
  // Where trials run: `automatic` follows each run's experiment.isolate.
  Isolation isolation = Isolation::automatic;
  // The program isolated trials run in: one whose main() hands
  // kTrialProcessCommand to serve_trial_process() (texplore/core/
  // trial_process.hpp); the texplore command gives "/proc/self/exe". Empty:
  // trials cannot be isolated, and automatic isolation keeps them here.
  std::string trial_program;
  // Quiet and plain progress: a heartbeat line after this many seconds
  // without one (trials done and running, the running ones' episodes).
  double heartbeat_seconds = 30;
  // The outcome keeps the output folder's lock (released when it and its
  // copies are gone), e.g. so that `reproduce` plots under it; by default
  // the lock ends when the run returns.
  bool keep_folder_lock = false;
  std::ostream* out = &std::cout;
  std::ostream* err = &std::cerr;
};

struct ExperimentOutcome {
  std::string output;
  size_t runs = 0;
  size_t trials = 0;     // in the whole experiment
  size_t saved = 0;      // finished and on disk (ok or failed), before and now
  size_t failed = 0;     // of those, failed
  size_t ran = 0;        // finished in this invocation
  bool interrupted = false;
  // The engine stopped the run: a plugin call in this process overran
  // experiment.call_timeout (its trial is saved as failed).
  bool stopped = false;
  // With ExperimentOptions::keep_folder_lock: the output folder's lock (see
  // "Output folders" below), held as long as this outcome or a copy lives.
  std::shared_ptr<const void> folder_lock;
  // 0 done, 3 some trials failed (or a stuck call stopped the run), 130 interrupted.
  int exit_code() const { return interrupted ? 130 : failed || stopped ? 3 : 0; }
};

// What composing one run showed: the environment it runs on.
struct RunCheck {
  std::string run;   // the run's name (SweepRun::name)
  tx::EnvSpec spec;  // the environment as its plugin describes it
};

// Loads plugins and composes every run once (so every parameter is checked
// before anything is written); run_experiment() does the same first. Throws
// tx::Error naming the file and line (and the run, for a sweep). Returns one
// entry per run of the plan, in its order.
std::vector<RunCheck> check_plan(const SweepPlan& plan, const ExperimentOptions& options);

// Output folders. One process owns a folder: run_experiment() and
// resume_experiment() hold an advisory lock on DIR/.texplore.lock while they
// run (the kernel drops it if the process dies), and refuse a folder another
// process holds, naming its pid. A folder that is not a texplore results
// folder, or whose experiment is damaged, is never deleted or overwritten:
// both refuse it with tx::Error naming the path and what it holds.

// Trials in this process that cannot be stopped (a plugin call past
// experiment.call_timeout, or still running a second after a stop at once)
// can neither be joined nor outlive their plugins: then run_experiment() and
// resume_experiment() say what is saved and end the process (_exit, status
// 3 or 130) instead of returning.

// Runs a planned experiment into plan.output, which must not exist, be
// empty, or hold a finished experiment (it is replaced). Refuses a folder
// that holds an unfinished experiment (resume it instead), a damaged one,
// and one that is not texplore's; an empty plan.output is an error.
ExperimentOutcome run_experiment(const SweepPlan& plan, const ExperimentOptions& options);

// Continues the experiment in `dir`: runs only the trials without a saved,
// successful trial file (failed trials are tried again). Refuses a folder
// whose index.json is not a texplore index, or is damaged.
ExperimentOutcome resume_experiment(const std::string& dir, const ExperimentOptions& options);

// How many trials `dir` holds and how many are saved (for messages, tests).
struct FolderState {
  size_t runs = 0, trials = 0, saved = 0, failed = 0;
};
FolderState inspect_experiment(const std::string& dir);

}  // namespace texplore
