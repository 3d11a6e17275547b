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
#include <cstdint>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "texplore/core/progress.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/sweep.hpp"

namespace texplore {

struct ExperimentOptions {
  unsigned jobs = 0;  // concurrent trials; 0 = the cores (shared by MPI ranks on one host)
  bool quiet = false;
  bool live = false;  // force the live display (default: when stdout is a terminal)
  std::vector<std::string> plugin_paths;
  // Set by a signal handler to stop; the engine also sets it on a fatal
  // error (e.g. a full disk) so every trial stops.
  std::atomic<bool>* stop = nullptr;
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
  // 0 done, 3 some trials failed, 130 interrupted.
  int exit_code() const { return interrupted ? 130 : failed ? 3 : 0; }
};

// Loads plugins and composes every run once (so every parameter is checked
// before anything is written). Throws tx::Error naming the file and line.
void check_plan(const SweepPlan& plan, const ExperimentOptions& options);

// Runs a planned experiment into plan.output. Refuses a folder that holds an
// unfinished experiment (resume it instead).
ExperimentOutcome run_experiment(const SweepPlan& plan, const ExperimentOptions& options);

// Continues the experiment in `dir`: runs only the trials without a saved,
// successful trial file (failed trials are tried again).
ExperimentOutcome resume_experiment(const std::string& dir, const ExperimentOptions& options);

// How many trials `dir` holds and how many are saved (for messages, tests).
struct FolderState {
  size_t runs = 0, trials = 0, saved = 0, failed = 0;
};
FolderState inspect_experiment(const std::string& dir);

// ---- plots (texplore plot) --------------------------------------------------
struct PlotOptions {
  uint32_t window = 0;  // 0 = the run's plot.window
  bool svg = true, png = true;
  std::string gnuplot = "gnuplot";
  std::ostream* out = &std::cout;
};
struct PlotOutcome {
  std::vector<std::string> files;  // images, data, scripts and report.html
  std::string report;              // <dir>/report.html
};
// Draws learning curves (mean with 95% CI band over a sliding window),
// cumulative-reward curves and, for runs that recorded visits, state-visit
// heat maps, as PNG and SVG through gnuplot, plus an HTML report. Throws
// tx::Error when the folder holds no results or gnuplot fails.
PlotOutcome plot_experiment(const std::string& dir, const PlotOptions& options);

// ---- book figures (texplore reproduce) --------------------------------------
struct BookFigure {
  std::string id;     // "fig6_18"
  std::string file;   // its YAML
  std::string title;  // the file's description
};
// The folders searched for experiments/book (installed share dir, the source
// tree, the current folder) and what is in them.
std::vector<BookFigure> book_figures();
// Finds "6.18", "fig6.18", "fig6_18", "fig6_18_two_rooms" or a path.
BookFigure find_book_figure(const std::string& name);

// ---- MPI (texplore built with MPI and launched by mpirun) -------------------
namespace mpi {
bool compiled();
// Initialises MPI when this process was started by mpirun/mpiexec (and the
// world has more than one rank). Returns whether MPI is in use.
bool init_if_launched(int* argc, char*** argv);
bool active();
int rank();
int size();
void finalize();
// The local rank and how many ranks share this host (for the default --jobs).
int local_size();
// Ranks other than 0: receive the experiment from rank 0, run the trials it
// hands out and send them back. Returns the exit status.
int serve(const ExperimentOptions& options);
// Rank 0: tell the other ranks there is nothing to run (after an error).
void cancel();
}  // namespace mpi

}  // namespace texplore

// ---- internal: shared by the local and the MPI schedulers -------------------
namespace texplore::detail {

struct Task {
  uint32_t run = 0;
  uint32_t trial = 0;
};

// Runs one trial of `config` on a Runtime of its own (the virtual clock of
// deterministic mode is per Runtime, so concurrent trials repeat exactly as
// sequential ones). Plugin loading or running failures give a failed record.
TrialRecord execute_trial(const Config& config, uint32_t trial, const std::vector<std::string>& plugin_paths,
                          const std::atomic<bool>* stop, const EpisodeCallback& on_episode,
                          const std::string& worker, const std::function<void(const std::string&)>& warn);

// Whether a result is a trial cut short by a stop (not saved, run again on resume).
bool interrupted(const Config& config, const TrialResult& result, const std::atomic<bool>* stop);

// Rank 0's side of the MPI protocol.
struct RemoteHooks {
  std::function<bool(Task&)> take;                                      // next task; false: none
  std::function<void(const Task&, const std::string& trial_text)> result;  // a finished trial
  std::function<void(const Task&, bool interrupted)> lost;                 // a trial that did not finish
  std::function<void(const Task&)> started;
  std::function<void(uint32_t run, const EpisodeRecord&)> episode;
};
void mpi_send_plan(const std::vector<std::string>& names, const std::vector<std::string>& resolved);
// Handles every pending message; returns true once every other rank is done.
bool mpi_poll(const RemoteHooks& hooks, bool stopping);

}  // namespace texplore::detail
