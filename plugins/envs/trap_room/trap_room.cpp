// Trap Room (book Section 5.5, Table 5.6 / B.6). Implementation shared with
// no_trap_room and independent_feature_trap_room in common/trap_room_family.hpp.
#include "../common/trap_room_family.hpp"

namespace {

class TrapRoom : public txenv::trap_room::Family {
 public:
  explicit TrapRoom(const tx::Context& ctx)
      : Family(ctx, txenv::trap_room::Variant::trap, "trap_room") {}
  static tx::Info info() {
    return {"trap_room", "1.0.0",
            "Trap Room of the book's Section 5.5 (Table 5.6/B.6): a 7 x 9 grid (ROW 0 = top row, "
            "NORTH = ROW-1), start (0,0) top-left, goal (3,4) (0, terminal), traps (2,4) directly "
            "above the goal and (5,3): entering a trap pays -250 instead of -1 and does not end "
            "the episode; every other step -1. Moves: 0.8 intended, 0.1 each perpendicular; the "
            "boundary blocks. Discount 0.998, one goal seed (from (3,3) EAST, r = 0, terminal), "
            "cap 1000. The book's figure is not available: the layout is a [CHOICE] "
            "chosen to fit every stated fact (63 cells, a trap north of "
            "the goal, the optimal route entering the goal horizontally; exact optimum -8.78 vs "
            "the book's -9.0). Action order NORTH, EAST, SOUTH, WEST as the book lists them "
            "[CHOICE]; the seed uses the intended outcome [CHOICE].",
            txenv::trap_room::family_params(txenv::trap_room::Variant::trap)};
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(TrapRoom)
