// Trap Room facts from docs/domains/trap_room.md (book Section 5.5, Table B.6).
#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {

constexpr uint32_t N = 0, E = 1, S = 2, W = 3;

// Expected reward for entering (r, c) in the chosen layout.
double expected_reward(int r, int c, bool traps) {
  if (r == 3 && c == 4) return 0.0;
  if (traps && ((r == 2 && c == 4) || (r == 5 && c == 3))) return -250.0;
  return -1.0;
}

// Drives the deterministic env from the start (0,0) to (r, c) avoiding the
// goal, checking every step's reward against the layout.
void visit_every_cell(const std::string& name, bool traps) {
  Env e(name, "{stochastic: false}");
  int traps_seen = 0;
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 9; ++c) {
      e.reset(11);
      ASSERT_EQ(e.obs, (std::vector<double>{0, 0}));
      std::vector<uint32_t> path;
      const int col_via = (c == 4 && r > 3) ? 5 : c;  // go round the goal
      for (int k = 0; k < col_via; ++k) path.push_back(E);
      for (int k = 0; k < r; ++k) path.push_back(S);
      if (col_via != c) path.push_back(W);
      if (r == 0 && c == 0) path = {E, W};
      for (size_t i = 0; i < path.size(); ++i) {
        const tx::StepResult res = e.step(path[i]);
        const int rr = static_cast<int>(e.obs[0]), cc = static_cast<int>(e.obs[1]);
        ASSERT_EQ(res.reward, expected_reward(rr, cc, traps)) << "entering (" << rr << "," << cc << ")";
        ASSERT_EQ(res.terminated, rr == 3 && cc == 4);
        ASSERT_FALSE(res.truncated);
        if (i + 1 == path.size()) {
          ASSERT_EQ(rr, r);
          ASSERT_EQ(cc, c);
          if (res.reward == -250.0) ++traps_seen;
        }
      }
    }
  }
  EXPECT_EQ(traps_seen, traps ? 2 : 0);
}

}  // namespace

TEST(TrapRoom, Spec) {
  Env e("trap_room");
  ASSERT_EQ(e.spec.num_features(), 2u);
  EXPECT_EQ(e.spec.features[0].name, "ROW");
  EXPECT_EQ(e.spec.features[1].name, "COL");
  EXPECT_TRUE(e.spec.features[0].is_integer);
  EXPECT_TRUE(e.spec.features[1].is_integer);
  EXPECT_EQ(e.spec.features[0].min, 0);
  EXPECT_EQ(e.spec.features[0].max, 6);
  EXPECT_EQ(e.spec.features[1].min, 0);
  EXPECT_EQ(e.spec.features[1].max, 8);
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "EAST", "SOUTH", "WEST"}));
  EXPECT_EQ(e.spec.reward_min, -250);
  EXPECT_EQ(e.spec.reward_max, 0);
  EXPECT_DOUBLE_EQ(e.spec.discount, 0.998);
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  // 63 cells x 4 actions = 252 state-actions (Table B.6).
  EXPECT_EQ((e.spec.features[0].max + 1) * (e.spec.features[1].max + 1) * e.spec.num_actions(), 252);
}

TEST(TrapRoom, StartsTopLeft) {
  Env e("trap_room");
  for (uint64_t s = 0; s < 20; ++s) EXPECT_EQ(e.reset(s), (std::vector<double>{0, 0}));
}

TEST(TrapRoom, LayoutTrapsAndGoal) { visit_every_cell("trap_room", true); }

TEST(TrapRoom, TrapAboveGoalThenGoal) {
  Env e("trap_room", "{stochastic: false}");
  e.reset(1);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(e.step(E).reward, -1);
  EXPECT_EQ(e.step(S).reward, -1);                  // (1,4)
  tx::StepResult r = e.step(S);                     // (2,4) = T1
  EXPECT_EQ(r.reward, -250);
  EXPECT_FALSE(r.terminated);                       // traps do not end the episode
  EXPECT_EQ(e.obs, (std::vector<double>{2, 4}));
  r = e.step(S);                                    // the goal is directly below
  EXPECT_EQ(r.reward, 0);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(e.obs, (std::vector<double>{3, 4}));
  EXPECT_THROW(e.step(S), tx::Error);               // must reset first
}

TEST(TrapRoom, PenaltyOnLeavingIsPaidByTheStepFromTheTrap) {
  Env e("trap_room", "{stochastic: false, trap_penalty: leaving}");
  e.reset(1);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(e.step(E).reward, -1);
  EXPECT_EQ(e.step(S).reward, -1);  // (1,4)
  EXPECT_EQ(e.step(S).reward, -1);  // into T1 (2,4): no penalty yet
  tx::StepResult r = e.step(S);     // from T1 into the goal
  EXPECT_EQ(r.reward, -250);
  EXPECT_TRUE(r.terminated);
  e.reset(1);
  for (int i = 0; i < 4; ++i) e.step(E);
  e.step(S);
  e.step(S);
  EXPECT_EQ(e.step(N).reward, -250);  // from T1 back to (1,4)
  EXPECT_EQ(e.step(E).reward, -1);
}

