// What `texplore run`/`sweep` show while trials run. On a terminal: a live
// status line (runs, trials, episodes done, ETA, latest mean return) under
// the lines of finished trials. Otherwise plain lines, one per event: one per
// episode, or with --quiet one per trial. Every method is thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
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

  // The status line as shown now (tests; also what live mode draws).
  std::string status_line() const;

 private:
  void clear_locked();
  void draw_locked(bool force);
  std::string status_locked() const;

  Mode mode_;
  std::ostream& out_;
  std::ostream& err_;
  mutable std::mutex m_;
  std::vector<RunInfo> runs_;
  std::vector<uint32_t> done_, failed_;
  std::vector<std::vector<double>> last_return_;  // per run, per trial (NaN = none yet)
  uint64_t episodes_total_ = 0, episodes_done_ = 0, episodes_at_start_ = 0;
  uint32_t running_ = 0;
  size_t latest_run_ = 0;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace texplore
