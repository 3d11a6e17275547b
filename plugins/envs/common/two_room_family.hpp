// The Two Room family of the book (docs/domains/two_rooms.md,
// delayed_gridworld.md, multi_goal.md): Two Room (Section
// 6.4), Delayed Gridworld (Section 5.3.2) and Multi-Goal (Section 5.3.2).
// One world, three plugins (two_rooms, delayed_gridworld, multi_goal), each a
// thin wrapper choosing its schema and defaults. Header-only, SDK headers
// only; not a plugin.
//
// Layout (docs/domains/two_rooms.md, verified by flood fill in the code: 51 reachable
// cells = the book's "51 states"), ROW 0 = south:
//
//   COL:   0   1   2   3   4   5   6   7   8   9  10
//   ROW4 | .   g2  .   .   . | # | .   .   .   .   . |
//   ROW3 | .   .   .   .   . | # | .   .   .   .   . |
//                             +---+
//   ROW2 | .   .   .   .   .   D   .   .   .   .   . |
//                             +---+
//   ROW1 | .   G   .   .   . | # | .   .   .   .   . |
//   ROW0 | .   .   .   .   . | # | .   .   .   .   . |
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "goal_step.hpp"
#include "grid.hpp"
#include "texplore/sdk.hpp"

namespace txenv {
namespace two_room {

constexpr int kRows = 5, kCols = 11;
constexpr int kWallCol = 5;
constexpr int kDoorRow = 2;
constexpr int kGoalRow = 1, kGoalCol = 1;    // G
constexpr int kGoal2Row = 4, kGoal2Col = 1;  // g2, Multi-Goal only
constexpr int kPlaceholder = -1;             // a "no-op" filling the delay queue

inline grid::Walls make_walls() {
  grid::Walls w(kRows, kCols);
  for (int r = 0; r < kRows; ++r) {
    if (r == kDoorRow) continue;
    // Column 5 is wall apart from the doorway: its other cells are sealed
    // pockets (the code keeps them as cells, unreachable).
    w.wall_east_of(r, kWallCol - 1);
    w.wall_east_of(r, kWallCol);
  }
  // The doorway is a one-cell corridor: walls above and below it.
  w.wall_north_of(kDoorRow, kWallCol);
  w.wall_north_of(kDoorRow - 1, kWallCol);
  return w;
}

// Cells an agent can stand on (the 51 of Table 2.2): both rooms and D.
inline bool walkable(int r, int c) {
  if (r < 0 || r >= kRows || c < 0 || c >= kCols) return false;
  return c != kWallCol || r == kDoorRow;
}

// Code action order N, S, E, W (index 0..3); the book's Section 5.3.2 text
// lists the same order (its tables list N, E, S, W).
inline std::vector<std::string> action_names() { return {"NORTH", "SOUTH", "EAST", "WEST"}; }

enum class Goal { G, G2 };

// The cells of the world: the book's Two Room (thin walls, as above), or a
// grid drawn in YAML (`layout`: one string per row, north row first; '.'
// floor, '#' wall cell, 'G' the goal, 'g' Multi-Goal's second goal, 'S' a
// start cell; the start is uniform over the 'S' cells, or over every floor
// cell when there are none).
struct Layout {
  bool book = true;
  int rows = kRows, cols = kCols;
  int goal_row = kGoalRow, goal_col = kGoalCol;
  int goal2_row = kGoal2Row, goal2_col = kGoal2Col;
  grid::DrawnGrid drawn;                    // drawn layouts: the cells
  std::vector<std::pair<int, int>> starts;  // drawn layouts: the start cells

