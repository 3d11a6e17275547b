// Isolated trials (texplore/core/trial_process.hpp): the parent's side, which
// starts, watches and reaps one trial process, and the child's side.
#include "texplore/core/trial_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/shm.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "call_board.hpp"
#include "scheduler.hpp"
#include "texplore/core/results.hpp"
#include "texplore/sdk/error.hpp"

extern char** environ;

namespace texplore {

namespace {

// The child's end of its channel to the parent.
constexpr int kChannelFd = 3;

// How often the parent looks at the board and the stop flags while a trial
// process runs: far below any call timeout, and a few wake-ups a second.
constexpr int kWatchMs = 50;

// Messages on the request and the report: "KIND LENGTH\n" then LENGTH bytes.
std::string frame(const std::string& kind, const std::string& payload) {
  return kind + " " + std::to_string(payload.size()) + "\n" + payload;
}

// Takes whole frames off the front of a buffer.
class FrameReader {
 public:
  void add(const char* data, size_t n) { buffer_.append(data, n); }
  // True with the next frame; false when it is not all there yet. A header
  // that is not "KIND LENGTH" sets `malformed`.
  bool next(std::string& kind, std::string& payload, bool& malformed) {
    const size_t nl = buffer_.find('\n', start_);
    if (nl == std::string::npos) {
      malformed = buffer_.size() - start_ > kMaxHeader;
      return false;
    }
    const std::string header = buffer_.substr(start_, nl - start_);
    const size_t sp = header.find(' ');
    char* end = nullptr;
    const unsigned long long length =
        sp == std::string::npos ? 0 : std::strtoull(header.c_str() + sp + 1, &end, 10);
    if (sp == std::string::npos || sp == 0 || !end || *end || header.size() > kMaxHeader) {
      malformed = true;
      return false;
    }
    if (buffer_.size() - (nl + 1) < length) return false;
    kind = header.substr(0, sp);
    payload = buffer_.substr(nl + 1, length);
    start_ = nl + 1 + length;
    if (start_ > (1u << 20)) {
      buffer_.erase(0, start_);
      start_ = 0;
    }
    return true;
  }
  bool empty() const { return start_ == buffer_.size(); }

 private:
  static constexpr size_t kMaxHeader = 64;
  std::string buffer_;
  size_t start_ = 0;
};

bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  size_t n = text.size();
  while (n) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

class Descriptor {
 public:
  explicit Descriptor(int fd = -1) : fd_(fd) {}
  ~Descriptor() { reset(); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

[[noreturn]] void os_error(const std::string& what) {
  throw tx::Error(TX_ERR_STATE, "cannot start a process for the trial: " + what + ": " + std::strerror(errno));
}

// A close-on-exec copy of `fd` numbered above the child's descriptors, so
// that the spawn's dup2 never meets itself (which would keep close-on-exec).
int above_child_fds(int fd) {
  const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
  if (high < 0) os_error("fcntl");
  return high;
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV (segmentation fault)";
    case SIGABRT: return "SIGABRT (abort)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic exception)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGPIPE: return "SIGPIPE";
    case SIGXCPU: return "SIGXCPU (CPU time limit)";
    case SIGSYS: return "SIGSYS (bad system call)";
    case SIGTRAP: return "SIGTRAP";
    default: return nullptr;
  }
}

std::string signal_text(int sig) {
  const char* name = signal_name(sig);
  return name ? name : "signal " + std::to_string(sig);
}

// The place (file, line) of the plugin the first call in progress goes to.
std::string active_place(const Config& config, const detail::CallBoard& board) {
  const auto calls = detail::active_calls(board);
  return calls.empty() ? "" : detail::call_place(config, calls.front().call);
}

// The call board, in System V shared memory: unlike a memfd or a file it is
// not bound by a file-size limit (ulimit -f), which must fail result writes
// with a message, not every trial. Marked for removal at once, it lives as
// long as one process has it attached (Linux lets the child attach it still),
// so nothing of it outlives the two processes.
class SharedBoard {
 public:
  SharedBoard() {
    id_ = ::shmget(IPC_PRIVATE, sizeof(detail::CallBoard), IPC_CREAT | 0600);
    if (id_ < 0) os_error("shmget");
    void* m = ::shmat(id_, nullptr, 0);
    const int err = errno;
    ::shmctl(id_, IPC_RMID, nullptr);
    if (m == reinterpret_cast<void*>(-1)) {
      errno = err;
      os_error("shmat");
    }
    board_ = new (m) detail::CallBoard;
  }
  ~SharedBoard() { ::shmdt(board_); }
  SharedBoard(const SharedBoard&) = delete;
  SharedBoard& operator=(const SharedBoard&) = delete;
  detail::CallBoard& board() { return *board_; }
  int id() const { return id_; }

