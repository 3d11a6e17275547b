// UCT(λ) rollouts per second on Mountain Car with a trained texplore_model
// (random forest of M5 trees when m5_tree is built, else of C4.5 trees), on 1
// and 2 threads sharing one planner, as RTMBA's planning threads do.
//
//   build/bin/bench_uct --benchmark_counters_tabular=true
//
// items_per_second is rollouts per second over all threads; ns_per_step is
// the wall time of one simulated step on one thread (a rollout runs up to
// max_depth = 200 steps, fewer when the model predicts the goal), counted by
// a wrapper around the model's sample function (an extra indirect call per
// step, ~1 ns, included in the figure).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mountain_car_fixture.hpp"

namespace {

// The model as the planner sees it, with its sample() counted per thread.
alignas(128) const tx_model_vtable* g_model_vtable = nullptr;
thread_local uint64_t t_steps = 0;

tx_status counted_sample(const void* self, const double* state, const uint32_t* history,
                         uint32_t history_length, uint32_t action, tx_rng* rng, double* next_state,
                         tx_model_sample* out, uint8_t* known, tx_error* err) {
  ++t_steps;
  return g_model_vtable->sample(self, state, history, history_length, action, rng, next_state, out,
                                known, err);
}

struct alignas(128) CountedModel {
  tx_model_vtable vtable{};
  tx_object object{};
  explicit CountedModel(const tx_object* model) {
    g_model_vtable = static_cast<const tx_model_vtable*>(model->vtable);
    std::memcpy(&vtable, g_model_vtable, std::min<size_t>(sizeof vtable, g_model_vtable->struct_size));
    vtable.struct_size = static_cast<uint32_t>(std::min<size_t>(sizeof vtable, g_model_vtable->struct_size));
    vtable.sample = counted_sample;
    object = *model;
    object.vtable = &vtable;
  }
};

void BM_UctRollouts(benchmark::State& state) {
  txbench::Fixture& f = txbench::fixture();
  if (state.thread_index() == 0) f.reset_planner();
  static CountedModel counted(f.model.c());
  tx::Rng rng(1000 + static_cast<uint64_t>(state.thread_index()));
  const uint64_t batch = 10;
  uint64_t rollouts = 0;
  t_steps = 0;
  for (auto _ : state) {
    rollouts += tx::PlannerRef(f.planner).plan(&counted.object, nullptr, f.start.data(), nullptr, 0,
                                               batch, 0, rng);
  }
  state.SetItemsProcessed(static_cast<int64_t>(rollouts));
  // Averaged over the threads: each thread's wall time per step.
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(t_steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert |
                                        benchmark::Counter::kAvgThreads);
  state.counters["steps_per_rollout"] = benchmark::Counter(
      rollouts ? static_cast<double>(t_steps) / static_cast<double>(rollouts) : 0.0,
      benchmark::Counter::kAvgThreads);
  state.SetLabel("mountain_car, texplore_model(random_forest of " + f.learner + ")");
}

}  // namespace

BENCHMARK(BM_UctRollouts)->Threads(1)->Threads(2)->UseRealTime()->MinTime(2.0);
BENCHMARK_MAIN();
