// Penalty Kick surrogate facts from docs/domains/penalty_kick.md (book Table B.9).
#include <cmath>
#include <sstream>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t IN = 0, OUT = 1, KICK = 2;

std::string ball(double b) {
  std::ostringstream s;
  s << "{ball_offset_mm: " << b << "}";
  return s.str();
}

// Moves the foot from the start (12 mm) to f mm, then kicks.
tx::StepResult kick_at(Env& e, int f) {
  e.reset(1);
  while (e.obs[1] * 4 < f) EXPECT_EQ(e.step(OUT).reward, -1);
  while (e.obs[1] * 4 > f) EXPECT_EQ(e.step(IN).reward, -1);
  return e.step(KICK);
}

bool expected_score(double b, int f) {
  if (b <= 34) return f >= 8 && f <= 16;
  return f == 4 * static_cast<int>(std::floor((b - 74) / 4.4));
}
}  // namespace

TEST(PenaltyKick, Spec) {
  Env e("penalty_kick");
  ASSERT_EQ(e.spec.num_features(), 2u);
  EXPECT_EQ(e.spec.features[0].name, "X");
  EXPECT_EQ(e.spec.features[0].max, 79);
  EXPECT_EQ(e.spec.features[1].name, "FOOT-SHIFT");
  EXPECT_EQ(e.spec.features[1].max, 13);
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"MOVE-IN", "MOVE-OUT", "KICK"}));
  EXPECT_EQ(e.spec.reward_min, -20);
  EXPECT_EQ(e.spec.reward_max, 20);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());
  // 80 x 14 states x 3 actions = 3,360 (Table B.9).
  EXPECT_EQ((e.spec.features[0].max + 1) * (e.spec.features[1].max + 1) * 3, 3360);
}

TEST(PenaltyKick, BallPlacement) {
  Env e("penalty_kick");
  long near = 0, far = 0;
  for (uint64_t s = 0; s < 9000; ++s) {
    e.reset(s);
    EXPECT_EQ(e.obs[1], 3);  // f = 12 mm at the start
    const int x = int(e.obs[0]);
    // b in [0, 34] -> X 10..25; b in [74, 130] -> X 43..68; nothing between.
    ASSERT_TRUE((x >= 10 && x <= 25) || (x >= 43 && x <= 68)) << x;
    (x <= 25 ? near : far) += 1;
  }
  EXPECT_NEAR(near / 9000.0, 34.0 / 90.0, 0.02);
  EXPECT_NEAR(far / 9000.0, 56.0 / 90.0, 0.02);
}

TEST(PenaltyKick, PixelMapping) {
  for (double b : {0.0, 10.0, 30.0, 34.0, 74.0, 100.0, 130.0}) {
    Env e("penalty_kick", ball(b));
    e.reset(0);
    EXPECT_EQ(e.obs[0], std::floor(std::round(20 + 0.9 * b) / 2)) << "b = " << b;
  }
}

TEST(PenaltyKick, ScoringRule) {
  for (double b : {0.0, 5.5, 30.0, 34.0, 74.0, 76.0, 78.4, 80.0, 84.0, 90.5, 110.0, 129.9, 130.0}) {
    Env e("penalty_kick", ball(b));
    int scoring = 0;
    for (int f = 0; f <= 52; f += 4) {
      const tx::StepResult r = kick_at(e, f);
      EXPECT_TRUE(r.terminated);
      EXPECT_EQ(r.reward, expected_score(b, f) ? 20 : -2) << "b = " << b << " f = " << f;
      scoring += r.reward == 20;
    }
    EXPECT_EQ(scoring, b <= 34 ? 3 : 1) << "b = " << b;
  }
  // The book's physical-robot replay ball (30 mm) scores with no shift.
  Env e("penalty_kick", ball(30));
  e.reset(0);
  EXPECT_EQ(e.step(KICK).reward, 20);
}

TEST(PenaltyKick, HardOffsetsNeedMovingInNextToTheFallLimit) {
  Env e("penalty_kick", ball(76));  // needs f = 0: three MOVE-INs
  e.reset(0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(e.step(IN).reward, -1);
  EXPECT_EQ(e.obs[1], 0);
  EXPECT_EQ(e.step(KICK).reward, 20);
  e.reset(0);
  for (int k = 0; k < 3; ++k) e.step(IN);
  const tx::StepResult fall = e.step(IN);
  EXPECT_EQ(fall.reward, -20);
  EXPECT_TRUE(fall.terminated);
  // Falling on the other side.
  e.reset(0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(e.step(OUT).reward, -1);
  EXPECT_EQ(e.obs[1], 13);
  const tx::StepResult fall2 = e.step(OUT);
  EXPECT_EQ(fall2.reward, -20);
  EXPECT_TRUE(fall2.terminated);
  EXPECT_THROW(e.step(KICK), tx::Error);
}

TEST(PenaltyKick, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("penalty_kick", "{}", 9, 50);
  Env e("penalty_kick");
  txenv_test::expect_copy_continues_identically(e, 4, 7, 2000);
  txenv_test::expect_refused("penalty_kick", ball(50), "ball_offset_mm");
  txenv_test::expect_refused("penalty_kick", ball(131), "ball_offset_mm");
  txenv_test::expect_refused("penalty_kick", "{max_steps: x}", "max_steps");
}

TEXPLORE_ENV_CONFORMANCE(PenaltyKickConformance, "penalty_kick", "{}");
