// Cart-Pole through the real ABI, checked against docs/domains/cart_pole.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"
TEXPLORE_ENV_CONFORMANCE(CartPoleConformance, "cart_pole", "{}");

namespace {

using txenv_test::Env;
using V4 = std::vector<double>;

std::string start_yaml(const V4& s, const std::string& extra = "") {
  char buf[320];
  std::snprintf(buf, sizeof(buf), "{stochastic: false, start: [%.17g, %.17g, %.17g, %.17g]%s%s}",
                s[0], s[1], s[2], s[3], extra.empty() ? "" : ", ", extra.c_str());
  return buf;
}

// The step of docs/domains/cart_pole.md, written out independently of the plugin.
struct Constants {
  double g = 9.8, mc = 1.0, mp = 0.1, l = 0.5, tau = 0.02;
};
V4 expected(const V4& s, double force, const Constants& k = {}) {
  const double g = k.g, mp = k.mp, M = k.mc + k.mp, l = k.l, tau = k.tau, pi = std::acos(-1.0);
  double x = s[0], xd = s[1], th = s[2], thd = s[3];
  const double tmp = (force + mp * l * thd * thd * std::sin(th)) / M;
  const double thacc =
      (g * std::sin(th) - std::cos(th) * tmp) / (l * (4.0 / 3.0 - mp * std::cos(th) * std::cos(th) / M));
  const double xacc = tmp - mp * l * thacc * std::cos(th) / M;
  x += tau * xd;
  xd += tau * xacc;
  th += tau * thd;
  thd += tau * thacc;
  while (th >= pi) th -= 2 * pi;
  while (th < -pi) th += 2 * pi;
  xd = std::min(3.0, std::max(-3.0, xd));
  thd = std::min(pi, std::max(-pi, thd));
  return {x, xd, th, thd};
}

bool failed(const V4& s) { return std::fabs(s[2]) > 12 * 0.01745329 || std::fabs(s[0]) > 2.4; }

TEST(CartPole, SpecMatchesDomainsMd) {
  Env env("cart_pole");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "cart_pole");
  ASSERT_EQ(s.num_features(), 4u);
  const char* names[] = {"CART-POS", "CART-VEL", "POLE-POS", "POLE-VEL"};
  const double lo[] = {-2.5, -3, -0.2094, -M_PI}, hi[] = {2.5, 3, 0.2094, M_PI};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.features[i].name, names[i]);
    EXPECT_NEAR(s.features[i].min, lo[i], 1e-4);
    EXPECT_NEAR(s.features[i].max, hi[i], 1e-4);
    EXPECT_FALSE(s.features[i].is_integer);
  }
  EXPECT_NEAR(s.features[2].max, 12 * M_PI / 180, 1e-7);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"LEFT", "RIGHT"}));
  EXPECT_EQ(s.reward_min, 0);
  EXPECT_EQ(s.reward_max, 1);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_TRUE(s.episodic);
  EXPECT_EQ(s.max_steps, 1000u);
  EXPECT_EQ(s.action_rate_hz, 50);
  EXPECT_FALSE(s.has_realtime);
}

TEST(CartPole, UpdateEquationsOnKnownStates) {
  const V4 states[] = {{0, 0, 0, 0},          {0.1, -0.2, 0.05, 0.3},   {-1.0, 1.5, -0.1, -1.0},
                       {2.0, 2.9, 0.2, 3.0},   {-2.3, -2.99, -0.2, -3.1}, {0.5, 0.5, 0.0625, -0.0625},
                       {2.39, 1.0, 0.0, 0.0},  {0.0, 0.0, 0.2094, 2.0}};
  for (const V4& s : states) {
    Env env("cart_pole", start_yaml(s));
    for (uint32_t a = 0; a < 2; ++a) {
      env.reset(3);
      ASSERT_EQ(env.obs, s);
      const tx::StepResult r = env.step(a);
      const V4 e = expected(s, a == 0 ? -10.0 : 10.0);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(env.obs[i], e[i], 1e-12) << "feature " << i << " a=" << a;
      EXPECT_EQ(r.terminated, failed(e));
      EXPECT_EQ(r.reward, 1.0);  // book: +1 on every step, the failing one included
    }
  }
}

