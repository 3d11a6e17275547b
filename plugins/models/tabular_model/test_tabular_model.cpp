// Behaviour of tabular_model through the real ABI: R-MAX optimism until a
// state-action has known_count visits, the exact empirical distribution
// (counts / total) with mean reward, majority terminal flag and mean next
// state per next-state cell, k-action histories as part of the context, and
// visit statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

// x in {0, 1, 2, 3}, two actions, rewards in [-1, 2]: R-MAX's optimistic
// value is rmax / (1 - gamma) = 2 / (1 - 0.9) = 20.
tx::EnvSpec integer_spec(double discount = 0.9) {
  tx::EnvSpec s;
  s.name = "small";
  s.features = {{"x", 0, 3, true}};
  s.actions = {"a0", "a1"};
  s.reward_min = -1;
  s.reward_max = 2;
  s.discount = discount;
  return s;
}

// One continuous feature y in [0, 1]: with nbins 2, cells [0, 0.5) and [0.5, 1].
tx::EnvSpec continuous_spec() {
  tx::EnvSpec s = integer_spec();
  s.features = {{"y", 0, 1, false}};
  return s;
}

tx::Experience experience(double s, uint32_t a, double next, double r, bool terminal,
                          std::vector<uint32_t> history = {}) {
  tx::Experience e;
  e.state = {s};
  e.history = std::move(history);
  e.action = a;
  e.next_state = {next};
  e.reward = r;
  e.terminal = terminal;
  return e;
}

// The spec must outlive the model made for it.
struct Model {
  tx::EnvSpecMirror spec;
  tx::Object object;
  Model(const std::string& yaml, const tx::EnvSpec& s = integer_spec(), uint32_t k = 0)
      : spec(s) {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = 1;
    req.env = spec.c();
    req.history_length = k;
    req.instance_name = "model";
    object = texplore::conformance::runtime().create(TX_KIND_MODEL, "tabular_model", req);
  }
  tx::ModelRef ref() const { return tx::ModelRef(object); }
  void train(const std::vector<tx::Experience>& xs) const { ref().update(xs); }
  void train(const tx::Experience& x, int times = 1) const {
    for (int i = 0; i < times; ++i) ref().update({x});
  }
};

