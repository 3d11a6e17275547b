// Behaviour of value_iteration through the real ABI, planning on a
// tabular_model trained on small MDPs whose optimal values are known in
// closed form: a deterministic three-state chain, a stochastic transition
// with a terminal outcome, a reward that depends on the action two steps
// back (k = 2), R-MAX optimism and unknown state-actions, the gamma and
// sweep parameters, and the max_states refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t L = 0, R = 1;  // the actions of every spec below
// Converged to 1e-10 per sweep, so within 1e-10 * gamma / (1 - gamma) of V*.
const char* const kExact = "{epsilon: 1e-10, max_sweeps: 100000}";
constexpr uint64_t kSweeps = 100000;
constexpr double kTolerance = 1e-6;

// x in {0, ..., states-1}, actions L and R.
tx::EnvSpec chain_spec(uint32_t states, double discount, double reward_max = 1) {
  tx::EnvSpec s;
  s.name = "chain";
  s.features = {{"x", 0, static_cast<double>(states - 1), true}};
  s.actions = {"L", "R"};
  s.reward_min = 0;
  s.reward_max = reward_max;
  s.discount = discount;
  return s;
}

tx::Experience experience(double s, uint32_t a, double next, double r, bool terminal = false,
                          std::vector<uint32_t> h = {}) {
  tx::Experience e;
  e.state = {s};
  e.history = std::move(h);
  e.action = a;
  e.next_state = {next};
  e.reward = r;
  e.terminal = terminal;
  return e;
}

// A planner and the model it plans on, for one spec (which must outlive both).
struct Agent {
  tx::EnvSpecMirror spec;
  tx::Object model, planner;
  Agent(const tx::EnvSpec& s, const std::string& planner_yaml, const std::string& model_yaml,
        uint32_t k = 0)
      : spec(s) {
    // The planner first: its own refusals are under test, and a grid too
    // large for tabular_model's key is refused by the model as well.
    planner = create(TX_KIND_PLANNER, "value_iteration", planner_yaml, k);
    model = create(TX_KIND_MODEL, "tabular_model", model_yaml, k);
  }
  tx::Object create(tx_kind kind, const std::string& name, const std::string& yaml, uint32_t k) const {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = 1;
    req.env = spec.c();
    req.history_length = k;
    req.instance_name = name;
    return texplore::conformance::runtime().create(kind, name, req);
  }
  uint64_t plan(uint64_t sweeps = kSweeps, const tx_object* explorer = nullptr) const {
    tx::Rng rng(3);
    const double s = 0;
    return tx::PlannerRef(planner).plan(model.c(), explorer, &s, nullptr, 0, sweeps, 0, rng);
  }
  std::vector<double> q(double s, const std::vector<uint32_t>& h = {}) const {
    std::vector<double> v(2, std::nan(""));
    tx::PlannerRef(planner).action_values(&s, h.data(), static_cast<uint32_t>(h.size()), v.data());
    return v;
  }
};

// The chain 0 - 1 - 2: R moves right (in 2 it stays and pays 1), L moves
// left (in 0 it stays); every other step pays 0.
std::vector<tx::Experience> chain_transitions() {
  return {experience(0, L, 0, 0), experience(0, R, 1, 0), experience(1, L, 0, 0),
          experience(1, R, 2, 0), experience(2, L, 1, 0), experience(2, R, 2, 1)};
}

// Always R: V*(2) = 1 / (1 - g), V*(1) = g V*(2), V*(0) = g^2 V*(2).
void expect_chain_values(const Agent& a, double g, const std::string& what) {
  const double v2 = 1 / (1 - g), v1 = g * v2, v0 = g * v1;
  const double expected[3][2] = {{g * v0, v0}, {g * v0, v1}, {v0, v2}};
  for (int s = 0; s < 3; ++s) {
    const auto q = a.q(s);
    for (uint32_t act : {L, R})
      EXPECT_NEAR(q[act], expected[s][act], kTolerance)
          << what << ": Q(" << s << ", " << (act == L ? "L" : "R") << ")";
  }
}

TEST(ValueIteration, OptimalValuesOfADeterministicChain) {
  Agent a(chain_spec(3, 0.9), kExact, "{optimistic: false}");
  tx::ModelRef(a.model).update(chain_transitions());
  const uint64_t sweeps = a.plan();
  EXPECT_GT(sweeps, 1u);
  EXPECT_LT(sweeps, kSweeps) << "did not converge";
  expect_chain_values(a, 0.9, "gamma = env discount 0.9");
}

