// Behaviour of the boltzmann explorer through the real ABI: action
// frequencies at a temperature equal exp(Q/tau)/sum exp(Q/tau) (fixed seeds,
// a 5-sigma binomial bound), the limits of small and large tau, values far
// beyond exp's range, and the refusal of tau <= 0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

constexpr uint32_t kActions = 4;
const double kValues[kActions] = {0.0, 0.1, 0.25, -0.3};
const double kState[1] = {0};
constexpr int kDraws = 20000;

struct Explorer {
  txexplorer_test::Crafted crafted{
      txexplorer_test::grid_spec({"a0", "a1", "a2", "a3"}, -1, 1, {{"x", 0, 3, true}})};
  tx::Object object;
  explicit Explorer(const std::string& yaml) : object(crafted.explorer("boltzmann", yaml)) {}
  std::vector<int> counts(uint64_t seed, const double* values = kValues) const {
    tx::Rng rng(seed);
    std::vector<int> c(kActions, 0);
    for (int i = 0; i < kDraws; ++i) ++c[tx::ExplorerRef(object).choose(kState, values, kActions, rng)];
    return c;
  }
};

// exp(Q/tau) / sum exp(Q/tau), written out.
std::vector<double> softmax(const double* q, double tau) {
  std::vector<double> p(kActions);
  double z = 0;
  for (uint32_t a = 0; a < kActions; ++a) z += p[a] = std::exp(q[a] / tau);
  for (double& x : p) x /= z;
  return p;
}

void expect_frequencies(const std::vector<int>& counts, const std::vector<double>& p, const std::string& what) {
  for (uint32_t a = 0; a < kActions; ++a) {
    const double sd = std::sqrt(kDraws * p[a] * (1 - p[a]));
    EXPECT_NEAR(counts[a], kDraws * p[a], 5 * sd + 1e-9)
        << what << ", action " << a << ": " << counts[a] << " of " << kDraws << ", expected p = " << p[a];
  }
}

TEST(Boltzmann, FrequenciesAreTheSoftMaxAtTheBooksTau) {
  Explorer e("{}");  // tau 0.2
  const auto p = softmax(kValues, 0.2);
  // The rule has to matter at this tau: no action near certainty or never.
  for (double x : p) EXPECT_GT(x, 0.03);
  expect_frequencies(e.counts(41), p, "tau 0.2");
}

TEST(Boltzmann, FrequenciesFollowTau) {
  for (double tau : {0.05, 1.0, 3.0}) {
    Explorer e("{tau: " + std::to_string(tau) + "}");
    expect_frequencies(e.counts(42), softmax(kValues, tau), "tau " + std::to_string(tau));
  }
}

TEST(Boltzmann, SmallTauIsGreedyLargeTauUniform) {
  Explorer cold("{tau: 1e-6}");
  EXPECT_EQ(cold.counts(43)[2], kDraws);
  Explorer hot("{tau: 1e9}");
  expect_frequencies(hot.counts(44), std::vector<double>(kActions, 0.25), "tau 1e9");
}

TEST(Boltzmann, HugeValuesNeitherOverflowNorLoseTheChoice) {
  Explorer e("{tau: 0.2}");
  const double huge[kActions] = {1e6, 1e6 + 0.1, 1e6 + 0.25, 1e6 - 0.3};
  expect_frequencies(e.counts(45, huge), softmax(kValues, 0.2), "values near 1e6");
  const double spread[kActions] = {-1e300, 1e300, 0, 5};
  EXPECT_EQ(e.counts(46, spread)[1], kDraws);
}

TEST(Boltzmann, NonPositiveTauRefusedNamingTheKey) {
  for (const char* bad : {"{tau: 0}", "{tau: -1}"}) {
    try {
      Explorer e(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const tx::Error& err) {
      const std::string what = err.what();
      EXPECT_EQ(err.status(), TX_ERR_PARAMETER) << what;
      EXPECT_NE(what.find("agent.explorer"), std::string::npos) << what;
      EXPECT_NE(what.find("tau"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(BoltzmannConformance, "boltzmann", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(BoltzmannHotConformance, "boltzmann", "{tau: 5}", "taxi", "{}");
