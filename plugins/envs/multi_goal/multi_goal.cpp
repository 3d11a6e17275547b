// Multi-Goal (book Section 5.3.2, Figs 5.16/5.17; docs/domains/multi_goal.md).
// The grid, noise and seeds are shared with two_rooms and delayed_gridworld
// in common/two_room_family.hpp.
#include <memory>

#include "../common/two_room_family.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace tr = txenv::two_room;

tr::Options read_options(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  tr::Options o = tr::common_options(p, "multi_goal");
  o.multi_goal = true;
  const std::string goal = p.get_string("goal");
  o.forced_goal = goal == "random" ? -1 : goal == "g2" ? 1 : 0;
  tr::read_start(p, o);  // after multi_goal: g2 is refused as a start too
  return o;
}

class MultiGoal : public tr::WorldEnv<MultiGoal> {
 public:
  explicit MultiGoal(const tx::Context& ctx) : WorldEnv(ctx, read_options(ctx)) {}

  static tx::Info info() {
    return {
        "multi_goal", "1.0.0",
        "Multi-Goal of the book's Section 5.3.2 (Figs 5.16/5.17; "
        "docs/domains/multi_goal.md): the Two Room "
        "grid (5 x 11, ROW 0 = south, doorway (2,5), start uniform over the right room, "
        "0.8/0.1/0.1 moves, -1 per step) with two goal cells, G = (1,1) and g2 = (4,1); at each "
        "reset one of them is drawn as the active goal with probability 0.5. The active goal "
        "is not observable; entering it pays 0 and ends the episode, entering the inactive one "
        "is an ordinary -1 step. Actions take effect immediately (no delay), in the code's "
        "order NORTH, SOUTH, EAST, WEST. The book gives no seeds for this task, so there are "
        "none by default [DISAGREE: the code's class has 3; `seeds: code` gives them with their "
        "intended outcomes [CHOICE]]. Discount 0.99 and the 1000-step cap are "
        "the code's (the book states neither). Untimed. The code never wires this variant to a "
        "runner; everything here follows docs/domains/multi_goal.md.",
        {tr::stochastic_param(),
         tx::param::string("goal", "random",
                           "Active goal: random = G or g2 with probability 0.5 each episode "
                           "(the book); G = always (1,1); g2 = always (4,1) (for tests and "
                           "demonstrations).")
             .one_of("random|G|g2"),
         tx::param::string("seeds", "book",
                           "book = none (the book mentions no seeds for this task); none = none; "
                           "code = the code's 3: (2,1) SOUTH -> G, r = 0, terminal (G active); "
                           "(3,1) NORTH -> g2, r = 0, terminal (g2 active); (2,6) WEST -> doorway "
                           "(2,5), r = -1.")
             .one_of("book|code|none"),
         tr::max_steps_param(), tr::start_param(), tr::layout_param()}};
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds() != "code") return {};
    std::vector<tx::Experience> seeds{world().goal_seed(), world().goal2_seed()};
    for (tx::Experience& e : world().door_seeds()) seeds.push_back(std::move(e));
    return seeds;
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(MultiGoal)
