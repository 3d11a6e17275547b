// Behaviour of decorate through the real ABI: the committee grows with
// members that disagree off the data and agree on it, a candidate that
// raises the committee's error is dropped, classification and regression,
// incremental updates with rebuilds, and the member view the explorers use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

tx::Object make(const std::string& yaml, uint64_t seed = 1) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = seed;
  req.inputs = {{"a", 0, 9, true}, {"b", 0, 10, false}};
  return runtime().create(TX_KIND_LEARNER, "decorate", req);
}

std::vector<tx_outcome> predict(const tx::Object& o, double a, double b) {
  std::vector<tx_outcome> d;
  const double x[2] = {a, b};
  tx::LearnerRef(o).predict(x, d);
  return d;
}
std::vector<tx_outcome> member(const tx::Object& o, uint32_t m, double a, double b) {
  std::vector<tx_outcome> d;
  const double x[2] = {a, b};
  tx::LearnerRef(o).predict_member(m, x, d);
  return d;
}
double most_likely(const std::vector<tx_outcome>& d) {
  double best = -1, v = NAN;
  for (const auto& o : d)
    if (o.probability > best) best = o.probability, v = o.value;
  return v;
}

// Class = (b > 5) on a in 0..4 only: the committee agrees on the data and
// its members, grown on artificial examples labelled against it, disagree
// somewhere else.
TEST(Decorate, GrowsADiverseCommitteeThatStillFitsTheData) {
  tx::Object o = make("{members: 5, max_iterations: 30}");
  EXPECT_TRUE(predict(o, 1, 1).empty());  // untrained
  std::vector<double> x, y;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b <= 10; ++b) {
      x.insert(x.end(), {static_cast<double>(a), static_cast<double>(b)});
      y.push_back(b > 5 ? 1 : 0);
    }
  tx::LearnerRef(o).update(x.data(), y.data(), static_cast<uint32_t>(y.size()));
  const uint32_t m = tx::LearnerRef(o).members();
  EXPECT_EQ(m, 5u);  // fixed: `members`, whatever the committee kept
  for (size_t e = 0; e < y.size(); ++e) EXPECT_EQ(most_likely(predict(o, x[2 * e], x[2 * e + 1])), y[e]) << e;
  // Somewhere in the input space the members disagree.
  bool disagree = false;
  for (int a = 0; a <= 9 && !disagree; ++a)
    for (int b = 0; b <= 10 && !disagree; ++b)
      for (uint32_t j = 1; j < m; ++j)
        disagree = disagree || most_likely(member(o, j, a, b)) != most_likely(member(o, 0, a, b));
  EXPECT_TRUE(disagree);
}

TEST(Decorate, RegressionMembersSpreadWhereTheDataIsThin) {
  texplore::CreateRequest req;
  req.params_yaml = "{member: m5_tree, members: 4, max_iterations: 20}";
  req.seed = 3;
  req.inputs = {{"x", 0, 10, false}};
  tx::Object o = runtime().create(TX_KIND_LEARNER, "decorate", req);
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i) {
    x.push_back(i * 0.1);  // x in [0, 4): nothing beyond
    y.push_back(2 * i * 0.1 + 1);
  }
  tx::LearnerRef(o).update(x.data(), y.data(), 40);
  const uint32_t m = tx::LearnerRef(o).members();
  ASSERT_GE(m, 2u);
  std::vector<tx_outcome> d;
  const double on = 2.0;
  tx::LearnerRef(o).predict(&on, d);
  double mean = 0;
  for (const auto& e : d) mean += e.value * e.probability;
  EXPECT_NEAR(mean, 5.0, 0.5);
  // The members' spread: small on the data, larger beyond it.
  auto spread = [&](double at) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (uint32_t j = 0; j < m; ++j) {
      tx::LearnerRef(o).predict_member(j, &at, d);
      double v = 0;
      for (const auto& e : d) v += e.value * e.probability;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return hi - lo;
  };
  EXPECT_GT(spread(9.5), spread(2.0));
}

TEST(Decorate, IncrementalUpdatesReachEveryMemberAndRebuildsHappen) {
  tx::Object o = make("{members: 3, rebuild_growth: 4}");
  std::vector<double> x, y;
  for (int b = 0; b <= 10; ++b) {
    x.insert(x.end(), {1.0, static_cast<double>(b)});
    y.push_back(b > 5 ? 1 : 0);
  }
  tx::LearnerRef(o).update(x.data(), y.data(), 11);
  // One example below the rebuild threshold: every member learns it.
  const double nx[2] = {8, 2}, ny = 7;
  for (int i = 0; i < 3; ++i) tx::LearnerRef(o).update(nx, &ny, 1);
  for (uint32_t j = 0; j < tx::LearnerRef(o).members(); ++j) EXPECT_EQ(most_likely(member(o, j, 8, 2)), 7) << j;
  EXPECT_THROW(member(o, 3, 1, 1), tx::Error);  // members: 3
  tx::Object c = o;  // a deep copy, independent
  const double zx[2] = {8, 2}, zy = 9;
  for (int i = 0; i < 50; ++i) tx::LearnerRef(c).update(zx, &zy, 1);
  EXPECT_EQ(most_likely(predict(o, 8, 2)), 7);
  EXPECT_EQ(most_likely(predict(c, 8, 2)), 9);
}

TEST(Decorate, RejectsBadParameters) {
  for (const char* bad : {"{members: 0}", "{artificial_ratio: 0}", "{rebuild_growth: 1}", "{member: no_such_learner}",
                          "{membres: 3}"}) {
    try {
      make(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(DecorateConformance, "decorate", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(DecorateM5Conformance, "decorate", "{member: m5_tree}", 3);
