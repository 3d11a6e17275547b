// Arbitrary Goal (book Section 6.3.2, Table 6.4 / B.12): a haystack domain.
#include "../common/goal_grid_family.hpp"

namespace {

class ArbitraryGoal : public txenv::goal_grid::Family {
 public:
  explicit ArbitraryGoal(const tx::Context& ctx)
      : Family(ctx, txenv::goal_grid::Variant::arbitrary, "arbitrary_goal") {}
  static tx::Info info() {
    return {"arbitrary_goal", "1.0.0",
            "Arbitrary Goal of the book's Section 6.3.2 (Table B.12), a haystack domain: the grid "
            "of sensor_goal (11 x 11, -1 per step, +2 and terminal on entering the goal, 0.8/0.1/"
            "0.1 moves) with state X, Y, GOAL-ID. Each episode draws GOAL-ID uniformly from "
            "0..120 (0..n - 1 for the n goal cells of a `layout`) and puts the goal at pi(GOAL-ID), where pi is a fixed random one-to-one map "
            "from ids to cells drawn once at construction (from mapping_seed, or the object's "
            "seed), so the id says which version of the task this is but nothing about where its "
            "goal lies until it has been found. Start uniform over the other cells. Not in the "
            "original code: grid size 11 x 11 [DISAGREE/CHOICE], pi, action order EAST, WEST, "
            "NORTH, SOUTH, cap 1000 and discount 0.99 are [CHOICE]s. "
            "No seeds.",
            txenv::goal_grid::family_params(txenv::goal_grid::Variant::arbitrary)};
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(ArbitraryGoal)
