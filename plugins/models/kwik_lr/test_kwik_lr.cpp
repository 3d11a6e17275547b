// Behaviour of kwik_lr through the real ABI: least squares where the data
// covers the query, "unknown" where it does not, and that answer reaching
// the planner as R-MAX's optimism through texplore_model's unknown: optimistic.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

// x0, x1 continuous in [0, 10]; a: integer action 0..2.
tx::Object make(const std::string& yaml = "{}") {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = 1;
  req.inputs = {{"x0", 0, 10, false}, {"x1", 0, 10, false}, {"a", 0, 2, true}};
  return runtime().create(TX_KIND_LEARNER, "kwik_lr", req);
}

bool known(const tx::Object& o, const std::vector<double>& x, double* value = nullptr) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict(x.data(), d);
  if (d.empty()) return false;
  EXPECT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].probability, 1.0);
  if (value) *value = d[0].value;
  return true;
}

double truth(double x0, double x1, double a) { return 2 * x0 - x1 + 5 * a + 3; }

TEST(KwikLr, LearnsALinearFunctionWhereTheDataCoversIt) {
  tx::Object o = make();
  EXPECT_FALSE(known(o, {5, 5, 1}));  // no data: unknown
  tx::Rng rng(4);
  std::vector<double> x, y;
  for (int i = 0; i < 600; ++i) {
    const double x0 = 10 * rng.uniform(), x1 = 10 * rng.uniform(), a = static_cast<double>(rng.index(3));
    x.insert(x.end(), {x0, x1, a});
    y.push_back(truth(x0, x1, a));
  }
  tx::LearnerRef(o).update(x.data(), y.data(), 600);
  for (const std::vector<double>& q : {std::vector<double>{1, 9, 0}, {5, 5, 1}, {8.5, 0.5, 2}}) {
    double v = 0;
    ASSERT_TRUE(known(o, q, &v)) << q[0] << " " << q[1] << " " << q[2];
    EXPECT_NEAR(v, truth(q[0], q[1], q[2]), 0.5);  // the ridge of A = I + X^T X: about 1% here
  }
}

TEST(KwikLr, AnInputOutsideTheSpanOfTheDataIsUnknown) {
  tx::Object o = make();
  std::vector<double> x, y;
  for (int i = 0; i < 200; ++i) {  // x1 is always 0: nothing is known about it
    const double x0 = (i % 10) + 0.5;
    x.insert(x.end(), {x0, 0, 1});
    y.push_back(truth(x0, 0, 1));
  }
  tx::LearnerRef(o).update(x.data(), y.data(), 200);
  double v = 0;
  ASSERT_TRUE(known(o, {4, 0, 1}, &v));
  EXPECT_NEAR(v, truth(4, 0, 1), 0.3);  // the ridge: about 1%
  EXPECT_FALSE(known(o, {4, 8, 1}));  // along x1: unknown
  EXPECT_FALSE(known(o, {4, 0, 2}));  // an action never taken: unknown
}

// One input seen n times: ||u|| ~ 1/(1 + n|x|^2), ||q|| ~ 1/sqrt(n); the
// default thresholds (0.2, 0.1) make it known after about 25 copies, and a
// looser accuracy earlier.
TEST(KwikLr, RepeatedExamplesMakeAnInputKnown) {
  auto copies_until_known = [](const std::string& yaml) {
    tx::Object o = make(yaml);
    const double x[3] = {10, 10, 0}, y = 7;
    for (int n = 1; n <= 1000; ++n) {
      tx::LearnerRef(o).update(x, &y, 1);
      double v = 0;
      if (known(o, {10, 10, 0}, &v)) {
        EXPECT_NEAR(v, 7, 7.0 / n + 1e-9);
        return n;
      }
    }
    return 0;
  };
  const int strict = copies_until_known("{}");
  const int loose = copies_until_known("{accuracy: 0.5, coverage: 0.5}");
  EXPECT_GE(strict, 10);
  EXPECT_LE(strict, 40);
  EXPECT_GE(loose, 1);
  EXPECT_LT(loose, strict);
}