TEST(TrapRoom, BoundaryBlocksAndCostsAStep) {
  Env e("trap_room", "{stochastic: false}");
  e.reset(1);
  EXPECT_EQ(e.step(N).reward, -1);
  EXPECT_EQ(e.obs, (std::vector<double>{0, 0}));
  EXPECT_EQ(e.step(W).reward, -1);
  EXPECT_EQ(e.obs, (std::vector<double>{0, 0}));
}

TEST(TrapRoom, SlipFrequencies) {
  Env e("trap_room", "{max_steps: 200}");
  const auto st = txenv_test::move_stats(
      e, 0, 1, {{N, {-1, 0}}, {E, {0, 1}}, {S, {1, 0}}, {W, {0, -1}}}, 60000,
      [](int r, int c) { return r > 0 && r < 6 && c > 0 && c < 8; }, 21);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
  EXPECT_NEAR(st.p(1, 0) + st.p(0, 1) + st.p(0, -1), 1.0, 1e-12);  // nothing else happens
}

TEST(TrapRoom, DeterministicSwitch) {
  Env e("trap_room", "{stochastic: false, max_steps: 0}");
  const auto st = txenv_test::move_stats(
      e, 0, 1, {{N, {-1, 0}}, {E, {0, 1}}, {S, {1, 0}}, {W, {0, -1}}}, 5000,
      [](int r, int c) { return r > 0 && r < 6 && c > 0 && c < 8; }, 3);
  EXPECT_EQ(st.p(1, 0), 1.0);
}

TEST(TrapRoom, GoalSeed) {
  Env e("trap_room");
  const auto seeds = e.seeds();
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].state, (std::vector<double>{3, 3}));
  EXPECT_EQ(seeds[0].action, E);
  EXPECT_EQ(seeds[0].next_state, (std::vector<double>{3, 4}));
  EXPECT_EQ(seeds[0].reward, 0);
  EXPECT_TRUE(seeds[0].terminal);
  Env none("trap_room", "{seeds: false}");
  EXPECT_TRUE(none.seeds().empty());
}

TEST(TrapRoom, CapTruncates) {
  Env e("trap_room", "{max_steps: 5, stochastic: false}");
  e.reset(1);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(e.step(N).truncated);
  const tx::StepResult r = e.step(N);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_THROW(e.step(N), tx::Error);
  e.reset(2);
  EXPECT_FALSE(e.step(N).truncated);
}

TEST(TrapRoom, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("trap_room", "{}", 9, 500);
  Env e("trap_room");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 2000);
}

// The book's room drawn as a layout is the same world; a drawn room puts
// its start, goal, traps and seed where drawn.
TEST(TrapRoom, LayoutDrawsTheRoom) {
  const char* book_drawn =
      "{layout: ['S........', '.........', '....T....', '....G....', '.........', '...T.....', '.........']}";
  Env book("trap_room"), drawn("trap_room", book_drawn);
  EXPECT_GT(txenv_test::expect_same_world(book, drawn, 3, 3000), 0);
  EXPECT_EQ(book.seeds()[0].state, drawn.seeds()[0].state);

  Env small("trap_room", "{stochastic: false, layout: ['G.T', '..S']}");
  EXPECT_EQ(small.spec.features[0].max, 1);
  EXPECT_EQ(small.spec.features[1].max, 2);
  small.reset(1);
  EXPECT_EQ(small.obs, (std::vector<double>{1, 2}));
  EXPECT_EQ(small.step(0).reward, -250);  // NORTH into the trap (0, 2)
  small.step(3);                          // WEST to (0, 1)
  const tx::StepResult r = small.step(3); // WEST into the goal (0, 0)
  EXPECT_TRUE(r.terminated);
  const auto seeds = small.seeds();
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].state, (std::vector<double>{0, 1}));  // no west or north neighbour: from the east
  EXPECT_EQ(seeds[0].action, 3u);                          // WEST
  txenv_test::expect_refused("trap_room", "{layout: ['G..', 'S.']}", "row 1 has 2 cells");
  txenv_test::expect_refused("trap_room", "{layout: ['G.#S']}", "no walls");
  txenv_test::expect_refused("trap_room", "{layout: ['G...']}", "exactly one start");
  txenv_test::expect_refused("trap_room", "{layout: ['S...']}", "exactly one goal");
  txenv_test::expect_refused("no_trap_room", "{layout: ['S.TG']}", "no traps");
}

TEST(TrapRoom, RefusesBadParameters) {
  txenv_test::expect_refused("trap_room", "{max_steps: -1}", "max_steps");
  txenv_test::expect_refused("trap_room", "{stochastic: sometimes}", "stochastic");
  txenv_test::expect_refused("trap_room", "{traps: 3}", "traps");
  txenv_test::expect_refused("trap_room", "{trap_penalty: always}", "trap_penalty");
  txenv_test::expect_refused("no_trap_room", "{trap_penalty: leaving}", "trap_penalty");
  Env e("trap_room");
  EXPECT_THROW(e.step(4), tx::Error);  // action out of range
}

TEXPLORE_ENV_CONFORMANCE(TrapRoomConformance, "trap_room", "{}");
