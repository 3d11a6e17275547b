// Tests of the knn_learner plugin: the SDK's conformance suite (what every
// learner must satisfy), the learner inside the built-in texplore_model and
// random_forest, and the behaviour its description promises. The plugin is
// loaded through the real ABI, as the host loads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "knn_inspect.h"
#include "texplore/conformance.hpp"

TEXPLORE_LEARNER_CONFORMANCE(KnnConformance, "knn_learner", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(KnnCategoricalReservoirConformance, "knn_learner",
                             "{k: 3, integer_inputs: categorical, eviction: random, max_examples: 120}", 3);
// As random_forest's member (the forest passes feature_drop to each one).
TEXPLORE_LEARNER_CONFORMANCE(ForestOfKnnConformance, "random_forest",
                             "{tree: knn_learner, trees: 3, feature_drop: 0.2}", 3);
// As every learner of TEXPLORE's factored model, on a built-in continuous task.
TEXPLORE_MODEL_CONFORMANCE(TexploreModelOfKnn, "texplore_model", "{learner: knn_learner}",
                           "mountain_car", "{}", 0);

namespace {

using texplore::conformance::Recipe;

tx::Feature real_input(const std::string& name, double min, double max) { return {name, min, max, false}; }
tx::Feature int_input(const std::string& name, double min, double max) { return {name, min, max, true}; }

tx::Object make(const std::string& yaml, const std::vector<tx::Feature>& inputs, uint64_t seed = 1) {
  Recipe r;
  r.name = "knn_learner";
  r.params_yaml = yaml;
  r.seed = seed;
  r.inputs = inputs;
  return texplore::conformance::create(TX_KIND_LEARNER, r);
}

const knn_inspect_ext& inspect(const tx::Object& learner) {
  const auto* ext = static_cast<const knn_inspect_ext*>(learner.extension(KNN_INSPECT_EXT));
  if (ext == nullptr) throw tx::Error(TX_ERR_UNSUPPORTED, "knn_learner offers no " KNN_INSPECT_EXT);
  return *ext;
}

std::vector<tx_outcome> predict(const tx::Object& learner, const std::vector<double>& input) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(learner).predict(input.data(), d);
  return d;
}

void train(const tx::Object& learner, const std::vector<std::vector<double>>& xs, const std::vector<double>& ys) {
  std::vector<double> flat;
  for (const auto& x : xs) flat.insert(flat.end(), x.begin(), x.end());
  tx::LearnerRef(learner).update(flat.data(), ys.data(), static_cast<uint32_t>(ys.size()));
}

// {value: probability}, for comparisons that read like the data set.
std::map<double, double> as_map(const std::vector<tx_outcome>& d) {
  std::map<double, double> m;
  for (const auto& o : d) m[o.value] += o.probability;
  return m;
}

void expect_distribution(const std::vector<tx_outcome>& got, const std::map<double, double>& want) {
  ASSERT_EQ(got.size(), want.size()) << "outcome count";
  for (const auto& o : got) {
    ASSERT_TRUE(want.count(o.value)) << "unexpected value " << o.value;
    EXPECT_NEAR(o.probability, want.at(o.value), 1e-12) << "value " << o.value;
  }
}

// Ten examples y = 10 x, x = 0..9, on one continuous input with range
// [0, 16] (a power of two, so the scaled distances below are exact and ties
// really tie).
tx::Object line_learner(uint32_t k) {
  tx::Object l = make("{k: " + std::to_string(k) + "}", {real_input("x", 0, 16)});
  std::vector<std::vector<double>> xs;
  std::vector<double> ys;
  for (int x = 0; x < 10; ++x) xs.push_back({double(x)}), ys.push_back(10.0 * x);
  train(l, xs, ys);
  return l;
}

TEST(KnnLearner, PredictsItsExactNeighbours) {
  const tx::Object l = line_learner(3);
  // 4.4: nearest 4, 5, 3.
  expect_distribution(predict(l, {4.4}), {{30, 1.0 / 3}, {40, 1.0 / 3}, {50, 1.0 / 3}});
  // 4.5: 4 and 5 are closer than the k-th distance; 3 and 6 tie at it and
  // share the one neighbour's weight left.
  expect_distribution(predict(l, {4.5}), {{30, 1.0 / 6}, {40, 1.0 / 3}, {50, 1.0 / 3}, {60, 1.0 / 6}});
  // Beyond the data: the three largest.
  expect_distribution(predict(l, {25.0}), {{70, 1.0 / 3}, {80, 1.0 / 3}, {90, 1.0 / 3}});
}

TEST(KnnLearner, KSetsHowManyNeighboursCount) {
  expect_distribution(predict(line_learner(1), {2.2}), {{20, 1.0}});
  expect_distribution(predict(line_learner(2), {2.2}), {{20, 0.5}, {30, 0.5}});
  std::map<double, double> all;
  for (int x = 0; x < 10; ++x) all[10.0 * x] = 0.1;
  expect_distribution(predict(line_learner(10), {2.2}), all);
  // k larger than the memory holds so far: every stored example, equally.
  const tx::Object big = make("{k: 50}", {real_input("x", 0, 10)});
  train(big, {{1}, {2}}, {5, 7});
  expect_distribution(predict(big, {9}), {{5, 0.5}, {7, 0.5}});
}

TEST(KnnLearner, MergesEqualOutputs) {
  const tx::Object l = make("{k: 4}", {real_input("x", 0, 10)});
  train(l, {{1}, {2}, {3}, {4}, {9}}, {7, 7, 8, 7, 100});
  expect_distribution(predict(l, {2.5}), {{7, 0.75}, {8, 0.25}});
}

TEST(KnnLearner, AnswerDoesNotDependOnArrivalOrder) {
  // Many ties: integer inputs with categorical comparison.
  const std::vector<tx::Feature> inputs = {int_input("a", 0, 3), int_input("b", 0, 3)};
  std::vector<std::vector<double>> xs;
  std::vector<double> ys;
  for (int i = 0; i < 16; ++i) xs.push_back({double(i % 4), double(i / 4)}), ys.push_back(i % 5);
  const tx::Object forward = make("{k: 3, integer_inputs: categorical}", inputs);
  train(forward, xs, ys);
  std::reverse(xs.begin(), xs.end());
  std::reverse(ys.begin(), ys.end());
  const tx::Object backward = make("{k: 3, integer_inputs: categorical}", inputs);
  train(backward, xs, ys);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const auto f = predict(forward, {double(a), double(b)}), r = predict(backward, {double(a), double(b)});
      ASSERT_EQ(f.size(), r.size());
      for (size_t i = 0; i < f.size(); ++i) {
        EXPECT_EQ(f[i].value, r[i].value);
        EXPECT_EQ(f[i].probability, r[i].probability) << "bit-identical, not merely close";
      }
    }
}