// A NaN or inf in what the model learns from is the environment's: the
// message names the env and the number, and the table is left unchanged.
TEST(TabularModel, ANonFiniteExperienceIsRefusedNamingItsEnv) {
  const Model m("{}");
  auto error = [&](const tx::Experience& x) {
    try {
      m.train(x);
    } catch (const tx::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error(experience(1, 0, NAN, -1, false)).find(
                "model: update: experience 0 (from env 'small') has a non-finite next_state[0] ('x') = nan"),
            std::string::npos);
  EXPECT_NE(error(experience(INFINITY, 0, 1, -1, false)).find("has a non-finite state[0] ('x') = inf"),
            std::string::npos);
  EXPECT_NE(error(experience(1, 0, 2, NAN, false)).find("has a non-finite reward = nan"), std::string::npos);
  double s = 1;
  EXPECT_EQ(m.ref().stats(&s, nullptr, 0, 0).visits, 0.0) << "nothing was learned";
}

struct Outcome {
  double p, reward;
  bool terminal;
  double next;
  bool operator<(const Outcome& o) const { return next < o.next; }
};

// distribution() as a list sorted by next state; `offered` false when the
// model does not offer a distribution at all.
std::vector<Outcome> outcomes(const Model& m, double s, uint32_t a, const std::vector<uint32_t>& h = {},
                              bool* offered = nullptr) {
  std::vector<double> buf;
  uint32_t count = 0;
  const bool ok = m.ref().distribution(&s, h.data(), static_cast<uint32_t>(h.size()), a, 1, buf, count);
  if (offered) *offered = ok;
  std::vector<Outcome> out;
  if (!ok) return out;
  for (uint32_t o = 0; o < count; ++o) {
    const double* row = &buf[o * 4u];
    out.push_back({row[0], row[1], row[2] > 0.5, row[3]});
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Sample {
  bool known = false;
  double next = -99, reward = -99;
  bool terminal = false;
};

Sample sample(const Model& m, double s, uint32_t a, tx::Rng& rng, const std::vector<uint32_t>& h = {}) {
  Sample x;
  x.known = m.ref().sample(&s, h.data(), static_cast<uint32_t>(h.size()), a, rng, &x.next, x.reward, x.terminal);
  return x;
}

double visits(const Model& m, double s, uint32_t a, const std::vector<uint32_t>& h = {}) {
  return m.ref().stats(&s, h.data(), static_cast<uint32_t>(h.size()), a).visits;
}

// R-MAX's prediction for an unknown state-action: an absorbing (terminal)
// jump worth rmax / (1 - gamma), staying at the queried state.
void expect_optimistic(const Model& m, double s, uint32_t a, double value, const std::string& what) {
  tx::Rng rng(1);
  const Sample x = sample(m, s, a, rng);
  EXPECT_TRUE(x.known) << what;
  EXPECT_DOUBLE_EQ(x.reward, value) << what;
  EXPECT_TRUE(x.terminal) << what;
  EXPECT_EQ(x.next, s) << what;
  const auto d = outcomes(m, s, a);
  ASSERT_EQ(d.size(), 1u) << what;
  EXPECT_EQ(d[0].p, 1.0) << what;
  EXPECT_DOUBLE_EQ(d[0].reward, value) << what;
  EXPECT_TRUE(d[0].terminal) << what;
  EXPECT_EQ(d[0].next, s) << what;
}

TEST(TabularModel, OptimisticUntilKnownCountVisits) {
  Model m("{known_count: 3}");
  const tx::Experience x = experience(1, 0, 2, 1.0, false);
  for (int visit = 0; visit < 3; ++visit) {
    expect_optimistic(m, 1, 0, 20.0, "after " + std::to_string(visit) + " visits");
    EXPECT_EQ(visits(m, 1, 0), visit);
    m.train(x);
  }
  tx::Rng rng(2);
  const Sample s = sample(m, 1, 0, rng);
  EXPECT_TRUE(s.known);
  EXPECT_EQ(s.next, 2.0);
  EXPECT_EQ(s.reward, 1.0);
  EXPECT_FALSE(s.terminal);
  const auto d = outcomes(m, 1, 0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].p, 1.0);
  EXPECT_EQ(d[0].reward, 1.0);
  EXPECT_FALSE(d[0].terminal);
  EXPECT_EQ(d[0].next, 2.0);
  // Other actions and states are still unknown.
  expect_optimistic(m, 1, 1, 20.0, "the other action");
  expect_optimistic(m, 3, 0, 20.0, "another state");
}

TEST(TabularModel, KnownAfterOneVisitByDefault) {
  Model m("{}");
  expect_optimistic(m, 0, 1, 20.0, "unvisited");
  m.train(experience(0, 1, 3, -1.0, true));
  tx::Rng rng(3);
  const Sample s = sample(m, 0, 1, rng);
  EXPECT_TRUE(s.known);
  EXPECT_EQ(s.next, 3.0);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_TRUE(s.terminal);
}

TEST(TabularModel, OptimisticValueUsesGamma) {
  expect_optimistic(Model("{gamma: 0.5}"), 2, 0, 2.0 / 0.5, "gamma 0.5");
  expect_optimistic(Model("{gamma: 0}", integer_spec(0.75)), 2, 0, 2.0 / 0.25, "gamma 0 = env discount 0.75");
  expect_optimistic(Model("{}", integer_spec(0.75)), 2, 0, 2.0 / 0.25, "default gamma");
}

TEST(TabularModel, UnknownWithoutOptimism) {
  Model m("{optimistic: false, known_count: 2}");
  const tx::Experience x = experience(2, 1, 3, 0.5, false);
  for (int visit = 0; visit < 2; ++visit) {
    tx::Rng rng(4);
    EXPECT_FALSE(sample(m, 2, 1, rng).known) << visit << " visits";
    bool offered = false;
    EXPECT_TRUE(outcomes(m, 2, 1, {}, &offered).empty()) << visit << " visits";
    EXPECT_TRUE(offered) << "an exact model offers its (empty) distribution";
    m.train(x);
  }
  tx::Rng rng(5);
  const Sample s = sample(m, 2, 1, rng);
  EXPECT_TRUE(s.known);
  EXPECT_EQ(s.next, 3.0);
  EXPECT_EQ(s.reward, 0.5);
}

// Book Sec. 6.2.2's tabular model: an unknown state-action stays where it
// is with reward 0 (not terminal) until known, while its visits count on.
TEST(TabularModel, SelfTransitionsForUnknownStateActions) {
  Model m("{optimistic: false, self_transitions: true, known_count: 2}");
  const tx::Experience x = experience(2, 1, 3, 0.5, false);
  for (int visit = 0; visit < 2; ++visit) {
    tx::Rng rng(4);
    const Sample stay = sample(m, 2, 1, rng);
    EXPECT_TRUE(stay.known) << visit << " visits";
    EXPECT_EQ(stay.next, 2.0) << visit << " visits";
    EXPECT_EQ(stay.reward, 0.0) << visit << " visits";
    EXPECT_FALSE(stay.terminal) << visit << " visits";
    const auto d = outcomes(m, 2, 1);
    ASSERT_EQ(d.size(), 1u) << visit << " visits";
    EXPECT_EQ(d[0].p, 1.0);
    EXPECT_EQ(d[0].next, 2.0);
    EXPECT_EQ(d[0].reward, 0.0);
    EXPECT_FALSE(d[0].terminal);
    EXPECT_EQ(visits(m, 2, 1), visit);
    m.train(x);
  }
  tx::Rng rng(5);
  const Sample s = sample(m, 2, 1, rng);
  EXPECT_EQ(s.next, 3.0);
  EXPECT_EQ(s.reward, 0.5);
}

TEST(TabularModel, SelfTransitionsWithOptimismRefusedNamingTheKey) {
  try {
    Model m("{optimistic: true, self_transitions: true}");
    ADD_FAILURE() << "accepted both";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("self_transitions"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// Three next states seen 5, 3 and 2 times: probabilities 0.5, 0.3 and 0.2,
// each with its own reward and terminal flag, in distribution() and in the
// frequencies of sample().
TEST(TabularModel, EmpiricalDistributionOfStochasticTransitions) {
  Model m("{known_count: 10, optimistic: false}");
  const tx::Experience to2 = experience(1, 1, 2, 1.0, false);
  const tx::Experience to0 = experience(1, 1, 0, -1.0, true);
  const tx::Experience to3 = experience(1, 1, 3, 0.5, false);
  m.train({to2, to0, to3, to2});
  m.train(to0, 2);
  m.train({to2, to3, to2, to2});
  EXPECT_EQ(visits(m, 1, 1), 10.0);
  const auto d = outcomes(m, 1, 1);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].next, 0.0);
  EXPECT_DOUBLE_EQ(d[0].p, 0.3);
  EXPECT_EQ(d[0].reward, -1.0);
  EXPECT_TRUE(d[0].terminal);
  EXPECT_EQ(d[1].next, 2.0);
  EXPECT_DOUBLE_EQ(d[1].p, 0.5);
  EXPECT_EQ(d[1].reward, 1.0);
  EXPECT_FALSE(d[1].terminal);
  EXPECT_EQ(d[2].next, 3.0);
  EXPECT_DOUBLE_EQ(d[2].p, 0.2);
  EXPECT_EQ(d[2].reward, 0.5);
  EXPECT_FALSE(d[2].terminal);

  tx::Rng rng(6);
  const int n = 20000;
  int count[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Sample s = sample(m, 1, 1, rng);
    ASSERT_TRUE(s.known);
    ASSERT_TRUE(s.next == 0 || s.next == 2 || s.next == 3) << s.next;
    const auto& o = d[s.next == 0 ? 0 : s.next == 2 ? 1 : 2];
    ASSERT_EQ(s.reward, o.reward) << "next " << s.next;
    ASSERT_EQ(s.terminal, o.terminal) << "next " << s.next;
    ++count[static_cast<int>(s.next)];
  }
  for (const auto& o : d) {
    const double sd = std::sqrt(n * o.p * (1 - o.p));
    EXPECT_NEAR(count[static_cast<int>(o.next)], n * o.p, 5 * sd) << "next " << o.next;
  }
}

// Outcomes that land in the same next-state cell are merged: the mean
// reward, and terminal when most of them were.
TEST(TabularModel, MeanRewardAndMajorityTerminalPerOutcome) {
  Model m("{}");
  m.train({experience(2, 0, 3, 1.0, true), experience(2, 0, 3, 0.0, false), experience(2, 0, 3, 2.0, true)});
  m.train({experience(2, 1, 1, -1.0, true), experience(2, 1, 1, 0.0, false), experience(2, 1, 1, 0.5, false)});
  auto d = outcomes(m, 2, 0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].reward, 1.0);
  EXPECT_TRUE(d[0].terminal) << "2 of 3 ended the episode";
  d = outcomes(m, 2, 1);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].reward, -0.5 / 3);
  EXPECT_FALSE(d[0].terminal) << "1 of 3 ended the episode";
  tx::Rng rng(7);
  const Sample s = sample(m, 2, 0, rng);
  EXPECT_DOUBLE_EQ(s.reward, 1.0);
  EXPECT_TRUE(s.terminal);
}

