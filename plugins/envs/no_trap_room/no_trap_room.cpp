// No Trap Room (book Section 5.5): the Trap Room grid without its traps.
#include "../common/trap_room_family.hpp"

namespace {

class NoTrapRoom : public txenv::trap_room::Family {
 public:
  explicit NoTrapRoom(const tx::Context& ctx)
      : Family(ctx, txenv::trap_room::Variant::no_trap, "no_trap_room") {}
  static tx::Info info() {
    return {"no_trap_room", "1.0.0",
            "No Trap Room of the book's Section 5.5: the Trap Room grid (7 x 9, ROW 0 = top, "
            "start (0,0), goal (3,4)) with no traps, so every non-goal step pays -1 and entering "
            "the goal pays 0 and ends the episode. Moves: 0.8 intended, 0.1 each perpendicular. "
            "Discount 0.998, one goal seed, cap 1000. Layout, action order (N, E, S, W) and the "
            "intended-outcome seed are [CHOICE]s shared with trap_room (the book's figure "
            "is not available); computed optimum -7.73.",
            txenv::trap_room::family_params(txenv::trap_room::Variant::no_trap)};
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(NoTrapRoom)
