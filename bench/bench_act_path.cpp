// The act path of RTMBA (Alg. A.1 lines 29-30) under the load it meets:
// reading the planner's action values for the current state and taking the
// greedy action, while other threads run UCT rollouts on the same planner and
// a model thread copies the model, trains the copy on new experiences and
// calls UCT-RESET (model_changed) after each swap, as RTMBA's model thread
// does. Each act call is timed on its own; the counters report the median,
// p99 and max over all calls (Google Benchmark's own time is the mean).
//
//   build/bin/bench_act_path --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "mountain_car_fixture.hpp"

namespace {

void BM_ActWhileLearningAndPlanning(benchmark::State& state) {
  txbench::Fixture& f = txbench::fixture();
  f.reset_planner();
  const int planners = static_cast<int>(state.range(0));
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> swaps{0}, rollouts{0};
  std::vector<std::thread> background;
  for (int i = 0; i < planners; ++i)
    background.emplace_back([&, i] {
      tx::Rng rng(100 + static_cast<uint64_t>(i));
      while (!stop.load(std::memory_order_relaxed))
        rollouts += tx::PlannerRef(f.planner).plan(f.model.c(), nullptr, f.start.data(), nullptr, 0, 10, 0, rng);
    });
  background.emplace_back([&] {  // the model thread: copy, update, reset
    tx::Rng rng(9);
    const uint32_t na = f.spec->spec().num_actions();
    while (!stop.load(std::memory_order_relaxed)) {
      tx::Object copy = f.model;  // RTMBA trains a copy, then swaps it in
      std::vector<tx::Experience> batch;
      for (int k = 0; k < 10; ++k) {
        tx::Experience x;
        x.state = {rng.uniform(-1.2, 0.5), rng.uniform(-0.07, 0.07)};
        x.action = rng.index(na);
        x.next_state = {x.state[0] + x.state[1], x.state[1]};
        x.reward = -1;
        x.terminal = false;
        batch.push_back(x);
      }
      tx::ModelRef(copy).update(batch);
      tx::PlannerRef(f.planner).model_changed();
      ++swaps;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });

  std::vector<double> latency_ns;
  latency_ns.reserve(1 << 20);
  std::vector<double> q(f.spec->spec().num_actions());
  tx::Rng tie(1);
  uint64_t chosen = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    tx::PlannerRef(f.planner).action_values(f.start.data(), nullptr, 0, q.data());
    chosen += tx::argmax_random_tie(q.data(), static_cast<uint32_t>(q.size()), tie);
    latency_ns.push_back(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count());
  }
  stop.store(true);
  for (auto& t : background) t.join();
  benchmark::DoNotOptimize(chosen);
  std::sort(latency_ns.begin(), latency_ns.end());
  auto at = [&](double p) { return latency_ns[static_cast<size_t>(p * static_cast<double>(latency_ns.size() - 1))]; };
  state.counters["median_ns"] = at(0.5);
  state.counters["p99_ns"] = at(0.99);
  state.counters["max_ns"] = latency_ns.back();
  state.counters["model_swaps"] = static_cast<double>(swaps.load());
  state.counters["rollouts"] = static_cast<double>(rollouts.load());
}

}  // namespace

// Argument: planning threads beside the model thread. Act calls are spaced
// as the benchmark loop runs them (back to back), which is harsher than a
// 100 Hz loop: more calls meet a lock held by a rollout or a reset.
BENCHMARK(BM_ActWhileLearningAndPlanning)->Arg(1)->Arg(2)->UseRealTime()->MinTime(3.0);
BENCHMARK_MAIN();
