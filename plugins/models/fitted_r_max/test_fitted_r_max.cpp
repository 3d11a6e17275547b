// Behaviour of fitted_r_max through the real ABI: the kernel-weighted
// outcomes carried over from nearby transitions, R-MAX's optimism where the
// kernel mass is low, and planning on it with value_iteration.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

struct World {
  tx::EnvSpec spec;
  std::unique_ptr<tx::EnvSpecMirror> mirror;
  tx::Object model;
};

// x in [0, 10]; action 0 moves +1 (reward -1), action 1 moves -1 (reward -2).
World line(const std::string& params) {
  World w;
  w.spec.name = "line";
  w.spec.features = {{"x", 0, 10, false}};
  w.spec.actions = {"right", "left"};
  w.spec.reward_min = -2;
  w.spec.reward_max = 1;
  w.spec.discount = 0.9;
  w.mirror = std::make_unique<tx::EnvSpecMirror>(w.spec);
  texplore::CreateRequest req;
  req.params_yaml = params;
  req.env = w.mirror->c();
  w.model = runtime().create(TX_KIND_MODEL, "fitted_r_max", req);
  return w;
}

TEST(FittedRmax, NearbyTransitionsCarryTheirChangeOverWithKernelWeights) {
  World w = line("{bandwidth: 0.05, known_mass: 0.5}");
  tx::ModelRef M(w.model);
  // Two transitions of 'right' near x = 5: +1 from 4.8 and +1.2 from 5.4.
  M.update({{{4.8}, {}, 0, {5.8}, -1, false}, {{5.4}, {}, 0, {6.6}, -1, false}});
  std::vector<double> d;
  uint32_t count = 0;
  const double s[1] = {5.0};
  ASSERT_TRUE(M.distribution(s, nullptr, 0, 0, 1, d, count));
  ASSERT_EQ(count, 2u);
  const double w1 = std::exp(-0.02 * 0.02 / 0.0025), w2 = std::exp(-0.04 * 0.04 / 0.0025);
  // Heaviest first: 5 + (5.8 - 4.8), then 5 + (6.6 - 5.4).
  EXPECT_NEAR(d[3], 6.0, 1e-9);
  EXPECT_NEAR(d[0], w1 / (w1 + w2), 1e-9);
  EXPECT_NEAR(d[4 + 3], 6.2, 1e-9);
  EXPECT_NEAR(d[4], w2 / (w1 + w2), 1e-9);
  EXPECT_EQ(d[1], -1.0);
  // Far from any 'right' transition, and for 'left' never taken: R-MAX's
  // optimistic absorbing outcome, reward_max / (1 - 0.9).
  for (const auto& [x, a] : std::vector<std::pair<double, uint32_t>>{{9.0, 0}, {5.0, 1}}) {
    ASSERT_TRUE(M.distribution(&x, nullptr, 0, a, 1, d, count));
    ASSERT_EQ(count, 1u);
    EXPECT_EQ(d[0], 1.0);
    EXPECT_NEAR(d[1], 10.0, 1e-9);
    EXPECT_EQ(d[2], 1.0);
  }
  tx::Rng rng(1);
  double next = 0, r = 0;
  bool t = false;
  ASSERT_TRUE(M.sample(s, nullptr, 0, 0, rng, &next, r, t));
  EXPECT_TRUE(std::fabs(next - 6.0) < 1e-9 || std::fabs(next - 6.2) < 1e-9) << next;
  EXPECT_FALSE(t);
}

TEST(FittedRmax, NotOptimisticMeansUnknown) {
  World w = line("{optimistic: false}");
  const double s[1] = {5.0};
  tx::Rng rng(1);
  double next = 0, r = 0;
  bool t = false;
  EXPECT_FALSE(tx::ModelRef(w.model).sample(s, nullptr, 0, 0, rng, &next, r, t));
}

// R-MAX's optimism drives value iteration to the unknown: with 'right'
// known everywhere and 'left' never tried, 'left' is worth more.
TEST(FittedRmax, OptimismReachesTheValues) {
  World w = line("{bandwidth: 0.05}");
  std::vector<tx::Experience> xs;
  for (int i = 0; i <= 100; ++i) xs.push_back({{i * 0.1}, {}, 0, {std::min(10.0, i * 0.1 + 1)}, -1, false});
  tx::ModelRef(w.model).update(xs);
  texplore::CreateRequest pr;
  pr.params_yaml = "{nbins: [20], epsilon: 1e-6}";
  pr.env = w.mirror->c();
  tx::Object vi = runtime().create(TX_KIND_PLANNER, "value_iteration", pr);
  tx::Rng rng(2);
  const double s[1] = {5.0};
  tx::PlannerRef(vi).plan(w.model.c(), nullptr, s, nullptr, 0, 1000, 0, rng);
  double q[2];
  tx::PlannerRef(vi).action_values(s, nullptr, 0, q);
  EXPECT_NEAR(q[1], 10.0, 1e-6);
  EXPECT_LT(q[0], q[1]);
}

TEST(FittedRmax, RejectsBadParameters) {
  for (const char* bad : {"{bandwidth: 0}", "{known_mass: -1}", "{max_outcomes: 0}", "{bandwith: 1}"}) {
    try {
      line(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace

TEXPLORE_MODEL_CONFORMANCE(FittedRmaxConformance, "fitted_r_max", "{}", "mountain_car", "{}", 0);
