// Mountain Car through the real ABI, checked against docs/domains/mountain_car.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"
TEXPLORE_ENV_CONFORMANCE(MountainCarConformance, "mountain_car", "{}");

namespace {

using txenv_test::Env;

std::string start_yaml(double p, double v, const std::string& extra = "") {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "{stochastic: false, start: [%.17g, %.17g]%s%s}", p, v,
                extra.empty() ? "" : ", ", extra.c_str());
  return buf;
}

// The equations of docs/domains/mountain_car.md, written out independently.
struct Expected {
  double p, v;
  bool terminal;
};
Expected expected(double p, double v, double f, bool new_velocity) {
  double v2 = v + 0.001 * f - 0.0025 * std::cos(3 * p);
  v2 = std::min(0.07, std::max(-0.07, v2));
  double p2 = new_velocity ? p + v2 : p + v;
  if (p2 < -1.2 && v2 < 0) v2 = 0;
  p2 = std::min(0.6, std::max(-1.2, p2));
  return {p2, v2, p2 >= 0.6};
}

TEST(MountainCar, SpecMatchesDomainsMd) {
  Env env("mountain_car");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "mountain_car");
  ASSERT_EQ(s.num_features(), 2u);
  EXPECT_EQ(s.features[0].name, "POSITION");
  EXPECT_EQ(s.features[0].min, -1.2);
  EXPECT_EQ(s.features[0].max, 0.6);
  EXPECT_FALSE(s.features[0].is_integer);
  EXPECT_EQ(s.features[1].name, "VELOCITY");
  EXPECT_EQ(s.features[1].min, -0.07);
  EXPECT_EQ(s.features[1].max, 0.07);
  EXPECT_FALSE(s.features[1].is_integer);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"LEFT", "RIGHT", "NONE"}));  // book order
  EXPECT_EQ(s.reward_min, -1);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_TRUE(s.episodic);
  EXPECT_EQ(s.max_steps, 1000u);
  EXPECT_EQ(s.action_rate_hz, 10);
  EXPECT_FALSE(s.has_realtime);
  EXPECT_EQ(Env("mountain_car", "{action_order: code}").spec.actions,
            (std::vector<std::string>{"LEFT", "NONE", "RIGHT"}));
}

TEST(MountainCar, UpdateEquationsOnKnownStates) {
  const double states[][2] = {{-0.5, 0.0},   {0.3, -0.05},   {-1.0, 0.02},  {0.1, 0.069},
                              {-0.9, -0.069}, {-1.19, -0.06}, {0.55, 0.04},  {-0.2, 0.0695},
                              {0.0, 0.0},    {-1.2, 0.0},    {0.59, -0.01}, {-0.52, 0.001}};
  for (const std::string order : {"book", "code"}) {
    for (const std::string update : {"old_velocity", "new_velocity"}) {
      const bool nv = update == "new_velocity";
      for (const auto& s : states) {
        Env env("mountain_car", start_yaml(s[0], s[1], "action_order: " + order +
                                                          ", position_update: " + update));
        for (uint32_t a = 0; a < 3; ++a) {
          const double f = env.spec.actions[a] == "LEFT" ? -1 : env.spec.actions[a] == "RIGHT" ? 1 : 0;
          env.reset(5);
          ASSERT_EQ(env.obs[0], s[0]);
          ASSERT_EQ(env.obs[1], s[1]);
          const tx::StepResult r = env.step(a);
          const Expected e = expected(s[0], s[1], f, nv);
          EXPECT_NEAR(env.obs[0], e.p, 1e-12) << order << " " << update << " " << s[0] << "," << s[1] << " a=" << a;
          EXPECT_NEAR(env.obs[1], e.v, 1e-12) << order << " " << update << " " << s[0] << "," << s[1] << " a=" << a;
          EXPECT_EQ(r.terminated, e.terminal);
          EXPECT_EQ(r.reward, e.terminal ? 0.0 : -1.0);
        }
      }
    }
  }
}

TEST(MountainCar, OldVelocityIsTheDefaultAndDiffersFromNew) {
  // From (-0.5, 0.01) with RIGHT: old p' = -0.49, new p' = -0.5 + v'.
  Env old_env("mountain_car", start_yaml(-0.5, 0.01));
  Env new_env("mountain_car", start_yaml(-0.5, 0.01, "position_update: new_velocity"));
  old_env.reset(1);
  new_env.reset(1);
  old_env.step(1);
  new_env.step(1);
  EXPECT_NEAR(old_env.obs[0], -0.49, 1e-15);
  const double v2 = 0.01 + 0.001 - 0.0025 * std::cos(-1.5);
  EXPECT_NEAR(new_env.obs[0], -0.5 + v2, 1e-15);
  EXPECT_NEAR(old_env.obs[1], v2, 1e-15);
}

