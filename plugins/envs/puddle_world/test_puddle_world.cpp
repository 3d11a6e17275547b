// Puddle World facts from docs/domains/puddle_world.md.
#include <cmath>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t N = 0, E = 1, S = 2, W = 3;

// The test's own distance to a segment.
double seg(double x, double y, double x0, double y0, double x1, double y1) {
  const double vx = x1 - x0, vy = y1 - y0;
  double t = ((x - x0) * vx + (y - y0) * vy) / (vx * vx + vy * vy);
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return std::hypot(x - (x0 + t * vx), y - (y0 + t * vy));
}
double expected_reward(double x, double y) {
  double r = -1;
  const double d1 = seg(x, y, 0.10, 0.75, 0.45, 0.75), d2 = seg(x, y, 0.45, 0.40, 0.45, 0.80);
  if (d1 < 0.1) r -= 400 * (0.1 - d1);
  if (d2 < 0.1) r -= 400 * (0.1 - d2);
  return r;
}
}  // namespace

TEST(PuddleWorld, Spec) {
  Env e("puddle_world");
  ASSERT_EQ(e.spec.num_features(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, 1);
    EXPECT_FALSE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "EAST", "SOUTH", "WEST"}));
  EXPECT_EQ(e.spec.reward_min, -81);
  EXPECT_EQ(e.spec.reward_max, -1);
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());
}

TEST(PuddleWorld, StartOutsideTheGoal) {
  Env e("puddle_world");
  double sx = 0;
  for (uint64_t s = 0; s < 5000; ++s) {
    e.reset(s);
    ASSERT_LT(e.obs[0] + e.obs[1], 1.9);
    ASSERT_TRUE(e.obs[0] >= 0 && e.obs[0] <= 1 && e.obs[1] >= 0 && e.obs[1] <= 1);
    sx += e.obs[0];
  }
  EXPECT_NEAR(sx / 5000, 0.5, 0.02);
}

TEST(PuddleWorld, DeterministicMovesAndClipping) {
  Env e("puddle_world", "{stochastic: false}");
  e.reset(2);
  const double x0 = e.obs[0], y0 = e.obs[1];
  e.step(W);
  EXPECT_NEAR(e.obs[0], std::max(0.0, x0 - 0.05), 1e-12);
  EXPECT_EQ(e.obs[1], y0);
  for (int k = 0; k < 30; ++k) e.step(S);
  EXPECT_EQ(e.obs[1], 0.0);  // clipped to the square
  for (int k = 0; k < 30; ++k) e.step(W);
  EXPECT_EQ(e.obs[0], 0.0);
}

TEST(PuddleWorld, PuddlePenaltiesEverywhere) {
  Env e("puddle_world", "{max_steps: 0}");
  tx::Rng pick(5);
  e.reset(1);
  int wet = 0, both = 0;
  for (int i = 0; i < 100000; ++i) {
    const tx::StepResult r = e.step(pick.index(4));
    ASSERT_NEAR(r.reward, expected_reward(e.obs[0], e.obs[1]), 1e-9)
        << "at (" << e.obs[0] << ", " << e.obs[1] << ")";
    ASSERT_GE(r.reward, -81);
    ASSERT_LE(r.reward, -1);
    wet += r.reward < -1;
    both += seg(e.obs[0], e.obs[1], 0.10, 0.75, 0.45, 0.75) < 0.1 &&
            seg(e.obs[0], e.obs[1], 0.45, 0.40, 0.45, 0.80) < 0.1;
    ASSERT_EQ(r.terminated, e.obs[0] + e.obs[1] >= 1.9);
    if (r.terminated) e.reset(100 + i);
  }
  EXPECT_GT(wet, 1000);
  EXPECT_GT(both, 50);  // the overlap where both penalties add
}

TEST(PuddleWorld, GoalCorner) {
  Env e("puddle_world", "{stochastic: false}");
  e.reset(3);
  tx::StepResult r;
  int steps = 0;
  while (!r.terminated && steps < 100) {
    r = e.step(steps % 2 ? N : E);
    ++steps;
    if (!r.terminated) {
      EXPECT_LT(e.obs[0] + e.obs[1], 1.9);
    }
  }
  EXPECT_TRUE(r.terminated);
  EXPECT_GE(e.obs[0] + e.obs[1], 1.9);
  EXPECT_EQ(r.reward, -1);
}

TEST(PuddleWorld, MoveNoise) {
  Env e("puddle_world", "{max_steps: 0}");
  double sum_dx = 0, sum_dy = 0, sq_dx = 0, sq_dy = 0;
  long n = 0;
  tx::Rng pick(9);
  e.reset(4);
  while (n < 30000) {
    const double x = e.obs[0], y = e.obs[1];
    const bool north = pick.bernoulli(0.5);
    const tx::StepResult r = e.step(north ? N : S);
    if (x > 0.1 && x < 0.9 && y > 0.1 && y < 0.9) {
      const double dx = e.obs[0] - x, dy = (e.obs[1] - y) * (north ? 1 : -1);
      sum_dx += dx;
      sum_dy += dy;
      sq_dx += dx * dx;
      sq_dy += (dy - 0.05) * (dy - 0.05);
      ++n;
    }
    if (r.terminated) e.reset(n + 7);
  }
  EXPECT_NEAR(sum_dx / n, 0.0, 0.0005);
  EXPECT_NEAR(sum_dy / n, 0.05, 0.0005);
  EXPECT_NEAR(std::sqrt(sq_dx / n), 0.01, 0.0005);
  EXPECT_NEAR(std::sqrt(sq_dy / n), 0.01, 0.0005);
}

TEST(PuddleWorld, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("puddle_world", "{}", 9, 500);
  Env e("puddle_world");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
  txenv_test::expect_refused("puddle_world", "{noise_sd: -0.1}", "noise_sd");
  txenv_test::expect_refused("puddle_world", "{puddles: 3}", "puddles");
}

TEXPLORE_ENV_CONFORMANCE(PuddleWorldConformance, "puddle_world", "{}");
