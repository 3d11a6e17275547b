// Cost of the supervised learners TEXPLORE plans with (book Alg. A.4): a
// random forest of 5 trees over 7 inputs (4 state features, the action and
// 2 history actions, as in the car experiments, §5.1.1 k = 2), trained on
// 1000 examples. Planning queries the forest thousands of times per step
// (sample), model learning updates a copy (copy + update).
//
//   build/bin/bench_learners [--benchmark_filter=Sample]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// One more example into a forest that already holds state.range(1)
// examples (built in one batch update, which by the trees' invariant is the
// tree incremental updates give in exact mode), for the growth the issue
// bounds: the cost at 50,000 against the cost at 1,000. state.range(2)
// chooses the members' split_recheck (0 = exact, the book's check at every
// example; otherwise the relative growth between checks).
void BM_ForestUpdateAt(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const uint32_t held = static_cast<uint32_t>(state.range(1));
  const double recheck = static_cast<double>(state.range(2)) / 100.0;
  const std::string member = m5 ? "m5_tree" : "c45_tree";
  const std::string yaml = recheck > 0 ? "{tree: {name: " + member + ", params: {split_recheck: " +
                                             std::to_string(recheck) + "}}}"
                                       : "{tree: " + member + "}";
  tx::Object f = make_learner("random_forest", yaml);
  const tx::LearnerRef l(f);
  const Data d = make_data(held, m5, 7);
  l.update(d.x.data(), d.y.data(), d.size());
  const Data extra = make_data(4096, m5, 11);
  uint32_t i = 0;
  for (auto _ : state) {
    l.update(extra.row(i), &extra.y[i], 1);
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(m5 ? "m5_tree" : "c45_tree") + " members, " + std::to_string(held) +
                 " held, " + (recheck > 0 ? "split_recheck " + std::to_string(recheck) : std::string("exact")));
}
// Each size runs at least one full round of checks: a lazy node re-checks
// after its examples grew by split_recheck, so the root of a tree holding N
// checks once per split_recheck * N updates.
const bool registered_update_at = [] {
  for (int m5 : {0, 1})
    for (int held : {1000, 50000})
      for (int recheck : {0, 10}) {
        const int64_t iterations = recheck == 0 ? 200 : std::max<int64_t>(200, held * recheck / 100 * 6 / 5);
        benchmark::RegisterBenchmark("BM_ForestUpdateAt", BM_ForestUpdateAt)
            ->Args({m5, held, recheck})
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
      }
  return true;
}();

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

// What split_recheck costs in accuracy: one learner trained one example at a
// time on 4000 examples, exact (split_recheck 0) and lazy (0.1), scored on
// 4096 held-out examples of the same distribution. The error is the mean
// probability the prediction puts on outcomes other than the held-out one
// (C4.5: 10% of the outputs are random, so 0.1 is near the floor) or the
// root mean squared error (M5; the noise's sd is 0.01). state.range(1) = 1
// feeds the examples sorted by input 0, as a trajectory that sweeps the
// state space would, the hard case for a tree that checks its splits
// rarely: early splits see only part of the range. Counters: exact, lazy
// and lazy / exact - 1 (the bound: within 1%).
constexpr uint64_t kAccuracyRepeats = 10;  // data sets (and learner seeds) averaged

double heldout_error(const tx::LearnerRef& l, const Data& q, bool m5) {
  std::vector<tx_outcome> d;
  double sum = 0;
  for (uint32_t i = 0; i < q.size(); ++i) {
    l.predict(q.row(i), d);
    if (m5) {
      const double e = (d.empty() ? 0.0 : d[0].value) - q.y[i];
      sum += e * e;
    } else {
      double right = 0;
      for (const auto& o : d)
        if (o.value == q.y[i]) right += o.probability;
      sum += 1.0 - right;
    }
  }
  return m5 ? std::sqrt(sum / q.size()) : sum / q.size();
}

void BM_RecheckAccuracy(benchmark::State& state) {
  const bool m5 = state.range(0) != 0;
  const bool sweep = state.range(1) != 0;
  const bool forest = state.range(2) != 0;
  const std::string member = m5 ? "m5_tree" : "c45_tree";
  const char* g = std::getenv("TEXPLORE_BENCH_RECHECK");
  const std::string lazy_params = std::string("{split_recheck: ") + (g ? g : "0.1") + "}";
  double err[2] = {0, 0};
  std::vector<double> ratio;  // per data set: lazy / exact - 1
  for (auto _ : state) {
    for (uint64_t rep = 0; rep < kAccuracyRepeats; ++rep) {
      Data d = make_data(4000, m5, 7 + rep);
      if (sweep) {
        std::vector<uint32_t> order(d.size());
        for (uint32_t i = 0; i < d.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](uint32_t a, uint32_t b) { return d.row(a)[0] < d.row(b)[0]; });
        Data s;
        for (uint32_t i : order) {
          s.x.insert(s.x.end(), d.row(i), d.row(i) + kInputs);
          s.y.push_back(d.y[i]);
        }
        d = s;
      }
      const Data q = make_data(kQueries, m5, 99 + rep);
      double e[2];
      for (int lazy = 0; lazy < 2; ++lazy) {
        const std::string params = lazy ? lazy_params : "{}";
        tx::Object l = forest ? make_learner("random_forest", "{tree: {name: " + member + ", params: " + params + "}}", 1 + rep)
                              : make_learner(member, params, 1 + rep);
        const tx::LearnerRef ref(l);
        for (uint32_t i = 0; i < d.size(); ++i) ref.update(d.row(i), &d.y[i], 1);
        e[lazy] = heldout_error(ref, q, m5);
        err[lazy] += e[lazy] / kAccuracyRepeats;
      }
      ratio.push_back(e[1] / e[0] - 1.0);
    }
  }
  state.counters["exact"] = err[0];
  state.counters["lazy"] = err[1];
  // The paired relative difference, its mean and a 95% t interval.
  double mean = 0, var = 0;
  for (double r : ratio) mean += r / ratio.size();
  for (double r : ratio) var += (r - mean) * (r - mean) / (ratio.size() - 1);
  state.counters["rel_diff"] = mean;
  state.counters["rel_diff_ci95"] = 2.262 * std::sqrt(var / ratio.size());  // t(0.975, 9)
  state.SetLabel(std::string(forest ? "forest of " : "single ") + member + ", " + lazy_params +
                 (sweep ? ", examples sorted by input 0" : ", examples in random order"));
}
BENCHMARK(BM_RecheckAccuracy)
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