TEST(CartPole, FailureAndFailReward) {
  // (2.39, 1.0, 0, 0): x' = 2.41 > 2.4 fails.
  for (const std::string mode : {"book", "code"}) {
    Env env("cart_pole", start_yaml({2.39, 1.0, 0, 0}, "fail_reward: " + mode));
    env.reset(1);
    const tx::StepResult r = env.step(1);
    EXPECT_TRUE(r.terminated);
    EXPECT_FALSE(r.truncated);
    EXPECT_EQ(r.reward, mode == "book" ? 1.0 : 0.0);
    EXPECT_THROW(env.step(0), tx::Error);
  }
  // Pole beyond 12 degrees fails.
  Env pole("cart_pole", start_yaml({0, 0, 0.2, 1.0}, "fail_reward: code"));
  pole.reset(1);
  const tx::StepResult r = pole.step(0);
  EXPECT_GT(pole.obs[2], 12 * 0.01745329);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0);
}

TEST(CartPole, TimeLimitTruncates) {
  // Alternating pushes from rest keep the pole up for 1000 steps? Not
  // guaranteed; use a short cap and a state that cannot fail within it.
  Env env("cart_pole", start_yaml({0, 0, 0, 0}, "max_steps: 3"));
  env.reset(1);
  EXPECT_FALSE(env.step(0).truncated);
  EXPECT_FALSE(env.step(1).truncated);
  const tx::StepResult r = env.step(0);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.reward, 1);
}

TEST(CartPole, DeterministicStartIsZeroStochasticStartIsUniform) {
  Env det("cart_pole", "{stochastic: false}");
  EXPECT_EQ(det.reset(9), (V4{0, 0, 0, 0}));
  Env env("cart_pole");
  V4 lo(4, 1), hi(4, -1), sum(4, 0);
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    for (int k = 0; k < 4; ++k) {
      lo[k] = std::min(lo[k], env.obs[k]);
      hi[k] = std::max(hi[k], env.obs[k]);
      sum[k] += env.obs[k];
    }
  }
  const double half[] = {0.5, 0.5, 0.0625, 0.0625};
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(lo[k], -half[k]);
    EXPECT_LT(hi[k], half[k]);
    EXPECT_LT(lo[k], -0.99 * half[k]);
    EXPECT_GT(hi[k], 0.99 * half[k]);
    EXPECT_NEAR(sum[k] / kN, 0.0, 0.02 * half[k]);
  }
}

TEST(CartPole, ForceNoiseIsTenTimesUniformHalf) {
  // From rest, x_dot' = tau * x_acc with x_acc linear in F: recover F.
  Env env("cart_pole", "{start: [0, 0, 0, 0]}");
  // At theta = 0: tmp = F / M, theta_acc = -tmp / (l (4/3 - mp/M)),
  // x_acc = tmp - mp l theta_acc / M.
  const double M = 1.1, mp = 0.1, l = 0.5;
  const double per_force = (1 / M) * (1 + mp / (M * (4.0 / 3.0 - mp / M)));
  double lo = 1e9, hi = -1e9, sum = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    env.step(1);
    const double f = env.obs[1] / 0.02 / per_force;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    sum += f;
  }
  (void)l;
  EXPECT_GE(lo, 5.0 - 1e-9);
  EXPECT_LT(hi, 15.0 + 1e-9);
  EXPECT_LT(lo, 5.1);
  EXPECT_GT(hi, 14.9);
  EXPECT_NEAR(sum / kN, 10.0, 0.05);
}

