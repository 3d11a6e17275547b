// Two Room (book Section 6.4; docs/domains/two_rooms.md). The grid, noise and
// seeds are shared with delayed_gridworld and multi_goal in
// common/two_room_family.hpp.
#include <memory>

#include "../common/two_room_family.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace tr = txenv::two_room;

tr::Options read_options(const tx::Context& ctx) {
  tr::Options o = tr::common_options(ctx.params(), "two_rooms");
  tr::read_start(ctx.params(), o);
  return o;
}

class TwoRooms : public tr::WorldEnv<TwoRooms> {
 public:
  explicit TwoRooms(const tx::Context& ctx) : WorldEnv(ctx, read_options(ctx)) {}

  static tx::Info info() {
    return {
        "two_rooms", "1.0.0",
        "Two Room of the book's Section 6.4 (docs/domains/two_rooms.md): a 5 x 11 grid (ROW 0 = "
        "south) of two 5 x 5 rooms joined by a doorway at (2,5); column 5 is wall elsewhere; 51 "
        "reachable cells. Start uniform over the right room (ROW ~ U{0..4}, COL ~ U{6..10}); goal "
        "(1,1), terminal; reward -1 per step, 0 on the step entering the goal. Moves succeed with "
        "probability 0.8 and slip to either perpendicular direction with 0.1 each; walls and the "
        "boundary leave the agent in place. Actions in the code's index order NORTH, SOUTH, "
        "EAST, WEST [DISAGREE: the book's tables list N, E, S, W; its Section 5.3.2 text uses "
        "the code order]. Reported bounds ROW [0,5], COL [0,10] as in the code. Discount 0.99 "
        "and the 1000-step cap are the code's (the book states neither). Seeds: none by default, "
        "as the book (making it a haystack domain) [DISAGREE: the code always gives its 2 seeds; "
        "`seeds: code` gives them, each with its intended outcome as for Delayed Gridworld "
        "(docs/domains/delayed_gridworld.md [CHOICE])]. Untimed (action_rate_hz 0).",
        {tr::stochastic_param(),
         tx::param::string("seeds", "book",
                           "Seed experiences. book = none (Section 6.4); none = none; code = the "
                           "code's 2 seeds: (2,1) SOUTH -> (1,1) goal, r = 0, terminal, and (2,6) "
                           "WEST -> doorway (2,5), r = -1, both with the intended outcome.")
             .one_of("book|code|none"),
         tr::max_steps_param(), tr::start_param(), tr::layout_param()}};
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds() != "code") return {};
    std::vector<tx::Experience> seeds{world().goal_seed()};
    for (tx::Experience& e : world().door_seeds()) seeds.push_back(std::move(e));
    return seeds;
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TwoRooms)