// A continuous feature is cut into nbins cells: states in one cell share
// their counts, and an outcome is reported at the mean of its next states.
TEST(TabularModel, ContinuousStatesShareCellsAndReportMeanNextState) {
  Model m("{nbins: [2], optimistic: false}", continuous_spec());
  m.train({experience(0.1, 0, 0.6, 0, false), experience(0.2, 0, 0.8, 0, false),
           experience(0.3, 0, 0.2, 0, false)});
  EXPECT_EQ(visits(m, 0.45, 0), 3.0);
  EXPECT_EQ(visits(m, 0.55, 0), 0.0);
  const auto d = outcomes(m, 0.45, 0);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d[0].next, 0.2);
  EXPECT_DOUBLE_EQ(d[0].p, 1.0 / 3);
  EXPECT_DOUBLE_EQ(d[1].next, 0.7);
  EXPECT_DOUBLE_EQ(d[1].p, 2.0 / 3);
  tx::Rng rng(8);
  EXPECT_FALSE(sample(m, 0.75, 0, rng).known);
}

// With k = 1 the previous action is part of the context; an empty history
// (start of an episode) is a context of its own, not "action 0".
TEST(TabularModel, HistoryIsPartOfTheContext) {
  Model m("{optimistic: false}", integer_spec(), 1);
  m.train({experience(1, 0, 2, 0.0, false, {0}), experience(1, 0, 3, 1.0, false, {1}),
           experience(1, 0, 0, -1.0, false, {})});
  m.train(experience(1, 0, 3, 1.0, false, {1}));
  struct Case {
    std::vector<uint32_t> h;
    double next, reward, visits;
  };
  for (const Case& c : {Case{{0}, 2, 0.0, 1}, Case{{1}, 3, 1.0, 2}, Case{{}, 0, -1.0, 1}}) {
    const std::string what = c.h.empty() ? "no history" : "history [" + std::to_string(c.h[0]) + "]";
    const auto d = outcomes(m, 1, 0, c.h);
    ASSERT_EQ(d.size(), 1u) << what;
    EXPECT_EQ(d[0].next, c.next) << what;
    EXPECT_EQ(d[0].reward, c.reward) << what;
    EXPECT_EQ(visits(m, 1, 0, c.h), c.visits) << what;
  }
  EXPECT_TRUE(outcomes(m, 1, 1, {0}).empty());
}