// mode: parallel resumes its sweeps across plan() calls (a budget of
// rollouts counting backed-up states) and keeps acting on the last published
// values until a run converges; after model_changed() it starts a new run.
TEST(ValueIteration, ParallelModePublishesOnlyFinishedRuns) {
  Agent a(chain_spec(3, 0.9), "{epsilon: 1e-10, max_sweeps: 100000, mode: parallel}", "{optimistic: false}");
  tx::ModelRef(a.model).update(chain_transitions());
  EXPECT_EQ(a.plan(2), 2u);  // two of the three states backed up
  EXPECT_EQ(a.q(2)[R], 0.0) << "published before the run converged";
  uint64_t calls = 0;
  while (a.plan(3) > 0 && calls < 100000) ++calls;  // until the run converges
  EXPECT_GT(calls, 10u);
  expect_chain_values(a, 0.9, "parallel, converged");
  EXPECT_EQ(a.plan(3), 0u);  // converged: nothing to do until the model changes
  // A new model: the run restarts from the working values, the published
  // ones stay until it converges again.
  tx::ModelRef(a.model).update({experience(2, R, 2, 0), experience(2, R, 2, 0)});
  tx::PlannerRef(a.planner).model_changed();
  EXPECT_EQ(a.plan(3), 3u);
  expect_chain_values(a, 0.9, "parallel, before the new run converges");
}

TEST(ValueIteration, GammaParameterOverridesTheEnvDiscount) {
  Agent half(chain_spec(3, 0.9), "{gamma: 0.5, epsilon: 1e-10, max_sweeps: 100000}", "{optimistic: false}");
  tx::ModelRef(half.model).update(chain_transitions());
  half.plan();
  expect_chain_values(half, 0.5, "gamma 0.5");
  Agent env(chain_spec(3, 0.8), "{gamma: 0, epsilon: 1e-10, max_sweeps: 100000}", "{optimistic: false}");
  tx::ModelRef(env.model).update(chain_transitions());
  env.plan();
  expect_chain_values(env, 0.8, "gamma 0 = env discount 0.8");
}

// A greedy explorer adds no planning bonus: the same values as no explorer.
TEST(ValueIteration, GreedyExplorerLeavesValuesExact) {
  Agent a(chain_spec(3, 0.9), kExact, "{optimistic: false}");
  tx::ModelRef(a.model).update(chain_transitions());
  tx::Object greedy = a.create(TX_KIND_EXPLORER, "greedy", "{}", 0);
  a.plan(kSweeps, greedy.c());
  expect_chain_values(a, 0.9, "with the greedy explorer");
}

// An explorer's planning reward replaces every outcome's reward: vanir's
// UNVISITED reward alone (task reward replaced) pays u = 5 for a
// state-action the table never saw, whose optimistic outcome is terminal,
// and 0 for a seen one: Q(seen) = g * 5, Q(unseen) = 5.
TEST(ValueIteration, PlanningRewardReplacesTheOutcomeRewards) {
  const double g = 0.9;
  Agent a(chain_spec(3, g, 2.0), kExact, "{}");
  tx::ModelRef(a.model).update({experience(0, R, 1, 0.5), experience(1, R, 2, 0.5)});
  tx::Object unvisited = a.create(TX_KIND_EXPLORER, "vanir", "{v: 0, n: 0, u: 5, task_reward: replace}", 0);
  a.plan(kSweeps, unvisited.c());
  const auto q0 = a.q(0), q1 = a.q(1);
  EXPECT_NEAR(q0[L], 5, kTolerance);
  EXPECT_NEAR(q0[R], g * 5, kTolerance) << "seen: 0 plus the value of state 1";
  EXPECT_NEAR(q1[R], g * 5, kTolerance);
  // Kept task reward: the optimistic value rmax / (1 - g) plus u.
  Agent b(chain_spec(3, g, 2.0), kExact, "{}");
  tx::ModelRef(b.model).update({experience(0, R, 1, 0.5), experience(1, R, 2, 0.5)});
  tx::Object added = b.create(TX_KIND_EXPLORER, "vanir", "{v: 0, n: 0, u: 5}", 0);
  b.plan(kSweeps, added.c());
  EXPECT_NEAR(b.q(0)[L], 2 / (1 - g) + 5, kTolerance);
}