TEST(MountainCar, LeftWallIsInelastic) {
  Env env("mountain_car", start_yaml(-1.18, -0.05));
  env.reset(1);
  env.step(0);  // LEFT: p + v = -1.23 < -1.2 with v' < 0
  EXPECT_EQ(env.obs[0], -1.2);
  EXPECT_EQ(env.obs[1], 0.0);
}

TEST(MountainCar, GoalTerminatesWithZeroReward) {
  Env env("mountain_car", start_yaml(0.58, 0.03));
  env.reset(1);
  const tx::StepResult r = env.step(1);  // RIGHT in the book order
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.reward, 0);
  EXPECT_EQ(env.obs[0], 0.6);
  EXPECT_THROW(env.step(1), tx::Error);
}

TEST(MountainCar, NoiseIsUniformHalfUnitOnThePush) {
  // v' - (v + 0.001 f - 0.0025 cos 3p) = 0.001 U[-0.5, 0.5): mean 0, variance 1e-6/12.
  Env env("mountain_car", "{start: [-0.5, 0.0]}");
  const double base = 0.0 + 0.001 * 0 - 0.0025 * std::cos(-1.5);
  double sum = 0, sum2 = 0, lo = 1, hi = -1;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    env.step(2);  // NONE
    const double d = (env.obs[1] - base) / 0.001;
    sum += d;
    sum2 += d * d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_GE(lo, -0.5 - 1e-9);
  EXPECT_LT(hi, 0.5 + 1e-9);
  EXPECT_LT(lo, -0.49);
  EXPECT_GT(hi, 0.49);
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum2 / kN, 1.0 / 12, 0.005);
}

TEST(MountainCar, StartIsRandomEvenWithoutNoise) {
  for (const std::string yaml : {"{}", "{stochastic: false}"}) {
    Env env("mountain_car", yaml);
    double lo_p = 1, hi_p = -2, lo_v = 1, hi_v = -1, sum_p = 0;
    constexpr int kN = 20000;
    for (int i = 0; i < kN; ++i) {
      env.reset(static_cast<uint64_t>(i));
      lo_p = std::min(lo_p, env.obs[0]);
      hi_p = std::max(hi_p, env.obs[0]);
      lo_v = std::min(lo_v, env.obs[1]);
      hi_v = std::max(hi_v, env.obs[1]);
      sum_p += env.obs[0];
    }
    EXPECT_GE(lo_p, -1.2);
    EXPECT_LT(hi_p, 0.59);
    EXPECT_LT(lo_p, -1.19);
    EXPECT_GT(hi_p, 0.58);
    EXPECT_GE(lo_v, -0.07);
    EXPECT_LT(hi_v, 0.07);
    EXPECT_NEAR(sum_p / kN, (-1.2 + 0.59) / 2, 0.01);
  }
}

