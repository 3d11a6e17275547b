// Cost of the supervised learners TEXPLORE plans with (book Alg. A.4): a
// random forest of 5 trees over 7 inputs (4 state features, the action and
// 2 history actions, as in the car experiments, §5.1.1 k = 2), trained on
// 1000 examples. Planning queries the forest thousands of times per step
// (sample), model learning updates a copy (copy + update).
//
//   build/bin/bench_learners [--benchmark_filter=Sample]
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kInputs = 7;
constexpr uint32_t kExamples = 1000;
constexpr uint32_t kQueries = 4096;

texplore::Runtime& runtime() {
  static texplore::Runtime rt;
  return rt;
}

struct Data {
  std::vector<double> x, y;
  uint32_t size() const { return static_cast<uint32_t>(y.size()); }
  const double* row(uint32_t i) const { return x.data() + static_cast<size_t>(i) * kInputs; }
};

// Discrete: features on a 0..19 grid, 5 actions; the output is the change of
// feature 0 (move +1 / -1 unless at a wall, else 0), 10% random outcomes.
// Continuous: features in [0, 1); the output is linear in the features with
// an action-dependent slope, plus noise.
Data make_data(uint32_t n, bool continuous, uint64_t seed) {
  tx::Rng rng(seed);
  Data d;
  for (uint32_t i = 0; i < n; ++i) {
    double row[kInputs];
    for (int j = 0; j < 4; ++j)
      row[j] = continuous ? rng.uniform() : static_cast<double>(rng.uniform_int(0, 19));
    for (int j = 4; j < 7; ++j) row[j] = static_cast<double>(rng.uniform_int(0, 4));
    const int a = static_cast<int>(row[4]);
    double y;
    if (continuous) {
      y = (a - 2) * 0.1 * row[0] + 0.05 * row[1] + rng.normal(0, 0.01);
    } else {
      y = a == 0 ? (row[0] < 19 ? 1 : 0) : a == 1 ? (row[0] > 0 ? -1 : 0) : 0;
      if (rng.bernoulli(0.1)) y = static_cast<double>(rng.uniform_int(-1, 1));
    }
    d.x.insert(d.x.end(), row, row + kInputs);
    d.y.push_back(y);
  }
  return d;
}

tx::Object make_learner(const std::string& name, const std::string& yaml, uint64_t seed = 1) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = seed;
  for (uint32_t j = 0; j < kInputs; ++j) req.inputs.push_back({"in" + std::to_string(j), 0, 19, false});
  return runtime().create(TX_KIND_LEARNER, name, req);
}

const char* forest_yaml(bool m5) { return m5 ? "{tree: m5_tree}" : "{}"; }

// A forest trained incrementally (one example per update) on 1000 examples.
tx::Object trained_forest(bool m5) {
  tx::Object f = make_learner("random_forest", forest_yaml(m5));
  const Data d = make_data(kExamples, m5, 7);
  tx::LearnerRef l(f);
  for (uint32_t i = 0; i < d.size(); ++i) l.update(d.row(i), &d.y[i], 1);
  return f;
}

const tx::Object& forest(bool m5) {
  static const tx::Object forests[2] = {trained_forest(false), trained_forest(true)};
  return forests[m5 ? 1 : 0];
}

// Inputs drawn like the training data, so queries land in every leaf.
const Data& queries(bool m5) {
  static const Data discrete = make_data(kQueries, false, 99), continuous = make_data(kQueries, true, 99);
  return m5 ? continuous : discrete;
}

void BM_ForestSample(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const tx::LearnerRef l(forest(m5));
  const Data& q = queries(m5);
  tx::Rng rng(3);
  uint32_t i = 0;
  double v = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(l.sample(q.row(i), rng, v));
    benchmark::DoNotOptimize(v);
    i = (i + 1) & (kQueries - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(m5 ? "m5_tree members" : "c45_tree members");
}
BENCHMARK(BM_ForestSample)->Arg(0)->Arg(1);

void BM_ForestPredict(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const tx::LearnerRef l(forest(m5));
  const Data& q = queries(m5);
  std::vector<tx_outcome> d;
  uint32_t i = 0;
  for (auto _ : state) {
    l.predict(q.row(i), d);
    benchmark::DoNotOptimize(d.data());
    i = (i + 1) & (kQueries - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(m5 ? "m5_tree members, Eq. 16 average" : "c45_tree members, Eq. 16 average");
}
BENCHMARK(BM_ForestPredict)->Arg(0)->Arg(1);

void BM_TreeSample(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  static tx::Object trees[2] = {tx::Object(), tx::Object()};
  if (!trees[m5].valid()) {
    trees[m5] = make_learner(m5 ? "m5_tree" : "c45_tree", "{}");
    const Data d = make_data(kExamples, m5, 7);
    tx::LearnerRef(trees[m5]).update(d.x.data(), d.y.data(), d.size());
  }
  const tx::LearnerRef l(trees[m5]);
  const Data& q = queries(m5);
  tx::Rng rng(3);
  uint32_t i = 0;
  double v = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(l.sample(q.row(i), rng, v));
    benchmark::DoNotOptimize(v);
    i = (i + 1) & (kQueries - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(m5 ? "single m5_tree" : "single c45_tree");
}
BENCHMARK(BM_TreeSample)->Arg(0)->Arg(1);

// One more example into a forest holding ~1000 (it grows by one per
// iteration, so the iteration count is fixed).
void BM_ForestUpdateOne(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  tx::Object f = trained_forest(m5);
  const tx::LearnerRef l(f);
  const Data extra = make_data(2000, m5, 11);
  uint32_t i = 0;
  for (auto _ : state) {
    l.update(extra.row(i), &extra.y[i], 1);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(m5 ? "m5_tree members" : "c45_tree members");
}
BENCHMARK(BM_ForestUpdateOne)->Arg(0)->Arg(1)->Iterations(500)->Unit(benchmark::kMicrosecond);

// Training a fresh forest on 1000 examples, one update per example.
void BM_ForestIncrementalBuild(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const Data d = make_data(kExamples, m5, 7);
  for (auto _ : state) {
    tx::Object f = make_learner("random_forest", forest_yaml(m5));
    const tx::LearnerRef l(f);
    for (uint32_t i = 0; i < d.size(); ++i) l.update(d.row(i), &d.y[i], 1);
  }
  state.SetItemsProcessed(state.iterations() * kExamples);
  state.SetLabel(m5 ? "m5_tree members" : "c45_tree members");
}
BENCHMARK(BM_ForestIncrementalBuild)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

// The same with 4000 examples: the size the forests reach in the longer
// experiments (e.g. Cart-Pole), where the trees' split searches dominate.
void BM_ForestIncrementalBuild4k(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const Data d = make_data(4000, m5, 7);
  for (auto _ : state) {
    tx::Object f = make_learner("random_forest", forest_yaml(m5));
    const tx::LearnerRef l(f);
    for (uint32_t i = 0; i < d.size(); ++i) l.update(d.row(i), &d.y[i], 1);
  }
  state.SetItemsProcessed(state.iterations() * d.size());
  state.SetLabel(m5 ? "m5_tree members" : "c45_tree members");
}
BENCHMARK(BM_ForestIncrementalBuild4k)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// RTMBA's model learning thread copies the model before updating it (Alg. A.1 line 15).
void BM_ForestCopy(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const tx::Object& original = forest(m5);
  for (auto _ : state) {
    tx::Object copy = original;
    benchmark::DoNotOptimize(copy.c());
  }
  state.SetLabel(m5 ? "m5_tree members" : "c45_tree members");
}
BENCHMARK(BM_ForestCopy)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