// In 0, L ends the episode with reward 1 or stays with reward 0 (one each);
// R stays with reward 0.05. State 1 pays 1 forever, but a terminal outcome
// has no future, so reaching it is worth nothing beyond its reward:
// V*(0) = 0.5 / (1 - 0.5 g), Q(0, R) = 0.05 + g V*(0).
TEST(ValueIteration, StochasticOutcomesAndTerminals) {
  const double g = 0.9;
  Agent a(chain_spec(2, g), kExact, "{optimistic: false}");
  tx::ModelRef(a.model).update({experience(0, L, 1, 1, true), experience(0, L, 0, 0), experience(0, R, 0, 0.05),
                                experience(1, L, 1, 1), experience(1, R, 1, 1)});
  a.plan();
  const double v0 = 0.5 / (1 - 0.5 * g);
  const auto q0 = a.q(0), q1 = a.q(1);
  EXPECT_NEAR(q0[L], v0, kTolerance);
  EXPECT_NEAR(q0[R], 0.05 + g * v0, kTolerance);
  EXPECT_NEAR(q1[L], 1 / (1 - g), kTolerance);
  EXPECT_NEAR(q1[R], 1 / (1 - g), kTolerance);
}

// An optimistic model values the unvisited state 2 at rmax / (1 - g) = 20
// (rmax 2), and the planner carries that optimism back along the chain.
TEST(ValueIteration, RmaxOptimismFlowsThrough) {
  const double g = 0.9, optimistic = 2 / (1 - g);
  Agent a(chain_spec(3, g, 2.0), kExact, "{}");
  auto known = chain_transitions();
  known.resize(4);  // states 0 and 1 only
  tx::ModelRef(a.model).update(known);
  a.plan();
  const double v1 = g * optimistic, v0 = g * v1;
  const auto q0 = a.q(0), q1 = a.q(1), q2 = a.q(2);
  EXPECT_NEAR(q2[L], optimistic, kTolerance);
  EXPECT_NEAR(q2[R], optimistic, kTolerance);
  EXPECT_NEAR(q1[R], v1, kTolerance);
  EXPECT_NEAR(q1[L], g * v0, kTolerance);
  EXPECT_NEAR(q0[R], v0, kTolerance);
  EXPECT_NEAR(q0[L], g * v0, kTolerance);
}

// Without optimism the model cannot predict unvisited state-actions; they
// keep value 0, and so does every backup that leads into them.
TEST(ValueIteration, UnknownStateActionsKeepZero) {
  const double g = 0.9;
  Agent a(chain_spec(3, g), kExact, "{optimistic: false}");
  tx::ModelRef(a.model).update({experience(0, L, 0, 0), experience(0, R, 1, 1)});
  a.plan();
  const auto q0 = a.q(0);
  EXPECT_NEAR(q0[R], 1.0, kTolerance);     // 1 + g * V(1), V(1) = 0
  EXPECT_NEAR(q0[L], g * 1.0, kTolerance);  // g * V(0)
  for (double s : {1.0, 2.0}) {
    const auto q = a.q(s);
    EXPECT_EQ(q[L], 0.0) << "state " << s;
    EXPECT_EQ(q[R], 0.0) << "state " << s;
  }
}

// One state, k = 2: R pays 1 when the action two steps back was R (h[1],
// most recent first), everything else pays 0. The planner's state is the
// history, so the optimal values follow from the history graph:
// V[R,R] = 1/(1-g) = 10; V[R,L] = g V[R,R] = 9; V[L,R] = 1 + g V[R,L] = 9.1;
// V[L,L] = g V[R,L] = 8.1; V[R] = g V[R,R] = 9; V[L] = g V[R,L] = 8.1.
TEST(ValueIteration, PlansOverKActionHistories) {
  const double g = 0.9;
  Agent a(chain_spec(1, g), kExact, "{optimistic: false}", 2);
  std::vector<tx::Experience> data;
  const std::vector<std::vector<uint32_t>> histories = {{}, {L}, {R}, {L, L}, {L, R}, {R, L}, {R, R}};
  for (const auto& h : histories)
    for (uint32_t act : {L, R}) {
      const bool pays = act == R && h.size() == 2 && h[1] == R;
      data.push_back(experience(0, act, 0, pays ? 1 : 0, false, h));
    }
  tx::ModelRef(a.model).update(data);
  a.plan();
  const double vRR = 1 / (1 - g), vRL = g * vRR, vLR = 1 + g * vRL, vLL = g * vRL;
  const double vR = g * vRR, vL = g * vRL;
  struct Case {
    std::vector<uint32_t> h;
    double qL, qR;
  };
  const std::vector<Case> cases = {
      {{R, R}, g * vLR, 1 + g * vRR}, {{L, R}, g * vLL, 1 + g * vRL}, {{R, L}, g * vLR, g * vRR},
      {{L, L}, g * vLL, g * vRL},     {{R}, g * vLR, g * vRR},         {{L}, g * vLL, g * vRL},
      {{}, g * vL, g * vR}};
  for (const Case& c : cases) {
    std::string what = "history [";
    for (uint32_t x : c.h) what += x == L ? " L" : " R";
    what += " ]";
    const auto q = a.q(0, c.h);
    EXPECT_NEAR(q[L], c.qL, kTolerance) << what;
    EXPECT_NEAR(q[R], c.qR, kTolerance) << what;
  }
}

