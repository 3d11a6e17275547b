// Behaviour of the tabular learner through the real ABI: one empirical
// distribution per cell of the discretised input, no prediction for a cell
// never reached, and the tabular row of the model comparison composed as
// texplore_model's per-feature learner.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

// Input 0: integer in [0, 3]; input 1: continuous in [0, 10].
tx::Object make(const std::string& yaml) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = 1;
  req.inputs = {{"i", 0, 3, true}, {"c", 0, 10, false}};
  return runtime().create(TX_KIND_LEARNER, "tabular", req);
}

std::map<double, double> predict(const tx::Object& o, double i, double c) {
  std::vector<tx_outcome> d;
  const double x[2] = {i, c};
  tx::LearnerRef(o).predict(x, d);
  std::map<double, double> m;
  for (const auto& e : d) m[e.value] += e.probability;
  return m;
}

TEST(Tabular, EachCellPredictsItsEmpiricalDistribution) {
  tx::Object t = make("{nbins: [10]}");
  // Cell (1, bin 2 = [2, 3)): outputs 5, 5, 7; cell (2, bin 2): output 9.
  const std::vector<double> x = {1, 2.1, 1, 2.9, 1, 2.5, 2, 2.5};
  const std::vector<double> y = {5, 5, 7, 9};
  tx::LearnerRef(t).update(x.data(), y.data(), 4);
  const auto a = predict(t, 1, 2.0);  // same cell, a value never seen
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a.at(5), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.at(7), 1.0 / 3.0);
  EXPECT_EQ(predict(t, 2, 2.2), (std::map<double, double>{{9, 1.0}}));
  // No generalisation: the next bin, and another integer value, are unknown.
  EXPECT_TRUE(predict(t, 1, 3.0).empty());
  EXPECT_TRUE(predict(t, 0, 2.5).empty());
  // Outside the range: the end bins.
  tx::LearnerRef(t).update(std::vector<double>{3, 9.5}.data(), std::vector<double>{1}.data(), 1);
  EXPECT_EQ(predict(t, 3, 42.0), (std::map<double, double>{{1, 1.0}}));
}

TEST(Tabular, CoarserBinsShareCells) {
  tx::Object t = make("{nbins: [4, 2]}");  // the continuous input: [0, 5) and [5, 10]
  const std::vector<double> x = {1, 0.5, 1, 4.5};
  const std::vector<double> y = {1, 3};
  tx::LearnerRef(t).update(x.data(), y.data(), 2);
  EXPECT_EQ(predict(t, 1, 2.0), (std::map<double, double>{{1, 0.5}, {3, 0.5}}));
  EXPECT_TRUE(predict(t, 1, 5.0).empty());
}

TEST(Tabular, CopyIsIndependent) {
  tx::Object t = make("{}");
  tx::LearnerRef(t).update(std::vector<double>{1, 1}.data(), std::vector<double>{4}.data(), 1);
  tx::Object c = t;  // a deep copy
  tx::LearnerRef(c).update(std::vector<double>{1, 1}.data(), std::vector<double>{6}.data(), 1);
  EXPECT_EQ(predict(t, 1, 1), (std::map<double, double>{{4, 1.0}}));
  EXPECT_EQ(predict(c, 1, 1), (std::map<double, double>{{4, 0.5}, {6, 0.5}}));
}

// The tabular row of Section 5.2.1: texplore_model with a table per feature
// learns the deterministic Two Room exactly where it has seen it.
TEST(Tabular, ComposesAsTexploreModelLearner) {
  texplore::CreateRequest env_req;
  env_req.params_yaml = "{stochastic: false, start: [2, 7]}";
  tx::Object env = runtime().create(TX_KIND_ENV, "two_rooms", env_req);
  tx::EnvRef E(env);
  const tx::EnvSpec spec = E.spec();
  tx::EnvSpecMirror mirror(spec);
  texplore::CreateRequest req;
  req.params_yaml = "{learner: {name: tabular, params: {nbins: [0]}}}";
  req.seed = 3;
  req.env = mirror.c();
  tx::Object m = runtime().create(TX_KIND_MODEL, "texplore_model", req);
  double s[2], next[2];
  E.reset(1, s);
  const tx::StepResult r = E.step(3, next);  // WEST: (2, 7) -> (2, 6)
  tx::Experience x;
  x.state = {s[0], s[1]};
  x.action = 3;
  x.next_state = {next[0], next[1]};
  x.reward = r.reward;
  tx::ModelRef(m).update({x});
  tx::Rng rng(2);
  double got[2], reward = 0;
  bool terminal = true;
  ASSERT_TRUE(tx::ModelRef(m).sample(s, nullptr, 0, 3, rng, got, reward, terminal));
  EXPECT_EQ(got[0], 2);
  EXPECT_EQ(got[1], 6);
  EXPECT_EQ(reward, -1);
  EXPECT_FALSE(terminal);
  // Another action from the same cell was never seen: unknown.
  EXPECT_FALSE(tx::ModelRef(m).sample(s, nullptr, 0, 2, rng, got, reward, terminal));
}

TEST(Tabular, RejectsBadParameters) {
  for (const char* bad : {"{nbins: [1, 2, 3]}", "{nbins: [-1]}", "{nbins: [0]}", "{bins: [3]}"}) {
    try {
      make(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error& e) {
      EXPECT_NE(std::string(e.what()).find("bins"), std::string::npos) << bad << ": " << e.what();
    }
  }
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(TabularConformance, "tabular", "{}", 3);