  bool walkable(int r, int c) const { return book ? two_room::walkable(r, c) : drawn.walkable(r, c); }
  grid::Walls walls() const { return book ? make_walls() : drawn.walls(); }
};

inline tx::ParamDef layout_param() {
  return tx::param::string_list(
      "layout", "[]",
      "The grid drawn as one string per row, north row first: '.' floor, '#' wall cell, 'G' the "
      "goal, 'g' the second goal (multi_goal only), 'S' a start cell (the start is uniform over "
      "them, or over every floor cell when there are none). Reported bounds: ROW [0, rows - 1], "
      "COL [0, cols - 1]. Seeds on a drawn grid: only the goal seeds (from the first floor "
      "neighbour of the goal, N, S, E, W, moving into it); the doorway seed needs the book's "
      "grid. [] = the book's grid.");
}

// Reads `layout`; `multi_goal` members need a 'g' cell, the others refuse one.
inline Layout read_layout(const tx::Params& p, bool multi_goal) {
  Layout l;
  const grid::DrawnGrid g = grid::read_drawn_grid(p, "layout", "GgS");
  if (g.rows == 0) return l;
  l.book = false;
  l.rows = g.rows;
  l.cols = g.cols;
  l.drawn = g;
  const auto& goals = g.marked[0];
  const auto& goals2 = g.marked[1];
  if (goals.size() != 1) p.fail("layout", "needs exactly one goal cell 'G', found " + std::to_string(goals.size()));
  if (multi_goal && goals2.size() != 1)
    p.fail("layout", "multi_goal needs exactly one second goal cell 'g', found " + std::to_string(goals2.size()));
  if (!multi_goal && !goals2.empty()) p.fail("layout", "'g' (a second goal) is for multi_goal only");
  l.goal_row = goals[0].first;
  l.goal_col = goals[0].second;
  if (!goals2.empty()) {
    l.goal2_row = goals2[0].first;
    l.goal2_col = goals2[0].second;
  }
  l.starts = g.marked[2].empty() ? g.floor_cells("GgS", "Gg") : g.marked[2];
  if (l.starts.empty()) p.fail("layout", "has no floor cell to start on");
  return l;
}

struct Options {
  std::string name;
  bool stochastic = true;
  uint32_t delay = 0;               // d pending actions (Delayed Gridworld: 2)
  double placeholder_reward = -1;   // reward while a placeholder executes
  bool multi_goal = false;          // draw G or g2 each episode (p = 0.5)
  int forced_goal = -1;             // -1 random, 0 G, 1 g2 (Multi-Goal tests)
  uint32_t max_steps = 1000;
  bool fixed_start = false;
  int start_row = 0, start_col = 0;
  Layout layout;
};

// Reads `start: [ROW, COL]` (empty = uniform over the right room), refusing
// cells no agent can stand on and the goal cells.
inline void read_start(const tx::Params& p, Options& o) {
  o.layout = read_layout(p, o.multi_goal);
  const Layout& l = o.layout;
  const auto v = tx::read_int_start(p, 2, "expected [ROW, COL] (2 integers) or [] for the random start");
  if (v.empty()) return;
  if (!l.walkable(static_cast<int>(v[0]), static_cast<int>(v[1])))
    p.fail("start", "cell (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ") is not a walkable cell" +
                        (l.book ? " (rows 0..4, columns 0..10, column 5 only at the doorway (2, 5))"
                                : " of the layout"));
  if ((v[0] == l.goal_row && v[1] == l.goal_col) ||
      (o.multi_goal && v[0] == l.goal2_row && v[1] == l.goal2_col))
    p.fail("start", "the start cell may not be a goal cell");
  o.fixed_start = true;
  o.start_row = static_cast<int>(v[0]);
  o.start_col = static_cast<int>(v[1]);
}

// The options every member reads the same way (name, stochastic,
// max_steps). The member then sets its own and calls read_start last (it
// reads the layout too), since the start is checked against the goals that
// member has.
inline Options common_options(const tx::Params& p, const char* name) {
  Options o;
  o.name = name;
  o.stochastic = p.get_bool("stochastic");
  o.max_steps = tx::read_max_steps(p);
  return o;
}

inline tx::ParamDef start_param() {
  return tx::int_start_param("Fixed start cell [ROW, COL] (a walkable, non-goal cell) instead of "
                         "the book's uniform start over the right room (ROW ~ U{0..4}, "
                         "COL ~ U{6..10}); default [] = the book's random start. For tests "
                         "and demonstrations.");
}
inline tx::ParamDef stochastic_param() {
  return tx::param::boolean("stochastic", "true",
                            "Movement noise (book and code): the intended move with probability "
                            "0.8, each perpendicular move with 0.1 (drawn as a 0.2 slip, then "
                            "50/50). false = every move as intended.");
}
inline tx::ParamDef max_steps_param() {
  return tx::max_steps_param("1000",
                                "Episode cap in steps (the code's MAXSTEPS; the book states none); "
                                "reaching it truncates the episode (not terminal). 0 = no cap.");
}

class World {
 public:
  explicit World(Options o) : o_(std::move(o)), walls_(o_.layout.walls()), clock_(o_.max_steps) {}