TEST(KnnLearner, DividesEachInputByItsRange) {
  // A differs from the query by half of input 0's range, B by a tenth of
  // input 1's: B is nearer although its raw difference is 20 times larger.
  const tx::Object l = make("{k: 1}", {real_input("small", 0, 1), real_input("large", 0, 100)});
  train(l, {{0.5, 50}, {0.0, 60}}, {1, 2});  // A, B
  expect_distribution(predict(l, {0.0, 50}), {{2, 1.0}});
}

TEST(KnnLearner, IntegerInputsOrdinalOrCategorical) {
  const std::vector<tx::Feature> inputs = {int_input("cell", 0, 9)};
  const tx::Object ordinal = make("{k: 1}", inputs);
  const tx::Object categorical = make("{k: 1, integer_inputs: categorical}", inputs);
  for (const tx::Object* l : {&ordinal, &categorical}) train(*l, {{2}, {9}}, {20, 90});
  expect_distribution(predict(ordinal, {3}), {{20, 1.0}});  // 2 is nearer
  // Categorical: 2 and 9 both differ from 3, so they tie.
  expect_distribution(predict(categorical, {3}), {{20, 0.5}, {90, 0.5}});
  expect_distribution(predict(categorical, {9}), {{90, 1.0}});
}

TEST(KnnLearner, SamplesWithThePredictedWeights) {
  const tx::Object l = line_learner(3);
  const auto want = as_map(predict(l, {4.5}));
  std::map<double, double> freq;
  tx::Rng rng(11);
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    double v = 0;
    ASSERT_TRUE(tx::LearnerRef(l).sample(std::vector<double>{4.5}.data(), rng, v));
    freq[v] += 1.0 / n;
  }
  ASSERT_EQ(freq.size(), want.size());
  // Binomial sd <= 0.0025 at n = 40000; 0.015 is six of them.
  for (const auto& [value, p] : want) EXPECT_NEAR(freq[value], p, 0.015) << "value " << value;
}

