// Behaviour of rtdp through the real ABI: on an exact model of the
// deterministic Two Room its trials' full backups find the optimal first
// action and its value; untouched states keep the optimistic initial value;
// concurrent plan() calls; the refused parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }
constexpr uint32_t NORTH = 0, SOUTH = 1, EAST = 2, WEST = 3;

struct World {
  tx::EnvSpec spec;
  std::unique_ptr<tx::EnvSpecMirror> mirror;
  tx::Object model;
};

// An exact tabular model of every transition of the deterministic Two Room.
World two_rooms() {
  World w;
  std::vector<tx::Experience> data;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 11; ++c) {
      if ((c == 5 && r != 2) || (r == 1 && c == 1)) continue;
      texplore::CreateRequest req;
      req.params_yaml = "{stochastic: false, start: [" + std::to_string(r) + ", " + std::to_string(c) + "]}";
      tx::Object env = runtime().create(TX_KIND_ENV, "two_rooms", req);
      tx::EnvRef e(env);
      w.spec = e.spec();
      for (uint32_t a = 0; a < 4; ++a) {
        double s[2], next[2];
        e.reset(1, s);
        const tx::StepResult res = e.step(a, next);
        data.push_back({{s[0], s[1]}, {}, a, {next[0], next[1]}, res.reward, res.terminated});
      }
    }
  w.mirror = std::make_unique<tx::EnvSpecMirror>(w.spec);
  texplore::CreateRequest mr;
  mr.params_yaml = "{optimistic: false, nbins: [0]}";
  mr.env = w.mirror->c();
  w.model = runtime().create(TX_KIND_MODEL, "tabular_model", mr);
  tx::ModelRef(w.model).update(data);
  return w;
}

tx::Object planner(const World& w, const std::string& params) {
  texplore::CreateRequest req;
  req.params_yaml = params;
  req.env = w.mirror->c();
  return runtime().create(TX_KIND_PLANNER, "rtdp", req);
}

TEST(Rtdp, FullBackupsAlongGreedyTrialsFindTheOptimalRoute) {
  World w = two_rooms();
  tx::Object p = planner(w, "{nbins: [0], max_depth: 60}");
  tx::PlannerRef P(p);
  const double s[2] = {2, 6};
  double q[4];
  P.action_values(s, nullptr, 0, q);
  EXPECT_EQ(q[WEST], 0.0);  // optimistic: reward_max 0 / (1 - gamma) before any trial
  tx::Rng rng(3);
  EXPECT_EQ(P.plan(w.model.c(), nullptr, s, nullptr, 0, 300, 0, rng), 300u);
  P.action_values(s, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), WEST);
  // Five steps of -1 to (2, 1), then 0 on entering the goal.
  double v = 0;
  for (int k = 0; k < 5; ++k) v -= std::pow(0.99, k);
  EXPECT_NEAR(q[WEST], v, 1e-6);
  for (uint32_t a : {NORTH, SOUTH, EAST}) EXPECT_LT(q[a], q[WEST] - 0.5);
  // Next to the goal, SOUTH enters it: exactly 0.
  const double near[2] = {2, 1};
  P.action_values(near, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), SOUTH);
  EXPECT_EQ(q[SOUTH], 0.0);
  // A wall cell no trial can reach keeps the initial value.
  const double wall[2] = {0, 5};
  P.action_values(wall, nullptr, 0, q);
  for (uint32_t a = 0; a < 4; ++a) EXPECT_EQ(q[a], 0.0);
}

TEST(Rtdp, ConcurrentPlanCallsAgreeOnTheRoute) {
  World w = two_rooms();
  tx::Object p = planner(w, "{nbins: [0], max_depth: 60, initial_value: 0}");
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      tx::Rng rng(10 + t);
      const double s[2] = {2, 6};
      tx::PlannerRef(p).plan(w.model.c(), nullptr, s, nullptr, 0, 200, 0, rng);
    });
  for (auto& th : threads) th.join();
  double q[4];
  const double s[2] = {2, 6};
  tx::PlannerRef(p).action_values(s, nullptr, 0, q);
  EXPECT_EQ(static_cast<uint32_t>(std::max_element(q, q + 4) - q), WEST);
}

TEST(Rtdp, RejectsBadParameters) {
  World w = two_rooms();
  for (const char* bad : {"{initial_value: high}", "{max_depth: 0}", "{nbins: [1, 2, 3]}", "{depth: 4}"}) {
    try {
      planner(w, bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace

TEXPLORE_PLANNER_CONFORMANCE(RtdpConformance, "rtdp", "{max_depth: 30, nbins: 0}", "tabular_model", "{nbins: 0}",
                             "two_rooms", "{}");