TEST(MountainCar, CapTruncates) {
  Env env("mountain_car", start_yaml(-0.5236, 0.0, "max_steps: 10"));
  env.reset(1);
  for (int i = 0; i < 9; ++i) ASSERT_FALSE(env.step(2).truncated);
  const tx::StepResult r = env.step(2);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

TEST(MountainCar, ResetDeterministicAndCopyContinuesIdentically) {
  Env a("mountain_car"), b("mountain_car");
  EXPECT_EQ(a.reset(77), b.reset(77));
  for (int t = 0; t < 50; ++t) {
    a.step(static_cast<uint32_t>(t % 3));
    b.step(static_cast<uint32_t>(t % 3));
  }
  ASSERT_EQ(a.obs, b.obs);
  tx::Object copy = a.obj;
  tx::EnvRef c(copy);
  std::vector<double> obs(2);
  for (int t = 0; t < 300; ++t) {
    const tx::StepResult r1 = a.step(static_cast<uint32_t>(t % 2)), r2 = c.step(static_cast<uint32_t>(t % 2), obs.data());
    ASSERT_EQ(a.obs, obs);
    ASSERT_EQ(r1.reward, r2.reward);
    if (r1.terminated || r1.truncated) break;
  }
}

TEST(MountainCar, Seeds) {
  // Book: one goal seed.
  {
    Env env("mountain_car", "{stochastic: false}");
    const auto seeds = env.seeds();
    ASSERT_EQ(seeds.size(), 1u);
    EXPECT_EQ(seeds[0].state, (std::vector<double>{0.58, 0.03}));
    EXPECT_EQ(env.spec.actions[seeds[0].action], "RIGHT");
    EXPECT_EQ(seeds[0].reward, 0);
    EXPECT_TRUE(seeds[0].terminal);
    EXPECT_EQ(seeds[0].next_state[0], 0.6);
    EXPECT_NEAR(seeds[0].next_state[1], 0.03 + 0.001 - 0.0025 * std::cos(1.74), 1e-12);
  }
  // Code: the goal seed and one per action from random states.
  {
    Env env("mountain_car", "{seeds: code, action_order: code}");
    const auto seeds = env.seeds();
    ASSERT_EQ(seeds.size(), 4u);
    EXPECT_TRUE(seeds[0].terminal);
    EXPECT_EQ(seeds[0].action, 2u);  // RIGHT in the code order
    for (uint32_t i = 1; i < 4; ++i) {
      EXPECT_EQ(seeds[i].action, i - 1);
      EXPECT_EQ(seeds[i].reward, -1);
      EXPECT_FALSE(seeds[i].terminal);
      EXPECT_GE(seeds[i].state[0], -1.2);
      EXPECT_LT(seeds[i].state[0], 0.6);
    }
    // The same object gives the same seeds again.
    const auto again = env.seeds();
    for (size_t i = 0; i < seeds.size(); ++i) EXPECT_EQ(seeds[i].next_state, again[i].next_state);
  }
  EXPECT_TRUE(Env("mountain_car", "{seeds: none}").seeds().empty());
}

// The constants are parameters: a stronger engine climbs straight up the
// hill, which the book's cannot, and the bounds follow the parameters.
TEST(MountainCar, PhysicsAreParameters) {
  auto steps_driving_right = [](const std::string& extra) {
    Env env("mountain_car", start_yaml(-0.5, 0.0, extra));
    env.reset(1);
    for (int t = 1; t <= 300; ++t)
      if (env.step(1).terminated) return t;  // RIGHT in the book's order
    return 0;
  };
  EXPECT_EQ(steps_driving_right(""), 0) << "the book's car cannot drive straight up";
  EXPECT_GT(steps_driving_right("force: 0.004"), 0);
  Env variant("mountain_car", start_yaml(-0.5, 0.0, "force: 0.002, gravity: 0.003, min_position: -1.5, "
                                                    "goal_position: 0.5, max_speed: 0.05"));
  EXPECT_EQ(variant.spec.features[0].min, -1.5);
  EXPECT_EQ(variant.spec.features[0].max, 0.5);
  EXPECT_EQ(variant.spec.features[1].max, 0.05);
  variant.reset(1);
  variant.step(1);
  const double v2 = 0.0 + 0.002 - 0.003 * std::cos(-1.5);
  EXPECT_NEAR(variant.obs[1], v2, 1e-15);
  EXPECT_NEAR(variant.obs[0], -0.5, 1e-15);  // old velocity: p' = p + v
  txenv_test::expect_refused("mountain_car", "{goal_position: -1.3}", "goal_position");
  txenv_test::expect_refused("mountain_car", "{max_speed: 0}", "max_speed");
  txenv_test::expect_refused("mountain_car", "{max_speed: 0.05, start: [0, 0.06]}", "start");
}

TEST(MountainCar, BadParametersAreRefused) {
  txenv_test::expect_refused("mountain_car", "{start: [0.6, 0]}", "start");
  txenv_test::expect_refused("mountain_car", "{start: [-1.3, 0]}", "start");
  txenv_test::expect_refused("mountain_car", "{start: [0, 0.08]}", "start");
  txenv_test::expect_refused("mountain_car", "{start: [0]}", "start");
  txenv_test::expect_refused("mountain_car", "{position_update: average}", "position_update");
  txenv_test::expect_refused("mountain_car", "{action_order: reverse}", "action_order");
  txenv_test::expect_refused("mountain_car", "{seeds: 4}", "seeds");
  txenv_test::expect_refused("mountain_car", "{max_steps: -5}", "max_steps");
  txenv_test::expect_refused("mountain_car", "{noise: 1}", "noise");
}

}  // namespace