TEST(KnnLearner, OldestEvictionKeepsTheNewest) {
  const tx::Object l = make("{k: 3, max_examples: 3}", {real_input("x", 0, 1)});
  train(l, {{0.5}, {0.5}, {0.5}, {0.5}, {0.5}}, {1, 2, 3, 4, 5});
  EXPECT_EQ(inspect(l).stored_examples(l.c()->instance), 3u);
  EXPECT_EQ(inspect(l).examples_seen(l.c()->instance), 5u);
  expect_distribution(predict(l, {0.5}), {{3, 1.0 / 3}, {4, 1.0 / 3}, {5, 1.0 / 3}});
  train(l, {{0.5}}, {6});  // one at a time, as the sequential architecture trains
  expect_distribution(predict(l, {0.5}), {{4, 1.0 / 3}, {5, 1.0 / 3}, {6, 1.0 / 3}});
}

// The outputs the memory holds, read through a prediction in which every
// stored example ties (equal inputs, k = the memory size).
std::vector<double> kept_outputs(const std::string& eviction, uint64_t seed) {
  const tx::Object l = make("{k: 50, max_examples: 50, eviction: " + eviction + "}", {real_input("x", 0, 1)}, seed);
  std::vector<std::vector<double>> xs(1000, std::vector<double>{0.5});
  std::vector<double> ys(1000);
  for (int i = 0; i < 1000; ++i) ys[i] = i;
  train(l, xs, ys);
  EXPECT_EQ(inspect(l).stored_examples(l.c()->instance), 50u);
  std::vector<double> kept;
  for (const auto& o : predict(l, {0.5})) {
    EXPECT_NEAR(o.probability, 0.02, 1e-12) << "distinct outputs, one example each";
    kept.push_back(o.value);
  }
  return kept;
}

TEST(KnnLearner, RandomEvictionKeepsAUniformSampleOfEverythingSeen) {
  std::vector<double> newest;
  for (int i = 950; i < 1000; ++i) newest.push_back(i);
  EXPECT_EQ(kept_outputs("oldest", 1), newest);
  const std::vector<double> a = kept_outputs("random", 1);
  ASSERT_EQ(a.size(), 50u);
  EXPECT_EQ(kept_outputs("random", 1), a) << "the reservoir's draws come from the learner's seed";
  EXPECT_NE(kept_outputs("random", 2), a) << "another seed, another sample";
  double mean = 0;
  int early = 0;
  for (double v : a) mean += v / 50, early += v < 500;
  // A uniform sample of 0..999: mean 499.5 with sd 41; 200 is about five sd.
  EXPECT_NEAR(mean, 499.5, 200);
  EXPECT_GT(early, 5) << "the first half of the stream is still represented";
}

std::vector<uint8_t> mask_of(const tx::Object& l, uint32_t n) {
  std::vector<uint8_t> m;
  for (uint32_t j = 0; j < n; ++j) m.push_back(inspect(l).uses_input(l.c()->instance, j));
  return m;
}

TEST(KnnLearner, FeatureDropIsDrawnOncePerSeed) {
  std::vector<tx::Feature> inputs;
  for (int j = 0; j < 6; ++j) inputs.push_back(real_input("x" + std::to_string(j), 0, 1));
  std::set<std::vector<uint8_t>> masks;
  int dropped = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const auto m = mask_of(make("{feature_drop: 0.5}", inputs, seed), 6);
    EXPECT_EQ(mask_of(make("{feature_drop: 0.5}", inputs, seed), 6), m) << "seed " << seed;
    EXPECT_GE(std::count(m.begin(), m.end(), 1), 1) << "at least one input stays, seed " << seed;
    dropped += static_cast<int>(std::count(m.begin(), m.end(), 0));
    masks.insert(m);
  }
  EXPECT_GT(masks.size(), 10u) << "different seeds draw different subsets";
  // 240 Bernoulli(0.5) draws (a few re-kept): mean 120, sd 8.
  EXPECT_NEAR(dropped, 120, 40);
  EXPECT_EQ(mask_of(make("{feature_drop: 0}", inputs, 3), 6), std::vector<uint8_t>(6, 1));
  const auto one = mask_of(make("{feature_drop: 1}", inputs, 3), 6);
  EXPECT_EQ(std::count(one.begin(), one.end(), 1), 1) << "every input dropped: one chosen stays";
  const tx::Object plain = make("{}", inputs);
  EXPECT_EQ(inspect(plain).uses_input(plain.c()->instance, 6), 0) << "an index out of range";
}

