// UCT(λ) rollouts per second on Mountain Car with a trained texplore_model
// (random forest of M5 trees when m5_tree is built, else of C4.5 trees), on 1
// and 2 threads sharing one planner, as RTMBA's planning threads do.
//
//   build/bin/bench_uct --benchmark_counters_tabular=true
//
// items_per_second is rollouts per second over all threads.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mountain_car_fixture.hpp"

namespace {

void BM_UctRollouts(benchmark::State& state) {
  txbench::Fixture& f = txbench::fixture();
  if (state.thread_index() == 0) f.reset_planner();
  tx::Rng rng(1000 + static_cast<uint64_t>(state.thread_index()));
  const uint64_t batch = 10;
  uint64_t rollouts = 0;
  for (auto _ : state) {
    rollouts += tx::PlannerRef(f.planner).plan(f.model.c(), nullptr, f.start.data(), nullptr, 0,
                                               batch, 0, rng);
  }
  state.SetItemsProcessed(static_cast<int64_t>(rollouts));
  state.SetLabel("mountain_car, texplore_model(random_forest of " + f.learner + ")");
}

}  // namespace

BENCHMARK(BM_UctRollouts)->Threads(1)->Threads(2)->UseRealTime()->MinTime(2.0);
BENCHMARK_MAIN();