  tx::EnvSpec spec() const {
    tx::EnvSpec s = tx::episodic_spec(clock_, o_.name);
    // Reported bounds as in the code: ROW max 5, one above the reachable 4.
    if (o_.layout.book) s.features = {{"ROW", 0, 5, true}, {"COL", 0, 10, true}};
    else
      s.features = {{"ROW", 0, static_cast<double>(o_.layout.rows - 1), true},
                    {"COL", 0, static_cast<double>(o_.layout.cols - 1), true}};
    s.actions = action_names();
    s.reward_min = -1;
    s.reward_max = 0;
    s.discount = 0.99;  // not stated in the book; the code's default
    s.action_rate_hz = 0;  // the book runs these untimed
    return s;
  }

  void reset(uint64_t seed, double* observation) {
    rng_ = tx::Rng(seed);
    goal_ = Goal::G;
    if (o_.multi_goal) {
      if (o_.forced_goal >= 0) goal_ = o_.forced_goal == 1 ? Goal::G2 : Goal::G;
      else goal_ = rng_.bernoulli(0.5) ? Goal::G2 : Goal::G;
    }
    if (o_.fixed_start) {
      row_ = o_.start_row;
      col_ = o_.start_col;
    } else if (o_.layout.book) {
      row_ = static_cast<int>(rng_.uniform_int(0, kRows - 1));
      col_ = static_cast<int>(rng_.uniform_int(kWallCol + 1, kCols - 1));
    } else {
      const auto& cell = o_.layout.starts[rng_.index(static_cast<uint32_t>(o_.layout.starts.size()))];
      row_ = cell.first;
      col_ = cell.second;
    }
    // Section 5.3: the queue starts with d placeholders; pending actions of
    // the previous episode are discarded.
    pending_.assign(o_.delay, kPlaceholder);
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) {
    clock_.check_can_step(o_.name.c_str());
    int executed = static_cast<int>(action);
    if (!pending_.empty()) {
      // FIFO: the action chosen at t takes effect at t + d.
      executed = pending_.front();
      pending_.erase(pending_.begin());
      pending_.push_back(static_cast<int>(action));
    }
    tx::StepResult r;
    if (executed == kPlaceholder) {
      r.reward = o_.placeholder_reward;  // the agent does not move
    } else {
      grid::Dir d = static_cast<grid::Dir>(executed);
      if (o_.stochastic) d = grid::noisy(d, rng_);
      walls_.move(row_, col_, d);
      r = goal_step(at_active_goal(), 0, -1);
    }
    clock_.count(r);
    write(observation);
    return r;
  }