TEST(CartPole, ResetDeterministicAndCopyContinuesIdentically) {
  Env a("cart_pole"), b("cart_pole");
  EXPECT_EQ(a.reset(5), b.reset(5));
  a.step(0);
  b.step(0);
  ASSERT_EQ(a.obs, b.obs);
  tx::Object copy = a.obj;
  tx::EnvRef c(copy);
  V4 obs(4);
  for (int t = 0; t < 200; ++t) {
    const uint32_t act = a.obs[2] > 0 ? 1 : 0;
    const tx::StepResult r1 = a.step(act), r2 = c.step(act, obs.data());
    ASSERT_EQ(a.obs, obs) << "step " << t;
    ASSERT_EQ(r1.terminated, r2.terminated);
    if (r1.terminated || r1.truncated) break;
  }
}

TEST(CartPole, Seeds) {
  EXPECT_TRUE(Env("cart_pole").seeds().empty());
  EXPECT_TRUE(Env("cart_pole", "{seeds: none}").seeds().empty());
  Env env("cart_pole", "{seeds: code, stochastic: false, fail_reward: code}");
  const auto seeds = env.seeds();
  ASSERT_EQ(seeds.size(), 4u);
  const V4 states[] = {{-2.4, -0.1, 0, 0}, {2.4, 0.2, 0.1, 0.2}, {0.4, 0.3, 0.2, 0.3}, {-0.3, 0.05, -0.2, -0.4}};
  const uint32_t actions[] = {0, 1, 0, 1};
  const double rewards[] = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(seeds[i].state, states[i]);
    EXPECT_EQ(seeds[i].action, actions[i]);
    EXPECT_EQ(seeds[i].reward, rewards[i]) << i;
    EXPECT_EQ(seeds[i].terminal, i < 2) << i;
    const V4 e = expected(states[i], actions[i] == 0 ? -10.0 : 10.0);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(seeds[i].next_state[k], e[k], 1e-12);
  }
}

// The physical constants are parameters: one step of a heavier, longer
// pole with a weaker push and a finer time step follows the same equations
// with those constants, and the action rate follows tau.
TEST(CartPole, PhysicsAreParameters) {
  const V4 s0 = {0.1, -0.2, 0.05, 0.3};
  Constants k;
  k.g = 9.81;
  k.mc = 2.0;
  k.mp = 0.3;
  k.l = 1.0;
  k.tau = 0.01;
  Env env("cart_pole", start_yaml(s0, "gravity: 9.81, cart_mass: 2, pole_mass: 0.3, pole_half_length: 1, "
                                      "force: 5, tau: 0.01"));
  EXPECT_DOUBLE_EQ(env.spec.action_rate_hz, 100.0);
  EXPECT_EQ(Env("cart_pole").spec.action_rate_hz, 50.0);
  env.reset(1);
  env.step(1);
  const V4 e = expected(s0, 5.0, k);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(env.obs[i], e[i], 1e-12) << "feature " << i;
  txenv_test::expect_refused("cart_pole", "{pole_mass: 0}", "pole_mass");
  txenv_test::expect_refused("cart_pole", "{tau: -0.01}", "tau");
}

TEST(CartPole, BadParametersAreRefused) {
  txenv_test::expect_refused("cart_pole", "{start: [2.5, 0, 0, 0]}", "start");
  txenv_test::expect_refused("cart_pole", "{start: [0, 0, 0.3, 0]}", "start");
  txenv_test::expect_refused("cart_pole", "{start: [0, 4, 0, 0]}", "start");
  txenv_test::expect_refused("cart_pole", "{start: [0, 0, 0]}", "start");
  txenv_test::expect_refused("cart_pole", "{fail_reward: -1}", "fail_reward");
  txenv_test::expect_refused("cart_pole", "{seeds: yes}", "seeds");
  txenv_test::expect_refused("cart_pole", "{max_steps: x}", "max_steps");
}

}  // namespace