TEST(KwikLr, CopyIsIndependent) {
  tx::Object o = make("{accuracy: 1, coverage: 1}");
  const double x[3] = {1, 1, 0}, y = 2;
  for (int i = 0; i < 30; ++i) tx::LearnerRef(o).update(x, &y, 1);
  tx::Object c = o;  // a deep copy
  const double y2 = 100;
  for (int i = 0; i < 300; ++i) tx::LearnerRef(c).update(x, &y2, 1);
  double a = 0, b = 0;
  ASSERT_TRUE(known(o, {1, 1, 0}, &a));
  ASSERT_TRUE(known(c, {1, 1, 0}, &b));
  EXPECT_NEAR(a, 2, 0.2);
  EXPECT_GT(b, 80);
}

// "Unknown" reaches the planner as a distinct answer: with unknown:
// optimistic texplore_model predicts R-MAX's optimistic terminal outcome for
// it; with the default it reports the state-action unknown.
TEST(KwikLr, UnknownBecomesOptimismInTexploreModel) {
  tx::EnvSpec spec;
  spec.name = "line";
  spec.features = {{"x", 0, 10, false}};
  spec.actions = {"left", "right"};
  spec.reward_min = -1;
  spec.reward_max = 1;
  spec.discount = 0.9;
  tx::EnvSpecMirror mirror(spec);
  auto model = [&](const std::string& unknown) {
    texplore::CreateRequest req;
    req.params_yaml = "{learner: kwik_lr, unknown: " + unknown + "}";
    req.seed = 2;
    req.env = mirror.c();
    return runtime().create(TX_KIND_MODEL, "texplore_model", req);
  };
  std::vector<tx::Experience> data;
  for (int i = 0; i < 60; ++i) {  // only 'right' is ever taken, only at x in [0, 5)
    tx::Experience e;
    e.state = {(i % 10) * 0.5};
    e.action = 1;
    e.next_state = {e.state[0] + 1};
    e.reward = -1;
    data.push_back(e);
  }
  tx::Object optimistic = model("optimistic"), plain = model("end");
  tx::ModelRef(optimistic).update(data);
  tx::ModelRef(plain).update(data);
  tx::Rng rng(1);
  const double s[1] = {2};
  double next[1] = {0}, r = 0;
  bool terminal = false;
  ASSERT_TRUE(tx::ModelRef(plain).sample(s, nullptr, 0, 1, rng, next, r, terminal));
  EXPECT_NEAR(next[0], 3, 0.1);
  EXPECT_NEAR(r, -1, 0.1);
  EXPECT_FALSE(terminal);
  EXPECT_FALSE(tx::ModelRef(plain).sample(s, nullptr, 0, 0, rng, next, r, terminal));  // 'left': unknown
  ASSERT_TRUE(tx::ModelRef(optimistic).sample(s, nullptr, 0, 0, rng, next, r, terminal));
  EXPECT_EQ(next[0], 2);
  EXPECT_DOUBLE_EQ(r, 1 / (1 - 0.9));
  EXPECT_TRUE(terminal);
  std::vector<double> dist;
  uint32_t count = 0;
  ASSERT_TRUE(tx::ModelRef(optimistic).distribution(s, nullptr, 0, 0, 1, dist, count));
  ASSERT_EQ(count, 1u);
  ASSERT_GE(dist.size(), 4u);
  EXPECT_EQ(dist[0], 1.0);
  EXPECT_DOUBLE_EQ(dist[1], 10.0);
  EXPECT_EQ(dist[2], 1.0);
  EXPECT_EQ(dist[3], 2.0);
}

TEST(KwikLr, RejectsBadParameters) {
  for (const char* bad : {"{accuracy: 0}", "{coverage: -1}", "{one_hot_max: -2}", "{acuracy: 1}"}) {
    try {
      make(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace

// The suite trains on 60 examples over 3 inputs and asks about those inputs:
// the default thresholds are stricter than that much data answers for.
TEXPLORE_LEARNER_CONFORMANCE(KwikLrConformance, "kwik_lr", "{accuracy: 1, coverage: 1}", 3);
