// Sensor Goal (book Section 6.3.2, Table 6.4 / B.11): an informative domain.
#include "../common/goal_grid_family.hpp"

namespace {

class SensorGoal : public txenv::goal_grid::Family {
 public:
  explicit SensorGoal(const tx::Context& ctx)
      : Family(ctx, txenv::goal_grid::Variant::sensor, "sensor_goal") {}
  static tx::Info info() {
    return {"sensor_goal", "1.0.0",
            "Sensor Goal of the book's Section 6.3.2 (Table B.11), an informative domain: an 11 x "
            "11 grid (X, Y = 0..10, Y = 0 south, no interior walls; `layout` draws others) whose goal is a new uniformly "
            "random cell every episode; the start is uniform over the other cells. -1 per step, "
            "+2 on entering the goal (terminal). Moves 0.8 intended, 0.1 each perpendicular; the "
            "boundary blocks. State X, Y, SENSE-N, SENSE-E, SENSE-S, SENSE-W: the goal offset "
            "split into non-negative parts (SENSE-N = max(0, goal Y - Y), ...), all 0 at the goal. "
            "Not in the original code: grid size 11 x 11 (the text says 11 x 12, the counts imply "
            "11 x 11) [DISAGREE/CHOICE], the sensor definition, action order EAST, WEST, NORTH, "
            "SOUTH (the book's listing), cap 1000 and discount 0.99 (not stated) are the "
            "[CHOICE]s. No seeds.",
            txenv::goal_grid::family_params(txenv::goal_grid::Variant::sensor)};
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(SensorGoal)
