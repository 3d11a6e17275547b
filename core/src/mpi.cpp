// Distributing trials over MPI ranks. Rank 0 plans the experiment, writes
// every file and hands out trials one at a time to whichever rank asks
// (ranks run `--jobs` trials each); the other ranks only compute and send
// each finished trial back as the text of its trial file. Only the main
// thread of a rank calls MPI (MPI_THREAD_FUNNELED).
//
// Messages (tags): REQUEST (worker asks for a trial), TASK (int[2] run,
// trial; -1 -1 = none left), RESULT ("run trial\n" + trial file text),
// PROGRESS (lines "s run trial", "e run trial episode return steps rollouts
// p99", "l run trial"), BYE (worker is done), STOP (rank 0 was interrupted).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <sstream>
#include <thread>

#include "texplore/core/mpi.hpp"

#include "scheduler.hpp"
#include "texplore/sdk/error.hpp"

#ifdef TEXPLORE_WITH_MPI
// The C API only: the deprecated C++ bindings need a library we do not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace texplore {

#ifdef TEXPLORE_WITH_MPI
namespace {
enum Tag { kRequest = 1, kTask = 2, kResult = 3, kProgress = 4, kBye = 5, kStop = 6 };

bool g_active = false;
bool g_plan_settled = false;  // rank 0 sent the plan or cancelled
int g_rank = 0, g_size = 1, g_local = 1;
int g_byes = 0;
bool g_stop_sent = false;

void bcast_text(std::string& s) {
  unsigned long long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  s.resize(n);
  if (n) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

std::string recv_text(int source, int tag) {
  MPI_Status st;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

void send_text(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string hostname() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "localhost";
  return buf;
}

std::string full(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}
}  // namespace

namespace mpi {
bool compiled() { return true; }

bool init_if_launched(int* argc, char*** argv) {
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!n) n = std::getenv("PMI_SIZE");
  if (!n) n = std::getenv("PMIX_SIZE");
  if (!n || std::atoi(n) <= 1) return false;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, g_rank, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &g_local);
  MPI_Comm_free(&local);
  g_active = g_size > 1;
  return g_active;
}
bool active() { return g_active; }
int rank() { return g_rank; }
int size() { return g_size; }
int local_size() { return g_local; }
void finalize() {
  if (!g_active) return;
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
  g_active = false;
}

void cancel() {
  if (!g_active || g_rank != 0 || g_plan_settled) return;
  g_plan_settled = true;
  std::string none;
  bcast_text(none);
}

int serve(const ExperimentOptions& o) {
  std::string plan;
  bcast_text(plan);
  if (plan.empty()) return 1;  // rank 0 failed before it could plan; it says why
  // The plan: "N\n" then N times "<name length> <text length> <isolated>\n<name><text>".
  std::vector<std::string> names, resolved, origins;
  std::vector<bool> isolated;
  std::vector<Config> configs;
  {
    size_t pos = plan.find('\n');
    const size_t n = std::strtoull(plan.substr(0, pos).c_str(), nullptr, 10);
    ++pos;
    for (size_t i = 0; i < n; ++i) {
      const size_t nl = plan.find('\n', pos);
      std::istringstream head(plan.substr(pos, nl - pos));
      size_t a = 0, b = 0;
      int iso = 0;
      head >> a >> b >> iso;
      pos = nl + 1;
      names.push_back(plan.substr(pos, a));
      resolved.push_back(plan.substr(pos + a, b));
      isolated.push_back(iso != 0);
      pos += a + b;
    }
  }
  std::atomic<bool> own_stop{false};
  std::atomic<bool>* stop = o.stop ? o.stop : &own_stop;
  const std::string worker = "rank " + std::to_string(g_rank) + " of " + std::to_string(g_size) + " on " + hostname();
  int status = 0;
  try {
    for (size_t i = 0; i < names.size(); ++i) {
      origins.push_back("rank " + std::to_string(g_rank) + ": run " + names[i]);
      configs.push_back(parse_config(resolved[i], origins.back()));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texplore [%s]: error: %s\n", worker.c_str(), e.what());
    status = 1;
    stop->store(true);
  }

  unsigned jobs = o.jobs;
  if (!jobs) jobs = std::max(1u, std::max(1u, std::thread::hardware_concurrency()) / static_cast<unsigned>(std::max(1, g_local)));

  std::mutex m;
  std::condition_variable cv;
  std::deque<detail::Task> todo;
  bool closed = false;
  struct Done {
    detail::Task task;
    std::string text;  // empty: interrupted
  };
  std::deque<Done> done;
  std::string events;  // PROGRESS lines not sent yet

  auto warn = [&worker](const std::string& s) { std::fprintf(stderr, "[%s] %s\n", worker.c_str(), s.c_str()); };
  detail::RunRuntimes runtimes(o.plugin_paths, warn);
  const detail::TrialEnvironment env = detail::trial_environment(runtimes, o, stop, warn, worker);
  auto thread_main = [&] {
    while (true) {
      detail::Task t;
      {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return closed || !todo.empty(); });
        if (todo.empty()) return;
        t = todo.front();
        todo.pop_front();
        events += "s " + std::to_string(t.run) + " " + std::to_string(t.trial) + "\n";
      }
      const Config& cfg = configs[t.run];
      auto on_episode = [&, t](const EpisodeRecord& r) {
        std::string line = "e " + std::to_string(t.run) + " " + std::to_string(t.trial) + " " +
                           std::to_string(r.episode) + " " + full(r.episode_return) + " " + std::to_string(r.steps) +
                           " " + std::to_string(r.rollouts) + " " + full(r.latency_p99_us) + "\n";
        std::lock_guard<std::mutex> lock(m);
        events += line;
      };
      detail::TrialJob job;
      job.run = t.run;
      job.trial = t.trial;
      job.config = &cfg;
      job.resolved = &resolved[t.run];
      job.origin = &origins[t.run];
      job.isolated = isolated[t.run] && !o.trial_program.empty();
      // Without a board: the in-process watchdog is rank 0's (see docs/experiments.md).
      TrialRecord rec = detail::run_trial_job(env, job, on_episode, nullptr);
      Done d;
      d.task = t;
      if (!detail::interrupted(cfg, rec.result, stop)) d.text = trial_file_text(rec);
      std::lock_guard<std::mutex> lock(m);
      done.push_back(std::move(d));
      cv.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned i = 0; i < jobs; ++i) threads.emplace_back(thread_main);

  unsigned in_flight = 0;
  bool no_more = status != 0;
  auto last_flush = std::chrono::steady_clock::now();
  auto flush_events = [&](bool force) {
    std::string out;
    {
      std::lock_guard<std::mutex> lock(m);
      const auto now = std::chrono::steady_clock::now();
      if (events.empty() || (!force && now - last_flush < std::chrono::milliseconds(200))) return;
      last_flush = now;
      out.swap(events);
    }
    send_text(out, 0, kProgress);
  };
  while (true) {
    int flag = 0;
    MPI_Iprobe(0, kStop, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    if (flag) {
      int dummy = 0;
      MPI_Recv(&dummy, 1, MPI_INT, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      stop->store(true);
    }
    if (stop->load()) no_more = true;
    while (!no_more && in_flight < jobs) {
      int req = 0, task[2] = {-1, -1};
      MPI_Send(&req, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
      MPI_Recv(task, 2, MPI_INT, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (task[0] < 0 || static_cast<size_t>(task[0]) >= configs.size()) {
        no_more = true;
        break;
      }
      std::lock_guard<std::mutex> lock(m);
      todo.push_back({static_cast<uint32_t>(task[0]), static_cast<uint32_t>(task[1])});
      ++in_flight;
      cv.notify_all();
    }
    std::deque<Done> batch;
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return !done.empty(); });
      batch.swap(done);
    }
    if (!batch.empty()) flush_events(true);
    for (auto& d : batch) {
      --in_flight;
      const std::string head = std::to_string(d.task.run) + " " + std::to_string(d.task.trial) + "\n";
      if (d.text.empty()) {
        std::lock_guard<std::mutex> lock(m);
        events += "l " + head;
      } else {
        send_text(head + d.text, 0, kResult);
      }
    }
    flush_events(false);
    if (no_more && in_flight == 0) break;
  }
  {
    std::lock_guard<std::mutex> lock(m);
    closed = true;
    cv.notify_all();
  }
  for (auto& t : threads) t.join();
  flush_events(true);
  int bye = status;
  MPI_Send(&bye, 1, MPI_INT, 0, kBye, MPI_COMM_WORLD);
  return status;
}
}  // namespace mpi

namespace detail {
void mpi_send_plan(const std::vector<std::string>& names, const std::vector<std::string>& resolved,
                   const std::vector<bool>& isolated) {
  std::string plan = std::to_string(names.size()) + "\n";
  for (size_t i = 0; i < names.size(); ++i)
    plan += std::to_string(names[i].size()) + " " + std::to_string(resolved[i].size()) + " " +
            (isolated[i] ? "1" : "0") + "\n" + names[i] + resolved[i];
  g_plan_settled = true;
  g_byes = 0;
  g_stop_sent = false;
  bcast_text(plan);
}

bool mpi_poll(const RemoteHooks& hooks, bool stopping) {
  if (stopping && !g_stop_sent) {
    g_stop_sent = true;
    int one = 1;
    for (int r = 1; r < g_size; ++r) MPI_Send(&one, 1, MPI_INT, r, kStop, MPI_COMM_WORLD);
  }
  while (true) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) break;
    const int src = st.MPI_SOURCE;
    switch (st.MPI_TAG) {
      case kRequest: {
        int req = 0;
        MPI_Recv(&req, 1, MPI_INT, src, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        Task t;
        int task[2] = {-1, -1};
        if (!stopping && hooks.take(t)) {
          task[0] = static_cast<int>(t.run);
          task[1] = static_cast<int>(t.trial);
        }
        MPI_Send(task, 2, MPI_INT, src, kTask, MPI_COMM_WORLD);
        break;
      }
      case kResult: {
        const std::string msg = recv_text(src, kResult);
        const size_t nl = msg.find('\n');
        std::istringstream head(msg.substr(0, nl));
        Task t;
        head >> t.run >> t.trial;
        hooks.result(t, msg.substr(nl + 1));
        break;
      }
      case kProgress: {
        std::istringstream in(recv_text(src, kProgress));
        std::string line;
        while (std::getline(in, line)) {
          std::istringstream ls(line);
          std::string kind;
          Task t;
          ls >> kind >> t.run >> t.trial;
          if (kind == "s") hooks.started(t);
          else if (kind == "l") hooks.lost(t, true);
          else if (kind == "e") {
            EpisodeRecord r;
            r.trial = t.trial;
            ls >> r.episode >> r.episode_return >> r.steps >> r.rollouts >> r.latency_p99_us;
            hooks.episode(t.run, r);
          }
        }
        break;
      }
      case kBye: {
        int status = 0;
        MPI_Recv(&status, 1, MPI_INT, src, kBye, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++g_byes;
        break;
      }
      default: {
        // Unknown: drain it so the loop cannot spin on it.
        recv_text(src, st.MPI_TAG);
      }
    }
  }
  return g_byes >= g_size - 1;
}
}  // namespace detail

#else  // built without MPI

namespace mpi {
bool compiled() { return false; }
bool init_if_launched(int*, char***) { return false; }
bool active() { return false; }
int rank() { return 0; }
int size() { return 1; }
int local_size() { return 1; }
void finalize() {}
void cancel() {}
int serve(const ExperimentOptions&) { return 0; }
}  // namespace mpi
namespace detail {
void mpi_send_plan(const std::vector<std::string>&, const std::vector<std::string>&, const std::vector<bool>&) {}
bool mpi_poll(const RemoteHooks&, bool) { return true; }
}  // namespace detail

#endif

}  // namespace texplore
