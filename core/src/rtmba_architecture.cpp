// RTMBA, the book's Algorithm A.1: acting, model learning and planning in
// parallel. The act loop runs on its own thread at the action rate and,
// within an episode, never waits for a model update or a rollout: it reads
// the planner's current values and returns. Model learning updates a copy of
// the model and swaps it in (line 15-19); planning runs short slices of
// rollouts from the agent's latest state on a TBB task arena (line 22-25).
// The one wait the act loop has is at an episode's end: the explorer's
// episode_end is [single], so the act thread lets the slices in flight finish
// and holds new ones back for that call (PlanningGate).
//
// oneTBB 2021.8 does not preempt running tasks, so the act loop is a plain
// thread, TBB's parallelism is capped to the planning threads, and planning
// is cut into slices of `planning_slice` seconds that check the stop flag.
//
// Deterministic mode keeps the same three activities but runs them in a
// fixed order on one thread (update the copy and swap, a fixed number of
// rollouts, act), with the virtual clock: it repeats bit for bit for a seed.
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>
#include <oneapi/tbb/task_scheduler_observer.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "cost_meter.hpp"
#include "cpu_pinning.hpp"
#include "planning_gate.hpp"
#include "shared_model.hpp"
#include "trial_context.hpp"

namespace texplore::detail {
namespace {

// agentState of Table 3.1: where planning rollouts start from.
class AgentState {
 public:
  void set(const std::vector<double>& s, const std::vector<uint32_t>& h) {
    std::lock_guard<std::mutex> lock(mutex_);
    s_ = s;
    h_ = h;
  }
  void get(std::vector<double>& s, std::vector<uint32_t>& h) const {
    std::lock_guard<std::mutex> lock(mutex_);
    s = s_;
    h = h_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<double> s_;
  std::vector<uint32_t> h_;
};

// updateList of Table 3.1.
class UpdateList {
 public:
  void push(tx::Experience e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (list_.empty()) oldest_ = std::chrono::steady_clock::now();
      list_.push_back(std::move(e));
    }
    cv_.notify_one();
  }
  // Waits for experiences and moves them all into `out`; false once closed.
  // `oldest`: when the first of them arrived.
  bool take(std::vector<tx::Experience>& out, std::chrono::steady_clock::time_point& oldest) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return !list_.empty() || closed_; });
    if (closed_) return false;
    out.clear();
    out.swap(list_);
    oldest = oldest_;
    return true;
  }
  // Ends the waits of take(), now and later. `closed_` changes only under the
  // mutex the wait's predicate reads: a waiter that has found it false is
  // then already asleep when the notification comes, so none is lost.
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<tx::Experience> list_;
  std::chrono::steady_clock::time_point oldest_;
  bool closed_ = false;
};

struct Background {
  SharedModel<tx::Object> model;
  AgentState state;
  UpdateList updates;
  PlanningGate planning;
  // Polled by the act loop and the slices; the model thread waits on the
  // update list instead, which request_stop() closes.
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> rollouts{0};
  std::atomic<uint64_t> model_updates{0};
  // Costs (cost_meter.hpp): CPU time of the model thread and of the
  // planning slices, and the longest wait of an experience for the model
  // since the act thread last read it.
  std::atomic<uint64_t> background_cpu_ns{0};
  std::atomic<uint64_t> model_lag_max_ns{0};
  std::mutex error_mutex;
  std::string error;

  explicit Background(tx::Object m) : model(std::move(m)) {}
  void request_stop() {
    stop.store(true);
    updates.close();
  }
  void fail(const std::string& what) {
    {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (error.empty()) error = what;
    }
    request_stop();
  }
};

// architecture.cpus for the planning arena: TBB's workers are shared by
// every arena of the process, so each is confined to the trial's CPUs while
// it works in this arena and gets its own mask back when it leaves.
class ArenaPinning : public tbb::task_scheduler_observer {
 public:
  ArenaPinning(tbb::task_arena& arena, const std::vector<int>& cpus) : tbb::task_scheduler_observer(arena), cpus_(cpus) {
    if (!cpus_.empty()) observe(true);
  }
  ~ArenaPinning() override { observe(false); }
  void on_scheduler_entry(bool) override {
    try {
      pin() = std::make_unique<ScopedThreadPin>(cpus_);
    } catch (const std::exception&) {
      // Only a kernel refusing a subset of the process's own CPUs gets here;
      // the worker then plans unconfined rather than stopping the trial.
    }
  }
  void on_scheduler_exit(bool) override { pin().reset(); }

