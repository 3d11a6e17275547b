// Independent Feature Trap Room (book Section 5.5): the Trap Room whose slips
// are diagonal, so the two features change independently of each other.
#include "../common/trap_room_family.hpp"

namespace {

class IndependentFeatureTrapRoom : public txenv::trap_room::Family {
 public:
  explicit IndependentFeatureTrapRoom(const tx::Context& ctx)
      : Family(ctx, txenv::trap_room::Variant::independent_feature,
               "independent_feature_trap_room") {}
  static tx::Info info() {
    return {"independent_feature_trap_room", "1.0.0",
            "Independent Feature Trap Room of the book's Section 5.5: the Trap Room (7 x 9, ROW 0 "
            "= top, start (0,0), goal (3,4), traps (2,4) and (5,3) paying -250) with changed "
            "motion: the intended move with probability 0.8, otherwise a DIAGONAL move to either "
            "side, 0.1 each (NORTH gives N 0.8, NE 0.1, NW 0.1). The feature on the intended "
            "axis always changes by 1 and the other by -1/0/+1 with 0.1/0.8/0.1, independently; "
            "at the boundary each coordinate is clipped separately. Discount 0.998, one goal "
            "seed, cap 1000. Layout, action order (N, E, S, W), boundary clipping and the "
            "intended-outcome seed are [CHOICE]s; computed optimum "
            "-8.71.",
            txenv::trap_room::family_params(txenv::trap_room::Variant::independent_feature)};
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(IndependentFeatureTrapRoom)
