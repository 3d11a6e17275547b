// Multi-Goal (book Section 5.3.2, Figs 5.16/5.17; domains.md 5.1, 5.2, 5.4).
// The grid, noise and seeds are shared with two_rooms and delayed_gridworld
// in common/two_room_family.hpp.
#include <memory>

#include "../common/two_room_family.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace tr = txenv::two_room;

tr::Options read_options(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  tr::Options o;
  o.name = "multi_goal";
  o.stochastic = p.get_bool("stochastic");
  o.multi_goal = true;
  const std::string goal = p.get_string("goal");
  o.forced_goal = goal == "random" ? -1 : goal == "g2" ? 1 : 0;
  o.max_steps = static_cast<uint32_t>(p.get_int("max_steps"));
  tr::read_start(p, o);
  return o;
}

class MultiGoal : public tx::Env {
 public:
  explicit MultiGoal(const tx::Context& ctx)
      : world_(read_options(ctx)), seeds_(ctx.params().get_string("seeds")) {
    double obs[2];
    world_.reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "multi_goal", "1.0.0",
        "Multi-Goal of the book's Section 5.3.2 (Figs 5.16/5.17; domains.md 5.4): the Two Room "
        "grid (5 x 11, ROW 0 = south, doorway (2,5), start uniform over the right room, "
        "0.8/0.1/0.1 moves, -1 per step) with two goal cells, G = (1,1) and g2 = (4,1); at each "
        "reset one of them is drawn as the active goal with probability 0.5. The active goal "
        "is not observable; entering it pays 0 and ends the episode, entering the inactive one "
        "is an ordinary -1 step. Actions take effect immediately (no delay), in the code's "
        "order NORTH, SOUTH, EAST, WEST. The book gives no seeds for this task, so there are "
        "none by default [DISAGREE: the code's class has 3; `seeds: code` gives them with their "
        "intended outcomes (domains.md 5.3 [CHOICE])]. Discount 0.99 and the 1000-step cap are "
        "the code's (the book states neither). Untimed. The code never wires this variant to a "
        "runner; everything here follows domains.md 5.4.",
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
         tr::max_steps_param(), tr::start_param()}};
  }

  std::unique_ptr<tx::Env> clone() const override { return std::make_unique<MultiGoal>(*this); }
  tx::EnvSpec spec() const override { return world_.spec(); }
  void reset(uint64_t seed, double* observation) override { world_.reset(seed, observation); }
  tx::StepResult step(uint32_t action, double* observation) override {
    return world_.step(action, observation);
  }
  std::vector<tx::Experience> seed_experiences() override {
    if (seeds_ != "code") return {};
    return {world_.goal_seed(), world_.goal2_seed(), world_.door_seed()};
  }

 private:
  tr::World world_;
  std::string seeds_;
};

}  // namespace

TEXPLORE_PLUGIN("multi_goal", MultiGoal)