 private:
  static std::unique_ptr<ScopedThreadPin>& pin() {
    thread_local std::unique_ptr<ScopedThreadPin> p;
    return p;
  }
  std::vector<int> cpus_;
};

// The planning workers that the RTMBA trials running in this process need
// (planning_threads each), held for a trial's lifetime. TBB's active
// max_allowed_parallelism is the smallest of the live global_control values,
// so per-trial controls cannot raise it: one control for the process is
// replaced whenever the trials live need more, and dropped with the last.
class PlanningWorkers {
 public:
  explicit PlanningWorkers(size_t threads) : threads_(threads) {
    std::lock_guard<std::mutex> lock(state().mutex);
    State& st = state();
    st.live += threads_;
    const size_t wanted = std::max(st.default_parallelism, st.live + 1);
    if (!st.control || st.value < wanted) {
      st.control.reset();  // two live controls would keep the smaller value
      st.control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, wanted);
      st.value = wanted;
    }
  }
  ~PlanningWorkers() {
    std::lock_guard<std::mutex> lock(state().mutex);
    State& st = state();
    st.live -= threads_;
    if (st.live == 0) st.control.reset();
  }
  PlanningWorkers(const PlanningWorkers&) = delete;
  PlanningWorkers& operator=(const PlanningWorkers&) = delete;

 private:
  struct State {
    std::mutex mutex;
    size_t live = 0, value = 0;
    size_t default_parallelism = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    std::unique_ptr<tbb::global_control> control;
  };
  static State& state() {
    static State s;
    return s;
  }
  size_t threads_;
};

// The planner as SharedModel::replace tells it, watched.
struct ModelChanged {
  TrialContext& ctx;
  uint32_t slot;
  void model_changed() { ctx.model_changed(slot); }
};

}  // namespace

