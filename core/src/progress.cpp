#include "texplore/core/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

namespace texplore {

namespace {
int terminal_width() {
  struct winsize w {};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 100;
}
}  // namespace

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof(buf), "%lds", t);
  return buf;
}

Progress::Mode Progress::automatic(bool quiet) {
  if (quiet) return Mode::quiet;
  const char* term = std::getenv("TERM");
  if (isatty(STDOUT_FILENO) && !(term && std::strcmp(term, "dumb") == 0)) return Mode::live;
  return Mode::plain;
}

Progress::Progress(Mode mode, std::ostream& out, std::ostream& err) : mode_(mode), out_(out), err_(err) {
  start_ = last_draw_ = last_line_ = std::chrono::steady_clock::now();
}

Progress::~Progress() {
  std::lock_guard<std::mutex> lock(m_);
  clear_locked();
}

void Progress::begin(const std::vector<RunInfo>& runs) {
  std::lock_guard<std::mutex> lock(m_);
  runs_ = runs;
  done_.assign(runs.size(), 0);
  failed_.assign(runs.size(), 0);
  last_return_.clear();
  episodes_total_ = episodes_done_ = 0;
  for (const auto& r : runs) {
    last_return_.emplace_back(r.trials + r.already_done, std::numeric_limits<double>::quiet_NaN());
    episodes_total_ += static_cast<uint64_t>(r.trials) * r.episodes;
  }
  episodes_at_start_ = 0;
  start_ = last_line_ = std::chrono::steady_clock::now();
  running_trials_.clear();
  draw_locked(true);
}

void Progress::trial_started(size_t run, uint32_t trial) {
  std::lock_guard<std::mutex> lock(m_);
  ++running_;
  running_trials_[{run, trial}] = Running{0, std::chrono::steady_clock::now()};
  draw_locked(false);
}

void Progress::episode(size_t run, const EpisodeRecord& r) {
  std::lock_guard<std::mutex> lock(m_);
  ++episodes_done_;
  latest_run_ = run;
  auto running = running_trials_.find({run, r.trial});
  if (running != running_trials_.end()) running->second = Running{r.episode + 1, std::chrono::steady_clock::now()};
  if (run < last_return_.size()) {
    auto& v = last_return_[run];
    if (r.trial >= v.size()) v.resize(r.trial + 1, std::numeric_limits<double>::quiet_NaN());
    v[r.trial] = r.episode_return;
  }
  if (mode_ == Mode::plain && run < runs_.size()) {
    const RunInfo& info = runs_[run];
    std::ostringstream os;
    if (runs_.size() > 1) os << "[" << info.name << "] ";
    os << "trial " << r.trial + 1 << "/" << info.trials + info.already_done << " episode " << r.episode + 1 << "/"
       << info.episodes << ": return " << r.episode_return << ", steps " << r.steps << ", rollouts " << r.rollouts
       << ", act p99 " << std::setprecision(3) << r.latency_p99_us << " us\n";
    out_ << os.str() << std::flush;
    printed_locked();
  }
  draw_locked(false);
}

void Progress::trial_finished(size_t run, const TrialResult& r, bool interrupted) {
  std::lock_guard<std::mutex> lock(m_);
  if (running_) --running_;
  running_trials_.erase({run, r.trial});
  if (run >= runs_.size()) return;
  const RunInfo& info = runs_[run];
  const uint32_t missing = r.episodes.size() < info.episodes ? info.episodes - static_cast<uint32_t>(r.episodes.size()) : 0;
  episodes_total_ -= std::min<uint64_t>(missing, episodes_total_);
  if (interrupted) {
    draw_locked(false);
    return;
  }
  ++done_[run];
  if (r.failed) ++failed_[run];
  if (mode_ == Mode::silent && !r.failed) return;
  const std::string prefix = runs_.size() > 1 ? "[" + info.name + "] " : "";
  clear_locked();
  if (r.failed) {
    err_ << "texplore: " << prefix << "trial " << r.trial + 1 << " failed after " << r.episodes.size()
         << " episodes: " << r.error << "\n"
         << std::flush;
    printed_locked();
  } else {
    double sum = 0;
    for (const auto& e : r.episodes) sum += e.episode_return;
    out_ << prefix << "trial " << r.trial + 1 << "/" << info.trials + info.already_done << " done: "
         << r.episodes.size() << " episodes, mean return "
         << (r.episodes.empty() ? 0.0 : sum / static_cast<double>(r.episodes.size())) << "\n"
         << std::flush;
    printed_locked();
  }
  draw_locked(true);
}

