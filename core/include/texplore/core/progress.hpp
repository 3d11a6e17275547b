// What `texplore run`/`sweep` show while trials run. On a terminal: a live
// status line (runs, trials, episodes done, ETA, latest mean return) under
// the lines of finished trials. Otherwise plain lines, one per event: one per
// episode, or with --quiet one per trial; in those two modes a heartbeat line
// (trials done and running, the running ones' episodes) follows whenever
// nothing was printed for a while, so a slow run can be told from a stuck
// one. Every method is thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "texplore/core/runner.hpp"

namespace texplore {

class Progress {
 public:
  enum class Mode { live, plain, quiet, silent };
  struct RunInfo {
    std::string name;
    uint32_t trials = 0;        // trials this invocation will run
    uint32_t episodes = 0;      // per trial
    uint32_t already_done = 0;  // trials finished before (resume)
  };

  Progress(Mode mode, std::ostream& out, std::ostream& err);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Live when `out` is a terminal (and TERM is not "dumb"), else plain.
  static Mode automatic(bool quiet);

  void begin(const std::vector<RunInfo>& runs);
  void trial_started(size_t run, uint32_t trial);
  void episode(size_t run, const EpisodeRecord& r);
  // `interrupted`: stopped before its last episode (not saved).
  void trial_finished(size_t run, const TrialResult& r, bool interrupted);
  void note(const std::string& line);   // a line on out
  void warn(const std::string& line);   // a line on err
  void end();

  // Quiet and plain modes: after `seconds` (> 0) without a line, heartbeat()
  // prints one. Default 30 s.
  void set_heartbeat(double seconds);
  // Called periodically by the scheduler; prints the heartbeat when due.
  void heartbeat();
  // The heartbeat line as it would be printed now (tests).
  std::string heartbeat_line() const;

  // The status line as shown now (tests; also what live mode draws).
  std::string status_line() const;

 private:
  void clear_locked();
  void draw_locked(bool force);
  std::string status_locked() const;
  std::string heartbeat_locked() const;
  void printed_locked() { last_line_ = std::chrono::steady_clock::now(); }

  struct Running {
    uint32_t episodes = 0;  // finished so far
    std::chrono::steady_clock::time_point since;  // start of the current episode
  };

  Mode mode_;
  std::ostream& out_;
  std::ostream& err_;
  mutable std::mutex m_;
  std::vector<RunInfo> runs_;
  std::vector<uint32_t> done_, failed_;
  std::vector<std::vector<double>> last_return_;  // per run, per trial (NaN = none yet)
  std::map<std::pair<size_t, uint32_t>, Running> running_trials_;  // (run, trial)
  uint64_t episodes_total_ = 0, episodes_done_ = 0, episodes_at_start_ = 0;
  uint32_t running_ = 0;
  size_t latest_run_ = 0;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_, last_line_;
  std::chrono::duration<double> heartbeat_{30.0};
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace texplore