TEST(KnnLearner, ADroppedInputDoesNotCount) {
  const std::vector<tx::Feature> inputs = {real_input("signal", 0, 9), real_input("other", 0, 9)};
  // Find a seed whose draw keeps only `other` (feature_drop 0.5: a quarter of them).
  for (uint64_t seed = 1; seed < 200; ++seed) {
    const tx::Object l = make("{k: 1, feature_drop: 0.5}", inputs, seed);
    if (mask_of(l, 2) != std::vector<uint8_t>{0, 1}) continue;
    train(l, {{0, 3}, {9, 5}}, {0, 9});  // y = signal
    expect_distribution(predict(l, {9, 3}), {{0, 1.0}});  // nearest by `other` alone
    return;
  }
  FAIL() << "no seed in 1..199 dropped exactly the first of two inputs";
}

TEST(KnnLearner, DeclaresItsIdAndFeatureDrop) {
  const texplore::PluginInfo* info = texplore::conformance::require_plugin(TX_KIND_LEARNER, "knn_learner");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->id, "com.example.learner.knn_learner");
  const auto has = [&](const char* f) {
    return std::find(info->features.begin(), info->features.end(), f) != info->features.end();
  };
  EXPECT_TRUE(has(TX_FEATURE_LEARNER_FEATURE_DROP)) << "inferred from its real feature_drop parameter";
  EXPECT_FALSE(has(TX_FEATURE_LEARNER_ENSEMBLE)) << "it overrides neither num_members nor predict_member";
  EXPECT_FALSE(tx::LearnerRef(make("{}", {real_input("x", 0, 1)})).is_ensemble());
  EXPECT_EQ(make("{}", {real_input("x", 0, 1)}).extension("com.example.no_such_extension"), nullptr);
}

TEST(KnnLearner, ForestMembersSeeDifferentInputs) {
  // random_forest passes feature_drop=0.5 to each of 8 knn members; members
  // that kept different inputs disagree where the inputs disagree.
  Recipe r;
  r.name = "random_forest";
  r.params_yaml = "{tree: {name: knn_learner, params: {k: 1}}, trees: 8, sample_prob: 1, feature_drop: 0.5}";
  r.inputs = {real_input("a", 0, 1), real_input("b", 0, 1)};
  const tx::Object forest = texplore::conformance::create(TX_KIND_LEARNER, r);
  train(forest, {{0, 1}, {1, 0}}, {10, 20});
  const tx::LearnerRef f(forest);
  ASSERT_EQ(f.members(), 8u);
  // At (0, 0.4): both inputs and a alone find (0, 1), b alone finds (1, 0).
  std::set<double> answers;
  std::vector<tx_outcome> d;
  for (uint32_t m = 0; m < 8; ++m) {
    f.predict_member(m, std::vector<double>{0, 0.4}.data(), d);
    ASSERT_EQ(d.size(), 1u) << "k = 1 and no ties";
    answers.insert(d[0].value);
  }
  EXPECT_EQ(answers, (std::set<double>{10, 20})) << "some members use b alone, others do not";
}

TEST(KnnLearner, RefusesKBeyondItsMemory) {
  try {
    make("{k: 10, max_examples: 5}", {real_input("x", 0, 1)});
    FAIL() << "accepted k = 10 with max_examples = 5";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER);
    EXPECT_NE(std::string(e.what()).find(" k: k = 10"), std::string::npos) << "names the key: " << e.what();
    EXPECT_NE(std::string(e.what()).find("max_examples = 5"), std::string::npos) << e.what();
  }
}

TEST(KnnLearner, RefusesNonFiniteDataAndKeepsItsMemory) {
  const tx::Object l = make("{k: 1}", {real_input("x", 0, 1)});
  train(l, {{0.5}}, {3});
  const std::vector<double> xs = {0.1, std::nan("")}, ys = {1, 2};
  texplore::conformance::expect_refused([&] { tx::LearnerRef(l).update(xs.data(), ys.data(), 2); },
                                        TX_ERR_INVALID_ARGUMENT, "example 1", "a NaN input");
  const std::vector<double> bad_y = {HUGE_VAL};
  texplore::conformance::expect_refused([&] { tx::LearnerRef(l).update(xs.data(), bad_y.data(), 1); },
                                        TX_ERR_INVALID_ARGUMENT, "output", "an infinite output");
  EXPECT_EQ(inspect(l).stored_examples(l.c()->instance), 1u) << "a refused batch stores nothing";
  expect_distribution(predict(l, {0.1}), {{3, 1.0}});
  std::vector<tx_outcome> d;
  texplore::conformance::expect_refused(
      [&] { tx::LearnerRef(l).predict(std::vector<double>{std::nan("")}.data(), d); }, TX_ERR_INVALID_ARGUMENT,
      "query", "a NaN query");
}

}  // namespace