void Progress::note(const std::string& line) {
  std::lock_guard<std::mutex> lock(m_);
  if (mode_ == Mode::silent) return;
  clear_locked();
  out_ << line << "\n" << std::flush;
  printed_locked();
  draw_locked(true);
}

void Progress::warn(const std::string& line) {
  std::lock_guard<std::mutex> lock(m_);
  clear_locked();
  err_ << line << "\n" << std::flush;
  printed_locked();
  draw_locked(true);
}

void Progress::set_heartbeat(double seconds) {
  std::lock_guard<std::mutex> lock(m_);
  if (seconds > 0) heartbeat_ = std::chrono::duration<double>(seconds);
}

void Progress::heartbeat() {
  std::lock_guard<std::mutex> lock(m_);
  if (mode_ != Mode::quiet && mode_ != Mode::plain) return;
  if (std::chrono::steady_clock::now() - last_line_ < heartbeat_) return;
  out_ << heartbeat_locked() << "\n" << std::flush;
  printed_locked();
}

std::string Progress::heartbeat_line() const {
  std::lock_guard<std::mutex> lock(m_);
  return heartbeat_locked();
}

std::string Progress::heartbeat_locked() const {
  const auto now = std::chrono::steady_clock::now();
  uint32_t trials = 0, done = 0;
  for (size_t i = 0; i < runs_.size(); ++i) {
    trials += runs_[i].trials;
    done += done_[i];
  }
  std::ostringstream os;
  os << "texplore: running for " << format_duration(std::chrono::duration<double>(now - start_).count())
     << ": trials " << done << "/" << trials << " done, " << running_trials_.size() << " running";
  // The episode each running trial is in, and for how long: a trial whose
  // episode time only grows is stuck, not slow.
  size_t shown = 0;
  for (const auto& [key, r] : running_trials_) {
    if (shown == 8) {
      os << ", ...";
      break;
    }
    os << (shown++ ? ", " : " (");
    if (runs_.size() > 1 && key.first < runs_.size()) os << "[" << runs_[key.first].name << "] ";
    os << "trial " << key.second + 1 << " in episode " << r.episodes + 1;
    if (key.first < runs_.size()) os << "/" << runs_[key.first].episodes;
    os << " for " << format_duration(std::chrono::duration<double>(now - r.since).count());
  }
  if (shown) os << ")";
  os << " | episodes " << episodes_done_ << "/" << episodes_total_;
  return os.str();
}

void Progress::end() {
  std::lock_guard<std::mutex> lock(m_);
  clear_locked();
  mode_ = mode_ == Mode::live ? Mode::plain : mode_;
}

std::string Progress::status_line() const {
  std::lock_guard<std::mutex> lock(m_);
  return status_locked();
}

std::string Progress::status_locked() const {
  uint32_t trials = 0, done = 0, failed = 0, runs_done = 0;
  for (size_t i = 0; i < runs_.size(); ++i) {
    trials += runs_[i].trials;
    done += done_[i];
    failed += failed_[i];
    if (done_[i] >= runs_[i].trials) ++runs_done;
  }
  std::ostringstream os;
  os << "runs " << runs_done << "/" << runs_.size() << " | trials " << done << "/" << trials;
  if (running_ || failed) {
    os << " (";
    if (running_) os << running_ << " running";
    if (running_ && failed) os << ", ";
    if (failed) os << failed << " failed";
    os << ")";
  }
  os << " | episodes " << episodes_done_ << "/" << episodes_total_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const uint64_t progressed = episodes_done_ - episodes_at_start_;
  if (progressed > 0 && episodes_total_ > episodes_done_)
    os << " | ETA " << format_duration(elapsed / static_cast<double>(progressed) *
                                       static_cast<double>(episodes_total_ - episodes_done_));
  if (latest_run_ < last_return_.size()) {
    double sum = 0;
    size_t n = 0;
    for (double v : last_return_[latest_run_])
      if (!std::isnan(v)) sum += v, ++n;
    if (n) {
      os << " | " << (runs_.size() > 1 ? runs_[latest_run_].name + ": " : "") << "latest mean return "
         << std::setprecision(4) << sum / static_cast<double>(n) << " (" << n << (n == 1 ? " trial)" : " trials)");
    }
  }
  return os.str();
}

void Progress::clear_locked() {
  if (mode_ != Mode::live || !drawn_) return;
  out_ << "\r\033[K" << std::flush;
  drawn_ = false;
}

void Progress::draw_locked(bool force) {
  if (mode_ != Mode::live) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  std::string line = status_locked();
  const size_t width = static_cast<size_t>(std::max(20, terminal_width() - 1));
  if (line.size() > width) line.resize(width);
  out_ << "\r\033[K" << line << std::flush;
  drawn_ = true;
}

}  // namespace texplore
