// Stock Trading facts from docs/domains/stock_trading.md (book Table B.13).
#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {

// P(a stock rises | k of its sector's o stocks rose at the previous step),
// measured over `steps` seeded steps with random actions.
std::vector<double> rising_given_k(const std::string& yaml, int e, int o, long steps,
                                   std::vector<long>& samples) {
  Env env("stock_trading", yaml);
  env.reset(2024);
  tx::Rng pick(6);
  std::vector<long> rise(o + 1, 0), total(o + 1, 0);
  for (long t = 0; t < steps; ++t) {
    const std::vector<double> before = env.obs;
    env.step(pick.index(env.spec.num_actions()));
    for (int i = 0; i < e; ++i) {
      int k = 0;
      for (int j = 0; j < o; ++j) k += int(before[e + i * o + j]);
      for (int j = 0; j < o; ++j) {
        ++total[k];
        rise[k] += int(env.obs[e + i * o + j]);
      }
    }
  }
  std::vector<double> p(o + 1);
  for (int k = 0; k <= o; ++k) p[k] = total[k] ? double(rise[k]) / total[k] : -1;
  samples = total;
  return p;
}

}  // namespace

TEST(StockTrading, SpecBook) {
  Env e("stock_trading");
  const std::vector<std::string> names = {"OWN-SEC-1", "OWN-SEC-2", "OWN-SEC-3", "STOCK-1-1",
                                          "STOCK-1-2", "STOCK-2-1", "STOCK-2-2", "STOCK-3-1",
                                          "STOCK-3-2"};
  ASSERT_EQ(e.spec.num_features(), 9u);
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(e.spec.features[i].name, names[i]);
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, 1);
    EXPECT_TRUE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"BUY-SEC-1", "SELL-SEC-1", "BUY-SEC-2",
                                                       "SELL-SEC-2", "BUY-SEC-3", "SELL-SEC-3"}));
  EXPECT_EQ(e.spec.reward_min, -6);
  EXPECT_EQ(e.spec.reward_max, 6);
  EXPECT_FALSE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 0u);
  EXPECT_TRUE(e.seeds().empty());
  EXPECT_EQ((1u << 9) * e.spec.num_actions(), 3072u);  // Table B.13
}

TEST(StockTrading, SpecCodeVariant) {
  Env e("stock_trading", "{actions: code, stocks_per_sector: 3}");
  EXPECT_EQ(e.spec.num_features(), 12u);
  EXPECT_EQ(e.spec.features[11].name, "STOCK-3-3");
  EXPECT_EQ(e.spec.actions,
            (std::vector<std::string>{"TOGGLE-SEC-1", "TOGGLE-SEC-2", "TOGGLE-SEC-3", "NO-OP"}));
  EXPECT_EQ(e.spec.reward_max, 9);
}

TEST(StockTrading, RisingProbabilityBookSetting) {
  std::vector<long> n;
  const auto p = rising_given_k("{}", 3, 2, 200000, n);
  for (int k = 0; k <= 2; ++k) ASSERT_GE(n[k], 20000) << "k = " << k;
  // 0.1 + 0.8 k / o with o = 2: 0.1, 0.5, 0.9.
  EXPECT_NEAR(p[0], 0.1, 0.01);
  EXPECT_NEAR(p[1], 0.5, 0.01);
  EXPECT_NEAR(p[2], 0.9, 0.01);
}

TEST(StockTrading, RisingProbabilityThreeStocks) {
  std::vector<long> n;
  const auto p = rising_given_k("{stocks_per_sector: 3, sectors: 2}", 2, 3, 200000, n);
  for (int k = 0; k <= 3; ++k) ASSERT_GE(n[k], 20000) << "k = " << k;
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(p[k], 0.1 + 0.8 * k / 3.0, 0.012) << "k = " << k;
}

TEST(StockTrading, RewardUsesOwnershipAfterTheActionAndOldStocks) {
  Env e("stock_trading");
  e.reset(3);
  tx::Rng pick(4);
  for (int t = 0; t < 5000; ++t) {
    const std::vector<double> before = e.obs;
    const uint32_t a = pick.index(6);
    const tx::StepResult r = e.step(a);
    std::vector<int> own = {int(before[0]), int(before[1]), int(before[2])};
    own[a / 2] = a % 2 == 0 ? 1 : 0;  // BUY sets, SELL clears
    for (int i = 0; i < 3; ++i) ASSERT_EQ(e.obs[i], own[i]);
    double expected = 0;
    for (int i = 0; i < 3; ++i)
      if (own[i])
        for (int j = 0; j < 2; ++j) expected += before[3 + i * 2 + j] ? 1 : -1;
    ASSERT_EQ(r.reward, expected);
    ASSERT_FALSE(r.terminated);
    ASSERT_FALSE(r.truncated);
  }
}

TEST(StockTrading, CodeActionsToggle) {
  Env e("stock_trading", "{actions: code}");
  e.reset(8);
  const double own0 = e.obs[0];
  e.step(0);
  EXPECT_EQ(e.obs[0], 1 - own0);
  e.step(0);
  EXPECT_EQ(e.obs[0], own0);
  const std::vector<double> own = {e.obs[0], e.obs[1], e.obs[2]};
  e.step(3);  // NO-OP
  EXPECT_EQ((std::vector<double>{e.obs[0], e.obs[1], e.obs[2]}), own);
}

TEST(StockTrading, DeterministicMode) {
  Env e("stock_trading", "{stochastic: false}");
  e.reset(1);
  for (int t = 0; t < 3; ++t) e.step(0);
  // k = 2 keeps rising (0.9 > 0.5); k <= 1 falls (0.5 is not > 0.5).
  for (int i = 0; i < 3; ++i) EXPECT_EQ(e.obs[3 + 2 * i], e.obs[4 + 2 * i]);
}

TEST(StockTrading, StartBitsUniform) {
  Env e("stock_trading");
  std::vector<long> ones(9, 0);
  for (uint64_t s = 0; s < 4000; ++s) {
    e.reset(s);
    for (int i = 0; i < 9; ++i) ones[i] += long(e.obs[i]);
  }
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(ones[i] / 4000.0, 0.5, 0.03);
}

TEST(StockTrading, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("stock_trading", "{}", 9, 500);
  Env e("stock_trading");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
  txenv_test::expect_refused("stock_trading", "{sectors: 0}", "sectors");
  txenv_test::expect_refused("stock_trading", "{actions: hold}", "actions");
  EXPECT_THROW(e.step(6), tx::Error);
}

TEXPLORE_ENV_CONFORMANCE(StockTradingConformance, "stock_trading", "{}");