void run_rtmba(TrialContext& ctx, TrialResult& result) {
  const auto& arch = ctx.config.architecture;
  const uint32_t n = ctx.agent.spec.num_features();
  const uint64_t period_ns = static_cast<uint64_t>(1e9 / ctx.action_rate_hz);
  Background bg(std::move(ctx.agent.model));

  // Alg. A.1 lines 15-19, one batch of experiences, on the thread of `slot`.
  auto learn = [&](const std::vector<tx::Experience>& batch, uint32_t slot) {
    std::shared_ptr<tx::Object> copy;
    {
      const CallScope w = ctx.watch(slot, PluginCall::model_copy);
      copy = std::make_shared<tx::Object>(*bg.model.get());  // line 15: tmpModel <- M.COPY
    }
    ctx.update_model(tx::ModelRef(*copy), batch, slot);  // line 16
    ModelChanged reset{ctx, slot};
    bg.model.replace(std::move(copy), reset);  // lines 18-19: swap in, then UCT-RESET
    bg.model_updates.fetch_add(1);
  };

  const auto seeds = ctx.seed_experiences();
  if (!seeds.empty()) {
    learn(seeds, kActSlot);
    ctx.planning.learn_seeds(seeds);
  }

  std::vector<double> s(n), s_next(n);
  std::vector<uint32_t> h;
  std::vector<double> latencies;
  VisitCounter visits(ctx.config.experiment.record_visits);

  if (arch.deterministic) {
    for (uint32_t ep = 0; ep < ctx.config.experiment.episodes; ++ep) {
      if (ctx.stopped()) break;
      EpisodeRecord rec;
      rec.trial = ctx.trial;
      rec.episode = ep;
      const auto t0 = std::chrono::steady_clock::now();
      const uint64_t cpu0 = thread_cpu_ns();
      const uint64_t rollouts0 = bg.rollouts.load(), updates0 = bg.model_updates.load();
      ctx.reset_env(ep, s.data());
      visits.add(s);
      h.clear();
      latencies.clear();
      if (ep == 0) ctx.step_taken(tx::ModelRef(*bg.model.get()), rec, false);  // the model before any step
      bool cut = false;  // ended by the stop flag: not an episode of the trial
      for (uint32_t step = 0; step < ctx.max_steps; ++step) {
        if (ctx.stopped()) {
          cut = true;
          break;
        }
        ctx.at(ep, step);
        auto m = bg.model.get();
        bg.rollouts += ctx.planning.plan(m->c(), s, h, arch.rollouts_per_objective(ctx.planning.objectives()), 0, 0, ctx.rng, kActSlot, 0);
        const auto a0 = std::chrono::steady_clock::now();
        const uint32_t a = ctx.choose(s, h);
        latencies.push_back(seconds_since(a0) * 1e6);
        const tx::StepResult r = ctx.step_env(a, s_next.data(), ep, step);
        rec.episode_return += r.reward;
        ++rec.steps;
        tx::Experience e{s, h, a, s_next, r.reward, r.terminated};
        ctx.action_taken(rec, a, s);
        ctx.planning.observe(e, bg.model.get()->c());
        const auto u0 = std::chrono::steady_clock::now();
        learn({std::move(e)}, kActSlot);
        rec.model_lag_max_ms = std::max(rec.model_lag_max_ms, seconds_since(u0) * 1e3);
        ctx.step_taken(tx::ModelRef(*bg.model.get()), rec);
        ctx.push_history(h, a);
        s.swap(s_next);
        visits.add(s);
        ctx.session.advance_virtual_clock(period_ns);
        if (r.terminated || r.truncated) {
          rec.terminated = r.terminated;
          break;
        }
      }
      if (cut) break;
      ctx.episode_end(rec);
      const LatencySummary lat = summarize_latencies(latencies);
      rec.latency_median_us = lat.median_us;
      rec.latency_p99_us = lat.p99_us;
      rec.latency_max_us = lat.max_us;
      rec.rollouts = bg.rollouts.load() - rollouts0;
      rec.model_updates = bg.model_updates.load() - updates0;
      rec.wall_time_s = seconds_since(t0);
      rec.cpu_time_s = static_cast<double>(thread_cpu_ns() - cpu0) * 1e-9;
      rec.peak_rss_mb = peak_rss_mb();
      visits.move_into(rec);
      result.episodes.push_back(rec);
      if (ctx.on_episode) ctx.on_episode(rec);
    }
    result.interrupted = result.episodes.size() < ctx.config.experiment.episodes;
    return;
  }

  // ---- real time -----------------------------------------------------------
  ctx.reset_env(0, s.data());
  bg.state.set(s, h);

  // Model learning thread (Alg. A.1 lines 10-21).
  std::thread model_thread([&] {
    try {
      std::vector<tx::Experience> batch;
      std::chrono::steady_clock::time_point oldest;
      while (bg.updates.take(batch, oldest)) {
        const uint64_t c0 = thread_cpu_ns();
        learn(batch, kModelSlot);
        bg.background_cpu_ns.fetch_add(thread_cpu_ns() - c0, std::memory_order_relaxed);
        const auto waited = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - oldest);
        store_max(bg.model_lag_max_ns, static_cast<uint64_t>(waited.count()));
      }
    } catch (const std::exception& e) {
      bg.fail(std::string("model learning: ") + e.what());
    }
  });

  // Planning slices on their own arena (lines 22-26). Each slice re-enqueues
  // itself until stop and never blocks; it skips its turn while the act
  // thread holds the planning gate for episode_end.
  const int threads = static_cast<int>(arch.planning_threads);
  // Make sure the planning arena gets its workers; several concurrent
  // real-time trials (run --jobs) then compete for cores, not for workers.
  // A slice chain never leaves its arena, so with fewer workers than the
  // live trials' chains a trial's planning starved until another trial
  // ended (episodes with 0 rollouts under --jobs 2 before this count).
  const PlanningWorkers workers(static_cast<size_t>(threads));
  // One slot is reserved for this thread, which only joins to start and stop
  // the slices; `threads` workers run them.
  tbb::task_arena arena(threads + 1, 1);
  arena.initialize();
  ArenaPinning pinning(arena, trial_cpus(ctx.config.architecture.cpus, ctx.trial));
  tbb::task_group slices;
  const uint64_t slice_ns = static_cast<uint64_t>(arch.planning_slice * 1e9);
  // Slice chains still alive. Each chain's last slice releases it; the final
  // acquire below orders every slice's last access to `slice` before its
  // destruction in a way TSan can see (it does not see inside libtbb).
  std::atomic<int> live_chains{threads};
  std::function<void(uint64_t)> slice = [&](uint64_t stream) {
    if (bg.stop.load()) {
      live_chains.fetch_sub(1, std::memory_order_release);
      return;
    }
    if (!bg.planning.enter()) {
      // The act thread is waiting to call episode_end; it reopens the gate
      // right after, and a slice that waited here would hold a worker.
      std::this_thread::yield();
      slices.run([&slice, stream] { slice(stream); });
      return;
    }
    std::string failure;
    try {
      thread_local std::vector<double> ps;
      thread_local std::vector<uint32_t> ph;
      bg.state.get(ps, ph);
      auto m = bg.model.get();
      tx::Rng rng(ctx.seed, 100 + stream);
      // Ends at the slice's deadline, or early on a stop or an episode end.
      auto should_stop = [](void* data) -> uint8_t {
        const auto* b = static_cast<const Background*>(data);
        return b->stop.load(std::memory_order_relaxed) || b->planning.closing() ? 1 : 0;
      };
      // Each chain has its own slot: its slices run one after the other.
      const uint32_t slot = kFirstPlanningSlot + static_cast<uint32_t>(stream % 1000003);
      const uint64_t now = ctx.session.now_ns();
      const uint64_t c0 = thread_cpu_ns();
      bg.rollouts +=
          ctx.planning.plan(m->c(), ps, ph, 0, now + slice_ns, now, rng, slot, slice_ns, should_stop, &bg);
      bg.background_cpu_ns.fetch_add(thread_cpu_ns() - c0, std::memory_order_relaxed);
    } catch (const std::exception& e) {
      failure = std::string("planning: ") + e.what();
    }
    bg.planning.leave();
    if (!failure.empty()) {
      bg.fail(failure);
      live_chains.fetch_sub(1, std::memory_order_release);
      return;
    }
    slices.run([&slice, stream] { slice(stream + 1000003); });
  };
  arena.execute([&] {
    for (int i = 0; i < threads; ++i) slices.run([&slice, i] { slice(static_cast<uint64_t>(i)); });
  });

  // The act thread (lines 27-41) is this one.
  const bool realtime_env = ctx.env.has_realtime();
  uint64_t tick = 0;
  uint32_t applied = 0;
  try {
    for (uint32_t ep = 0; ep < ctx.config.experiment.episodes && !bg.stop.load(); ++ep) {
      if (ctx.stopped()) break;
      EpisodeRecord rec;
      rec.trial = ctx.trial;
      rec.episode = ep;
      const auto t0 = std::chrono::steady_clock::now();
      const uint64_t cpu0 = thread_cpu_ns(), background0 = bg.background_cpu_ns.load();
      const uint64_t rollouts0 = bg.rollouts.load(), updates0 = bg.model_updates.load();
      if (ep > 0) ctx.reset_env(ep, s.data());
      visits.add(s);
      h.clear();
      bg.state.set(s, h);
      latencies.clear();
      if (realtime_env) {
        const CallScope w = ctx.watch(kActSlot, PluginCall::env_realtime_start);
        ctx.env.realtime_start();
      }
      auto next = std::chrono::steady_clock::now();
      bool cut = false;  // ended by the stop flag (or a failure): not an episode of the trial
      for (uint32_t step = 0; step < ctx.max_steps; ++step) {
        if (ctx.stopped() || bg.stop.load()) {
          cut = true;
          break;
        }
        ctx.at(ep, step);
        const auto a0 = std::chrono::steady_clock::now();
        const uint32_t a = ctx.choose(s, h);  // line 29-30
        const double latency_us = seconds_since(a0) * 1e6;
        latencies.push_back(latency_us);
        if (latency_us * 1e3 > static_cast<double>(period_ns)) ++rec.deadline_misses;
        tx::StepResult r;
        uint32_t taken = a;
        if (realtime_env) {
          // The world advances on its own clock; our action applies at its next tick.
          {
            const CallScope w = ctx.watch(kActSlot, PluginCall::env_realtime_submit);
            ctx.env.realtime_submit(a);
          }
          const uint64_t before = tick;
          bool ticked = false;
          // A world that stopped its clock answers at once with no tick; a
          // few empty answers in a row end the episode rather than spin.
          for (int empty = 0; !ticked && empty < 3 && !bg.stop.load(); ++empty) {
            const CallScope w = ctx.watch(kActSlot, PluginCall::env_realtime_wait, 10 * period_ns);
            ticked = ctx.env.realtime_wait(10 * period_ns, tick, s_next.data(), r, applied);
          }
          if (!ticked) {
            cut = bg.stop.load();
            break;
          }
          if (tick > before + 1) rec.deadline_misses += tick - before - 1;
          taken = applied;
        } else {
          r = ctx.step_env(a, s_next.data(), ep, step);  // line 31
        }
        if (realtime_env) ctx.check_step(r, s_next.data(), ep, step);
        rec.episode_return += r.reward;
        ++rec.steps;
        tx::Experience e{s, h, taken, s_next, r.reward, r.terminated};
        ctx.action_taken(rec, taken, s);
        ++ctx.trial_steps;  // real time measures no accuracy, but counts the trial's steps
        // The model as the model thread has it now (it may not have learned
        // every earlier experience yet).
        ctx.planning.observe(e, bg.model.get()->c());
        bg.updates.push(std::move(e));                                                    // line 33
        ctx.push_history(h, taken);                                                       // lines 34-37
        s.swap(s_next);                                                                   // line 38
        visits.add(s);
        bg.state.set(s, h);                                                               // line 39
        if (r.terminated || r.truncated) {
          rec.terminated = r.terminated;
          break;
        }
        if (!realtime_env) {
          next += std::chrono::nanoseconds(period_ns);
          std::this_thread::sleep_until(next);
        }
      }
      if (realtime_env) {
        const CallScope w = ctx.watch(kActSlot, PluginCall::env_realtime_stop);
        ctx.env.realtime_stop();
      }
      if (cut) break;
      // [single]: no slice may be inside plan(), where planners call the
      // explorer's planning_bonus.
      bg.planning.exclusive([&] { ctx.episode_end(rec); });
      const LatencySummary lat = summarize_latencies(latencies);
      rec.latency_median_us = lat.median_us;
      rec.latency_p99_us = lat.p99_us;
      rec.latency_max_us = lat.max_us;
      rec.rollouts = bg.rollouts.load() - rollouts0;
      rec.model_updates = bg.model_updates.load() - updates0;
      rec.wall_time_s = seconds_since(t0);
      rec.cpu_time_s =
          static_cast<double>(thread_cpu_ns() - cpu0 + (bg.background_cpu_ns.load() - background0)) * 1e-9;
      rec.peak_rss_mb = peak_rss_mb();
      rec.model_lag_max_ms = static_cast<double>(bg.model_lag_max_ns.exchange(0)) * 1e-6;
      visits.move_into(rec);
      result.episodes.push_back(rec);
      if (ctx.on_episode) ctx.on_episode(rec);
    }
    result.interrupted = result.episodes.size() < ctx.config.experiment.episodes;
  } catch (const std::exception& e) {
    bg.fail(e.what());
  }

  bg.request_stop();
  model_thread.join();
  arena.execute([&] { slices.wait(); });
  while (live_chains.load(std::memory_order_acquire) > 0) std::this_thread::yield();
  if (!bg.error.empty()) throw tx::Error(TX_ERR_INTERNAL, bg.error);
}

}  // namespace texplore::detail