 private:
  int id_ = -1;
  detail::CallBoard* board_ = nullptr;
};

// What the parent learnt from one trial process.
struct Watched {
  std::string record;        // the trial file text it sent, if any
  bool interrupted = false;  // it said its trial was cut short by a stop
  TrialRecord partial;       // the episodes it reported
  std::string killed_for;    // why the parent killed it ("" if it did not)
  bool stopped_at_once = false;
  int status = 0;
};

void spawn_and_watch(const detail::TrialEnvironment& env, const detail::TrialJob& job,
                     const EpisodeCallback& on_episode, detail::CallBoard& board, int board_id, Watched& w) {
  // One socket both ways: the request goes in (send() can refuse a reader
  // that died with EPIPE rather than SIGPIPE), the report comes back.
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) os_error("socketpair");
  Descriptor channel(sv[0]);
  Descriptor child_end(sv[1]);
  Descriptor child_end_high(above_child_fds(child_end.get()));
  child_end.reset();

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, child_end_high.get(), kChannelFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // A process group of its own: a Ctrl-C at the terminal reaches only the
  // parent, which stops its trials itself. No signal blocked in the child.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  const std::string parent = std::to_string(::getpid()), board_text = std::to_string(board_id);
  std::vector<char*> argv = {const_cast<char*>(env.program.c_str()), const_cast<char*>(kTrialProcessCommand),
                             const_cast<char*>(parent.c_str()), const_cast<char*>(board_text.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, env.program.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (spawned != 0) {
    errno = spawned;
    os_error(env.program);
  }
  // From here on only the child holds its end: its exit ends the report.
  child_end_high.reset();

  std::string request = frame("trial", std::to_string(job.trial)) + frame("worker", env.worker) +
                        frame("origin", *job.origin) + frame("config", *job.resolved);
  for (const auto& p : env.plugin_paths) request += frame("plugin_path", p);
  request += frame("end", "");
  // The child reads it all before it runs any plugin code; one that died
  // first is reaped below, and its status says why.
  for (size_t sent = 0; sent < request.size();) {
    const ssize_t n = ::send(channel.get(), request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<size_t>(n);
  }

  FrameReader reader;
  bool eof = false, reaped = false, malformed = false;
  auto kill_child = [&](const std::string& why) {
    if (!w.killed_for.empty() || reaped) return;
    w.killed_for = why;
    ::kill(pid, SIGKILL);
  };
  auto take_frames = [&] {
    std::string kind, payload;
    while (reader.next(kind, payload, malformed)) {
      if (kind == "episode") {
        TrialRecord one;
        try {
          one = parse_trial_file(payload, "the report of trial " + std::to_string(job.trial + 1));
        } catch (const std::exception&) {
          malformed = true;
          break;
        }
        for (size_t i = 0; i < one.result.episodes.size(); ++i) {
          w.partial.result.episodes.push_back(one.result.episodes[i]);
          if (on_episode) on_episode(one.result.episodes[i]);
          w.partial.visits.push_back(i < one.visits.size() ? one.visits[i] : std::vector<StateCount>{});
        }
      } else if (kind == "warn") {
        if (env.warn) env.warn(payload);
      } else if (kind == "result" || kind == "interrupted") {
        w.record = payload;
        w.interrupted = kind == "interrupted";
      } else {
        malformed = true;
        break;
      }
    }
    if (malformed) kill_child("the trial's process sent a report this texplore cannot read");
  };
  char buf[65536];
  while (!(eof && reaped)) {
    if (!eof) {
      pollfd p{channel.get(), POLLIN, 0};
      const int ready = ::poll(&p, 1, reaped ? 0 : kWatchMs);
      if (ready > 0) {
        const ssize_t n = ::read(channel.get(), buf, sizeof(buf));
        if (n > 0) {
          reader.add(buf, static_cast<size_t>(n));
          take_frames();
        } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
          eof = true;
        }
      } else if (reaped) {
        // Reaped and nothing left to read: a process the plugin started
        // may still hold the socket, but this trial's process is gone.
        eof = true;
      }
    } else {
      ::usleep(kWatchMs * 1000 / 5);
    }
    if (!reaped) {
      const pid_t r = ::waitpid(pid, &w.status, WNOHANG);
      reaped = r == pid || (r < 0 && errno == ECHILD);
    }
    if (reaped) continue;
    if (env.stop_now && env.stop_now->load()) {
      w.stopped_at_once = true;
      kill_child("stop");
    } else if (env.stop && env.stop->load()) {
      board.stop.store(true);
    }
    const detail::ActiveCall late = detail::overdue_call(board, detail::steady_now_ns());
    if (late.call != detail::PluginCall::none)
      kill_child(detail::overdue_message(*job.config, board, late) + "; its process was killed");
  }
}

}  // namespace

namespace detail {

TrialRecord run_trial_in_child(const TrialEnvironment& env, const TrialJob& job, const EpisodeCallback& on_episode) {
  const Config& config = *job.config;
  TrialRecord rec;
  rec.worker = env.worker;
  rec.result.trial = job.trial;
  rec.result.seed = trial_seed(config, job.trial);
  Watched w;
  std::string failure;
  try {
    SharedBoard shared;
    CallBoard& board = shared.board();
    reset_board(board, config.experiment.call_timeout);
    spawn_and_watch(env, job, on_episode, board, shared.id(), w);
    // A record that came is the trial's, whatever happened to the process
    // after it (it ends at once once the record is sent).
    if (!w.record.empty()) {
      try {
        TrialRecord sent = parse_trial_file(w.record, "the record of trial " + std::to_string(job.trial + 1));
        if (sent.result.trial != job.trial) throw tx::Error(TX_ERR_STATE, "it is the record of another trial");
        sent.result.interrupted = w.interrupted;
        return sent;
      } catch (const std::exception& e) {
        failure = std::string("the trial's process sent a record this texplore cannot read: ") + e.what();
      }
    } else if (w.stopped_at_once) {
      rec.result.interrupted = true;
    } else if (!w.killed_for.empty()) {
      failure = w.killed_for;
    } else if (WIFSIGNALED(w.status)) {
      failure = active_place(config, board) + "the trial's process was killed by " +
                signal_text(WTERMSIG(w.status)) + " " + where_it_was(config, board);
    } else {
      const int code = WIFEXITED(w.status) ? WEXITSTATUS(w.status) : -1;
      failure = active_place(config, board) + "the trial's process exited with status " + std::to_string(code) +
                " without a result, " + where_it_was(config, board) + " (did a plugin call exit()?)";
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  rec.result.episodes = std::move(w.partial.result.episodes);
  bool any_visits = false;
  for (const auto& v : w.partial.visits) any_visits = any_visits || !v.empty();
  if (any_visits) rec.visits = std::move(w.partial.visits);
  if (!failure.empty()) {
    rec.result.failed = true;
    rec.result.error = failure;
  }
  return rec;
}

}  // namespace detail

// ---- the child --------------------------------------------------------------

namespace {

detail::CallBoard* g_board = nullptr;
pid_t g_parent = 0;

// A SIGINT or SIGTERM sent to the trial's process (not the terminal's: the
// process has a group of its own) stops its trial after the current step and
// is passed on to the parent, which stops the run as it would for its own.
extern "C" void on_child_signal(int sig) {
  if (g_board) g_board->stop.store(true);
  if (::getppid() == g_parent) ::kill(g_parent, sig);
}

// The report, written by the trial's threads one frame at a time.
class Report {
 public:
  void send(const std::string& kind, const std::string& payload) {
    const std::string f = frame(kind, payload);
    std::lock_guard<std::mutex> lock(mutex_);
    // A parent that is gone cannot be told; SIGPIPE ends this process then.
    write_all(kChannelFd, f);
  }

 private:
  std::mutex mutex_;
};

}  // namespace

int serve_trial_process(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "texplore: '%s' is internal: texplore starts it to run one trial\n", kTrialProcessCommand);
    return 2;
  }
  g_parent = static_cast<pid_t>(std::strtol(argv[2], nullptr, 10));
  // The trial dies with its parent, even one killed by SIGKILL.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != g_parent) ::_exit(1);
  void* m = ::shmat(static_cast<int>(std::strtol(argv[3], nullptr, 10)), nullptr, 0);
  if (m == reinterpret_cast<void*>(-1)) {
    std::fprintf(stderr, "texplore: %s: no call board: %s\n", kTrialProcessCommand, std::strerror(errno));
    return 2;
  }
  g_board = static_cast<detail::CallBoard*>(m);
  struct sigaction sa {};
  sa.sa_handler = on_child_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);