  // The seed experiences of Section 5.3.2 / the code, each with its intended
  // outcome [CHOICE] (docs/domains/delayed_gridworld.md). With a delay, the history is the
  // queue pre-filled with the seed action (d copies), so the executed action
  // equals the recorded one.
  tx::Experience seed(int row, int col, grid::Dir a, Goal goal) const {
    tx::Experience e;
    e.state = {static_cast<double>(row), static_cast<double>(col)};
    e.history.assign(o_.delay, static_cast<uint32_t>(a));
    e.action = static_cast<uint32_t>(a);
    int r = row, c = col;
    walls_.move(r, c, a);
    e.next_state = {static_cast<double>(r), static_cast<double>(c)};
    const Layout& l = o_.layout;
    const bool at_goal = goal == Goal::G ? (r == l.goal_row && c == l.goal_col)
                                         : (r == l.goal2_row && c == l.goal2_col);
    e.reward = at_goal ? 0 : -1;
    e.terminal = at_goal;
    return e;
  }
  tx::Experience goal_seed() const {
    if (o_.layout.book) return seed(kGoalRow + 1, kGoalCol, grid::SOUTH, Goal::G);
    return into(o_.layout.goal_row, o_.layout.goal_col, Goal::G);
  }
  tx::Experience goal2_seed() const {
    if (o_.layout.book) return seed(kGoal2Row - 1, kGoal2Col, grid::NORTH, Goal::G2);
    return into(o_.layout.goal2_row, o_.layout.goal2_col, Goal::G2);
  }
  // The doorway seed: the book's grid only (none on a drawn one).
  std::vector<tx::Experience> door_seeds() const {
    if (!o_.layout.book) return {};
    return {seed(kDoorRow, kWallCol + 1, grid::WEST, Goal::G)};
  }

  const Options& options() const { return o_; }

 private:
  // From the goal's first floor neighbour (N, S, E, W) into the goal.
  tx::Experience into(int goal_row, int goal_col, Goal goal) const {
    for (grid::Dir d : {grid::NORTH, grid::SOUTH, grid::EAST, grid::WEST}) {
      const int r = goal_row + grid::d_row(d), c = goal_col + grid::d_col(d);
      const grid::Dir back = d == grid::NORTH ? grid::SOUTH : d == grid::SOUTH ? grid::NORTH
                             : d == grid::EAST ? grid::WEST : grid::EAST;
      if (o_.layout.walkable(r, c) && !walls_.blocked(r, c, back)) return seed(r, c, back, goal);
    }
    throw tx::InvalidArgument(o_.name + ": the layout's goal cell has no floor neighbour to seed from");
  }
  bool at_active_goal() const {
    const Layout& l = o_.layout;
    if (goal_ == Goal::G2) return row_ == l.goal2_row && col_ == l.goal2_col;
    return row_ == l.goal_row && col_ == l.goal_col;
  }
  void write(double* o) const {
    o[0] = row_;
    o[1] = col_;
  }

  Options o_;
  grid::Walls walls_;
  tx::Rng rng_;
  tx::EpisodeClock clock_;
  Goal goal_ = Goal::G;
  int row_ = 0, col_ = 0;
  std::vector<int> pending_;
};

// The tx::Env face of a World, shared by the member plugins: they differ
// only in their schema, options and seed list (Derived supplies info() and
// seed_experiences()) and forward everything else to the World.
template <class Derived>
class WorldEnv : public tx::Env {
 public:
  WorldEnv(const tx::Context& ctx, Options o)
      : world_(std::move(o)), seeds_(ctx.params().get_string("seeds")) {
    double obs[2];
    world_.reset(ctx.seed(), obs);
  }

  tx::EnvSpec spec() const override { return world_.spec(); }
  void reset(uint64_t seed, double* observation) override { world_.reset(seed, observation); }
  tx::StepResult step(uint32_t action, double* observation) override {
    return world_.step(action, observation);
  }

 protected:
  const World& world() const { return world_; }
  // The `seeds` parameter's value (every member has one; meanings differ).
  const std::string& seeds() const { return seeds_; }

 private:
  World world_;
  std::string seeds_;
};

}  // namespace two_room
}  // namespace txenv
