// Delayed Gridworld (book Section 5.3.2, Table 5.5/B.5;
// docs/domains/delayed_gridworld.md).
// The grid, noise and seeds are shared with two_rooms and multi_goal in
// common/two_room_family.hpp.
#include <memory>

#include "../common/two_room_family.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace tr = txenv::two_room;

tr::Options read_options(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  tr::Options o = tr::common_options(p, "delayed_gridworld");
  o.delay = p.get<uint32_t>("delay");
  o.placeholder_reward = p.get_string("placeholder_reward") == "code" ? 0.0 : -1.0;
  tr::read_start(p, o);
  return o;
}

class DelayedGridworld : public tr::WorldEnv<DelayedGridworld> {
 public:
  explicit DelayedGridworld(const tx::Context& ctx) : WorldEnv(ctx, read_options(ctx)) {}

  static tx::Info info() {
    return {
        "delayed_gridworld", "1.0.0",
        "Delayed Gridworld of the book's Section 5.3.2 (Table 5.5/B.5; "
        "docs/domains/delayed_gridworld.md): the "
        "Two Room grid (5 x 11, ROW 0 = south, doorway (2,5), goal (1,1), start uniform over "
        "the right room, 0.8/0.1/0.1 moves, -1 per step, 0 on entering the goal) with every "
        "action delayed `delay` steps (default 2): a FIFO of pending actions, filled with "
        "`delay` placeholders at each reset, executes its oldest entry each step and queues "
        "the new action, so the action chosen at t takes effect at t + delay and the agent "
        "does not move on the first `delay` steps. Pending actions are discarded at reset. "
        "[DISAGREE] A step executing a placeholder costs -1 like every step, as the book says "
        "(`placeholder_reward: code` pays 0 as the code does). Seeds: the book's two (entering "
        "the doorway, reaching the goal), generated with the intended outcome ("
        "[CHOICE]; the code draws them through its noisy step); each carries the queue "
        "pre-filled with the seed action as its history (`delay` copies, most recent first), "
        "so the executed action equals the recorded one. Actions in the code's order NORTH, "
        "SOUTH, EAST, WEST (the book's text order; its table lists N, E, S, W). Discount 0.99 "
        "and the 1000-step cap are the code's (the book states neither). Untimed.",
        {tr::stochastic_param(),
         tx::param::uint32("delay", "2",
                            "Action delay d in steps: the action chosen at step t is executed "
                            "at step t + d (book: 2). 0 = Two Room without delay.")
             .range(0, 64),
         tx::param::string("placeholder_reward", "book",
                           "Reward of the first d steps, while a placeholder executes and the "
                           "agent does not move: book = -1 (\"-1 each step\"); code = 0.")
             .one_of("book|code"),
         tx::param::string("seeds", "book",
                           "book = code = the 2 seeds: (2,1) SOUTH -> goal (1,1), r = 0, "
                           "terminal; (2,6) WEST -> doorway (2,5), r = -1; intended outcomes, "
                           "history = d copies of the seed action. none = no seeds.")
             .one_of("book|code|none"),
         tr::max_steps_param(), tr::start_param(), tr::layout_param()}};
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds() == "none") return {};
    std::vector<tx::Experience> seeds{world().goal_seed()};
    for (tx::Experience& e : world().door_seeds()) seeds.push_back(std::move(e));
    return seeds;
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(DelayedGridworld)
