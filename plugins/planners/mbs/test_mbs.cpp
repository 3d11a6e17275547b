// mbs through the real ABI, on Two Room with a 2-step action delay: with a
// model of the undelayed MDP, its values at (s, h) are the wrapped planner's
// at the state the pending actions h[1], h[0] lead to from s; a delay longer
// than the agent's history is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

struct World {
  tx::Object env = runtime().create(TX_KIND_ENV, "two_rooms", request("{stochastic: false}"));
  tx::EnvSpecMirror spec{tx::EnvRef(env).spec()};
  static texplore::CreateRequest request(const std::string& yaml) {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = 1;
    return req;
  }
  tx::Object make(tx_kind kind, const std::string& name, const std::string& yaml, uint32_t history) const {
    texplore::CreateRequest req = request(yaml);
    req.env = spec.c();
    req.history_length = history;
    return runtime().create(kind, name, req);
  }
};

TEST(Mbs, ValuesAreThoseOfTheStateThePendingActionsLeadTo) {
  World w;
  const tx::Object model = w.make(TX_KIND_MODEL, "tabular_model", "{action_delay: 2, nbins: [0]}", 2);
  // Every transition of the deterministic grid, as a delayed env would show
  // them: the executed action is the history's second entry.
  const tx::EnvRef env(w.env);
  std::vector<tx::Experience> xs;
  tx::Rng rng(3);
  std::vector<double> s(2), next(2);
  env.reset(1, s.data());
  std::vector<uint32_t> chosen;
  for (int t = 0; t < 20000; ++t) {
    const uint32_t executed = rng.index(4);
    const tx::StepResult r = env.step(executed, next.data());
    tx::Experience e;
    e.state.assign(s.begin(), s.end());
    e.history = {rng.index(4), executed};  // a_{t-1} (not yet executed), a_{t-2} (executed now)
    e.action = rng.index(4);
    e.next_state.assign(next.begin(), next.end());
    e.reward = r.reward;
    e.terminal = r.terminated;
    xs.push_back(e);
    s.swap(next);
    if (r.terminated || r.truncated) env.reset(static_cast<uint64_t>(t), s.data());
  }
  tx::ModelRef(model).update(xs);

  const tx::Object mbs = w.make(TX_KIND_PLANNER, "mbs", "{delay: 2, planner: {name: value_iteration, params: {nbins: [0]}}}", 2);
  // The reference: value iteration without history, as mbs creates its own.
  const tx::Object vi = w.make(TX_KIND_PLANNER, "value_iteration", "{nbins: [0]}", 0);
  // From (3, 8) the pending actions are h[1] = WEST (executed next), then
  // h[0] = WEST: the agent's new action takes effect at (3, 6).
  const std::vector<double> at = {3, 8};
  std::vector<double> ahead = at, step(2);
  const uint32_t west = 3;  // two_rooms actions: NORTH, SOUTH, EAST, WEST
  const std::vector<uint32_t> h = {west, west};
  for (int j = 0; j < 2; ++j) {
    tx::Rng r(1);
    double reward = 0;
    bool terminal = false;
    ASSERT_TRUE(tx::ModelRef(model).sample(ahead.data(), nullptr, 0, west, r, step.data(), reward, terminal));
    ahead.swap(step);
  }
  EXPECT_NE(ahead, at) << "the pending actions move the agent";
  tx::Rng r1(5), r2(5);
  tx::PlannerRef(mbs).plan(model.c(), nullptr, at.data(), h.data(), 2, 200, 0, r1);
  tx::PlannerRef(vi).plan(model.c(), nullptr, ahead.data(), nullptr, 0, 200, 0, r2);
  std::vector<double> qm(4), qv(4), qhere(4);
  tx::PlannerRef(mbs).action_values(at.data(), h.data(), 2, qm.data());
  tx::PlannerRef(vi).action_values(ahead.data(), nullptr, 0, qv.data());
  tx::PlannerRef(vi).action_values(at.data(), nullptr, 0, qhere.data());
  EXPECT_EQ(qm, qv);
  EXPECT_NE(qm, qhere) << "values of the state ahead, not of the state seen";
}

// The wrapped planner only ever plans at the state ahead without history,
// so it is created without one: value iteration under a 12-step delay sizes
// its table for the 55 cells, not for 5^12 histories of them (which it
// refuses, more than max_states).
TEST(Mbs, TheWrappedPlannerPlansWithoutHistory) {
  World w;
  EXPECT_THROW(w.make(TX_KIND_PLANNER, "value_iteration", "{nbins: [0]}", 12), tx::Error);
  const tx::Object model = w.make(TX_KIND_MODEL, "tabular_model", "{action_delay: 12, nbins: [0]}", 12);
  const tx::Object mbs = w.make(TX_KIND_PLANNER, "mbs", "{delay: 12, planner: {name: value_iteration, params: {nbins: [0]}}}", 12);
  const std::vector<double> at = {3, 8};
  const std::vector<uint32_t> h(12, 3);
  tx::Rng r(5);
  tx::PlannerRef(mbs).plan(model.c(), nullptr, at.data(), h.data(), 12, 10, 0, r);
  std::vector<double> q(4);
  tx::PlannerRef(mbs).action_values(at.data(), h.data(), 12, q.data());
  for (double v : q) EXPECT_TRUE(std::isfinite(v));
}

TEST(Mbs, ADelayLongerThanTheAgentsHistoryIsRefused) {
  World w;
  try {
    w.make(TX_KIND_PLANNER, "mbs", "{delay: 3}", 2);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("delay"), std::string::npos) << what;
    EXPECT_NE(what.find("agent.history"), std::string::npos) << what;
  }
  try {
    w.make(TX_KIND_MODEL, "tabular_model", "{action_delay: 3}", 2);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("action_delay"), std::string::npos) << e.what();
  }
}

}  // namespace

TEXPLORE_PLANNER_CONFORMANCE(MbsConformance, "mbs", "{delay: 0}", "tabular_model", "{}", "two_rooms", "{}");