  uint32_t trial = 0;
  std::string worker, origin, config_text;
  std::vector<std::string> plugin_paths;
  {
    FrameReader reader;
    std::string kind, payload;
    bool malformed = false, ended = false;
    char buf[65536];
    while (!ended && !malformed) {
      while (!ended && reader.next(kind, payload, malformed)) {
        if (kind == "trial") trial = static_cast<uint32_t>(std::strtoul(payload.c_str(), nullptr, 10));
        else if (kind == "worker") worker = payload;
        else if (kind == "origin") origin = payload;
        else if (kind == "config") config_text = payload;
        else if (kind == "plugin_path") plugin_paths.push_back(payload);
        else if (kind == "end") ended = true;
      }
      if (ended || malformed) break;
      const ssize_t n = ::read(kChannelFd, buf, sizeof(buf));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      reader.add(buf, static_cast<size_t>(n));
    }
    if (!ended) {
      std::fprintf(stderr, "texplore: %s: incomplete request\n", kTrialProcessCommand);
      return 2;
    }
  }

  Report report;
  TrialRecord rec;
  bool interrupted = false;
  try {
    const Config config = parse_config(config_text, origin);
    // Never destroyed: the record is sent before anything unloads a plugin,
    // and the process ends without running the plugins' exit-time code.
    auto* runtimes = new detail::RunRuntimes(plugin_paths, [&report](const std::string& line) {
      report.send("warn", line);
    });
    auto on_episode = [&](const EpisodeRecord& e) {
      TrialResult one;
      one.trial = trial;
      one.episodes.push_back(e);
      report.send("episode", trial_file_text(trial_record(one, worker)));
    };
    rec = detail::execute_trial(*runtimes, 0, config, trial, &g_board->stop, on_episode, worker, g_board);
    interrupted = detail::interrupted(config, rec.result, &g_board->stop);
  } catch (const std::exception& e) {
    rec = TrialRecord();
    rec.worker = worker;
    rec.result.trial = trial;
    rec.result.failed = true;
    rec.result.error = e.what();
  }
  report.send(interrupted ? "interrupted" : "result", trial_file_text(rec));
  std::fflush(stdout);
  std::fflush(stderr);
  ::_exit(0);
}

}  // namespace texplore