TEST(TabularModel, LongerHistoriesDistinguishEveryPosition) {
  Model m("{optimistic: false}", integer_spec(), 2);
  m.train({experience(0, 1, 1, 0.0, false, {1}), experience(0, 1, 2, 0.0, false, {1, 0}),
           experience(0, 1, 3, 0.0, false, {0, 1})});
  for (const auto& [h, next] : std::vector<std::pair<std::vector<uint32_t>, double>>{
           {{1}, 1.0}, {{1, 0}, 2.0}, {{0, 1}, 3.0}}) {
    const auto d = outcomes(m, 0, 1, h);
    ASSERT_EQ(d.size(), 1u) << "history of " << h.size();
    EXPECT_EQ(d[0].next, next) << "history of " << h.size();
  }
  EXPECT_TRUE(outcomes(m, 0, 1, {1, 1}).empty());
  EXPECT_TRUE(outcomes(m, 0, 1, {0}).empty());
}

TEST(TabularModel, StatsReportVisitsAndNovelty) {
  Model m("{known_count: 4}");
  m.train(experience(3, 1, 2, 0.0, false), 3);
  const double s = 3, other = 2;
  tx::ModelStats st = m.ref().stats(&s, nullptr, 0, 1);
  EXPECT_EQ(st.visits, 3.0);
  EXPECT_EQ(st.novelty, 0.0);
  st = m.ref().stats(&other, nullptr, 0, 1);
  EXPECT_EQ(st.visits, 0.0);
  EXPECT_EQ(st.novelty, 1.0);
}

void expect_nbins_refused(const std::string& yaml, const tx::EnvSpec& spec, uint32_t k = 0) {
  try {
    Model m(yaml, spec, k);
    ADD_FAILURE() << "accepted " << yaml;
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("nbins"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(TabularModel, BadNbinsRefused) {
  expect_nbins_refused("{nbins: [2, 2]}", integer_spec());   // one feature
  expect_nbins_refused("{nbins: [0]}", continuous_spec());  // 0 = per integer value only
}

// 2^32 cells x 3^41 histories x 2 actions do not fit the 64-bit key: refused
// rather than merging cells; the same grid with a short history is fine.
TEST(TabularModel, AKeySpaceBeyond64BitsIsRefused) {
  expect_nbins_refused("{nbins: [4294967295]}", continuous_spec(), 41);
  EXPECT_NO_THROW(Model("{nbins: [4294967295]}", continuous_spec(), 2));
}

}  // namespace

TEXPLORE_MODEL_CONFORMANCE(TabularModelConformance, "tabular_model", "{}", "two_rooms", "{}", 0);
TEXPLORE_MODEL_CONFORMANCE(TabularModelStochasticHistoryConformance, "tabular_model",
                           "{known_count: 3, optimistic: false, nbins: [0], gamma: 0.5}", "taxi",
                           "{stochastic: true}", 2);