// Histories longer than 16 actions (the host's own limit) are accepted
// through the ABI: one action, 2^17 history states.
TEST(ValueIteration, LongHistoriesThroughTheAbi) {
  tx::EnvSpec spec = chain_spec(1, 0.9);
  spec.actions = {"only"};
  Agent a(spec, "{}", "{optimistic: false}", 17);
  EXPECT_EQ(a.plan(1), 1u);
  std::vector<uint32_t> h(17, 0);
  double v = -1;
  const double s = 0;
  tx::PlannerRef(a.planner).action_values(&s, h.data(), 17, &v);
  EXPECT_EQ(v, 0.0);
}

TEST(ValueIteration, SweepsStopAtMaxSweepsOrTheBudget) {
  Agent a(chain_spec(3, 0.9), "{epsilon: 0, max_sweeps: 5}", "{optimistic: false}");
  tx::ModelRef(a.model).update(chain_transitions());
  EXPECT_EQ(a.plan(1000), 5u);
  EXPECT_EQ(a.plan(2), 2u);
}

// plan() continues from the previous values: once converged, one sweep
// finds nothing left to change.
TEST(ValueIteration, WarmStartsFromThePreviousValues) {
  Agent a(chain_spec(3, 0.9), kExact, "{optimistic: false}");
  tx::ModelRef(a.model).update(chain_transitions());
  EXPECT_GT(a.plan(), 10u);
  EXPECT_EQ(a.plan(), 1u);
  expect_chain_values(a, 0.9, "after a second plan()");
}

void expect_max_states_refused(const std::string& yaml, const tx::EnvSpec& spec, uint32_t k) {
  try {
    Agent a(spec, yaml, "{}", k);
    ADD_FAILURE() << "accepted " << yaml << " for " << spec.features[0].max + 1 << " cells, "
                  << spec.actions.size() << " actions and k = " << k;
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("max_states"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// cells x (actions + 1)^k histories.
TEST(ValueIteration, MaxStatesRefusesLargerTables) {
  const tx::EnvSpec three = chain_spec(3, 0.9);
  expect_max_states_refused("{max_states: 2}", three, 0);
  expect_max_states_refused("{max_states: 8}", three, 1);
  EXPECT_NO_THROW(Agent(three, "{max_states: 3}", "{}", 0));
  EXPECT_NO_THROW(Agent(three, "{max_states: 9}", "{}", 1));
  // The default refuses a million cells with k = 1.
  expect_max_states_refused("{nbins: [0]}", chain_spec(1000000, 0.9), 1);
  // With one action there are 2^k histories: 2^64 does not fit 64 bits, and
  // counting them must not wrap around to 0.
  tx::EnvSpec one_action = three;
  one_action.actions = {"only"};
  expect_max_states_refused("{}", one_action, 64);
  expect_max_states_refused("{}", one_action, 100);
}

}  // namespace

TEXPLORE_PLANNER_CONFORMANCE(ValueIterationConformance, "value_iteration", "{}", "tabular_model", "{}",
                             "two_rooms", "{}");
TEXPLORE_PLANNER_CONFORMANCE(ValueIterationTunedConformance, "value_iteration",
                             "{gamma: 0.95, epsilon: 1e-6, max_sweeps: 20, samples: 5, nbins: [0], "
                             "max_states: 1000}",
                             "tabular_model", "{known_count: 2, optimistic: false}", "two_rooms", "{}");
TEXPLORE_PLANNER_CONFORMANCE(ValueIterationParallelConformance, "value_iteration", "{mode: parallel, nbins: [0]}",
                             "tabular_model", "{nbins: [0]}", "two_rooms", "{}");
