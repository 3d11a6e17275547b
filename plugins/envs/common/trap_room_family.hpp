// The Trap Room family of the book's Section 5.5 (Table 5.6 / B.6): Trap
// Room, No Trap Room and Independent Feature Trap Room. Not in the original
// code; the 7 x 9 layout is a [CHOICE] (docs/domains/trap_room.md), built so that
// every fact the book states holds. Header-only, SDK headers only; each of
// the three plugin folders instantiates one variant.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "grid.hpp"
#include "texplore/sdk.hpp"

namespace txenv {
namespace trap_room {

enum class Variant { trap, no_trap, independent_feature };

// Layout (ROW 0 is the TOP row here, as in the book's figure: NORTH = ROW-1).
constexpr int kRows = 7, kCols = 9;
constexpr int kStartRow = 0, kStartCol = 0;  // "start in the top-left"
constexpr int kGoalRow = 3, kGoalCol = 4;
constexpr int kTrapRows[2] = {2, 5};  // T1 (2,4) directly above the goal, T2 (5,3)
constexpr int kTrapCols[2] = {4, 3};
constexpr double kTrapReward = -250.0;
constexpr double kStepReward = -1.0;
constexpr double kGoalReward = 0.0;

// Book action order (Table B.6): NORTH, EAST, SOUTH, WEST.
constexpr int kDRow[4] = {-1, 0, 1, 0};
constexpr int kDCol[4] = {0, 1, 0, -1};

// Where things are: the book's room (the constants above) or a `layout`
// drawn in YAML, one string per row, ROW 0 (the top row) first.
struct Layout {
  int rows = kRows, cols = kCols;
  int start_row = kStartRow, start_col = kStartCol;
  int goal_row = kGoalRow, goal_col = kGoalCol;
  std::vector<std::pair<int, int>> traps = {{kTrapRows[0], kTrapCols[0]}, {kTrapRows[1], kTrapCols[1]}};
  bool book = true;
};

inline Layout read_layout(const tx::Params& p, Variant variant) {
  Layout l;
  const grid::DrawnGrid g = grid::read_drawn_grid(p, "layout", "SGT");
  if (g.rows == 0) return l;
  if (std::find(g.wall.begin(), g.wall.end(), 1) != g.wall.end())
    p.fail("layout", "'#': the room has no walls (its boundary alone blocks)");
  const auto& starts = g.marked[0];
  const auto& goals = g.marked[1];
  if (starts.size() != 1) p.fail("layout", "needs exactly one start cell 'S', found " + std::to_string(starts.size()));
  if (goals.size() != 1) p.fail("layout", "needs exactly one goal cell 'G', found " + std::to_string(goals.size()));
  if (variant == Variant::no_trap && !g.marked[2].empty()) p.fail("layout", "no_trap_room has no traps ('T')");
  // The drawn grid's ROW 0 is the south (last) row; this family's ROW 0 is
  // the top (first) one.
  auto top_down = [&](const std::pair<int, int>& cell) { return std::make_pair(g.rows - 1 - cell.first, cell.second); };
  l.book = false;
  l.rows = g.rows;
  l.cols = g.cols;
  std::tie(l.start_row, l.start_col) = top_down(starts[0]);
  std::tie(l.goal_row, l.goal_col) = top_down(goals[0]);
  l.traps.clear();
  for (const auto& t : g.marked[2]) l.traps.push_back(top_down(t));
  return l;
}

inline std::vector<tx::ParamDef> family_params(Variant variant) {
  std::vector<tx::ParamDef> params = {
      tx::param::string_list(
          "layout", "[]",
          "The room drawn as one string per row, ROW 0 (the top row) first: '.' floor, 'S' the "
          "start, 'G' the goal, 'T' a trap (not in no_trap_room). The seed enters the goal from "
          "its west neighbour (EAST), or from the first of its north, east, south neighbours "
          "inside the room. [] = the book's 7 x 9 room."),
      tx::param::boolean("stochastic", "true",
                         "Movement noise of the book: the intended move with probability 0.8, "
                         "otherwise a perpendicular (Trap/No Trap Room) or diagonal (Independent "
                         "Feature) slip, 0.1 each side. false = every move as intended."),
      tx::param::boolean("seeds", "true",
                         "Give the book's single seed experience (from (3,3) EAST into the goal, "
                         "r = 0, terminal). false = no seeds."),
      tx::max_steps_param("1000",
                      "Episode cap in steps (the code's MAXSTEPS); reaching it truncates the "
                      "episode. 0 = no cap."),
  };
  if (variant != Variant::no_trap)
    params.push_back(tx::param::string("trap_penalty", "entering",
                                       "When a trap's -250 is paid (the book: 'when the agent passes "
                                       "through them'): entering = on the step into the trap cell "
                                       "(instead of -1); leaving = on every step taken from a trap "
                                       "cell, whatever it enters (the goal included), the step into "
                                       "it paying -1. For the study of what makes a factored model's "
                                       "policy differ (docs/results.md).")
                         .one_of("entering|leaving"));
  return params;
}

class Family : public tx::Env {
 public:
  Family(const tx::Context& ctx, Variant variant, const char* name)
      : variant_(variant), name_(name),
        stochastic_(ctx.params().get_bool("stochastic")),
        give_seeds_(ctx.params().get_bool("seeds")),
        layout_(read_layout(ctx.params(), variant)),
        clock_(tx::read_max_steps(ctx.params())) {
    if (variant_ != Variant::no_trap) penalty_on_leaving_ = ctx.params().get_string("trap_penalty") == "leaving";
    double obs[2];
    reset(ctx.seed(), obs);
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_, name_);
    s.features = {{"ROW", 0, static_cast<double>(layout_.rows - 1), true},
                  {"COL", 0, static_cast<double>(layout_.cols - 1), true}};
    s.actions = {"NORTH", "EAST", "SOUTH", "WEST"};
    s.reward_min = variant_ == Variant::no_trap ? kStepReward : kTrapReward;
    s.reward_max = kGoalReward;
    s.discount = 0.998;  // Section 5.5
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    row_ = layout_.start_row;
    col_ = layout_.start_col;
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step(name_.c_str());
    const bool leaving_trap = penalty_on_leaving_ && is_trap(row_, col_);
    int dr = kDRow[action], dc = kDCol[action];
    if (stochastic_ && rng_.bernoulli(0.2)) {
      const int side = rng_.bernoulli(0.5) ? 1 : -1;
      if (variant_ == Variant::independent_feature) {
        // docs/domains/independent_feature_trap_room.md: the intended axis always moves; the
        // other axis moves -1/+1 with 0.1 each, so each feature's change is
        // independent of the other's.
        if (dr == 0) dr = side; else dc = side;
      } else {
        // Perpendicular slip: 0.8 intended, 0.1 to either side.
        const int t = dr;
        dr = dc * side;
        dc = t * side;
      }
    }
    // The boundary blocks each coordinate separately (a diagonal slip along
    // a wall keeps its in-bounds part).
    if (row_ + dr >= 0 && row_ + dr < layout_.rows) row_ += dr;
    if (col_ + dc >= 0 && col_ + dc < layout_.cols) col_ += dc;
    tx::StepResult r;
    if (row_ == layout_.goal_row && col_ == layout_.goal_col) {
      r.reward = kGoalReward;
      r.terminated = true;
    } else if (!penalty_on_leaving_ && is_trap(row_, col_)) {
      r.reward = kTrapReward;  // entering a trap; traps do not end the episode
    } else {
      r.reward = kStepReward;
    }
    if (leaving_trap) r.reward = kTrapReward;
    clock_.count(r);
    write(observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (!give_seeds_) return {};
    // The book's one seed: reaching the goal (intended outcome, no slip),
    // from the west; on a drawn room from the first neighbour inside it.
    const int gr = layout_.goal_row, gc = layout_.goal_col;
    for (uint32_t a : {1u, 2u, 3u, 0u}) {  // EAST (from the west), SOUTH, WEST, NORTH
      const int r = gr - kDRow[a], c = gc - kDCol[a];
      if (r < 0 || r >= layout_.rows || c < 0 || c >= layout_.cols) continue;
      tx::Experience e;
      e.state = {static_cast<double>(r), static_cast<double>(c)};
      e.action = a;
      e.next_state = {static_cast<double>(gr), static_cast<double>(gc)};
      e.reward = kGoalReward;
      e.terminal = true;
      return {e};
    }
    return {};  // a one-cell room
  }

  bool is_trap(int r, int c) const {
    if (variant_ == Variant::no_trap) return false;
    for (const auto& t : layout_.traps)
      if (r == t.first && c == t.second) return true;
    return false;
  }

 private:
  void write(double* o) const {
    o[0] = row_;
    o[1] = col_;
  }

  Variant variant_;
  std::string name_;
  bool stochastic_, give_seeds_, penalty_on_leaving_ = false;
  Layout layout_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int row_ = kStartRow, col_ = kStartCol;
};

}  // namespace trap_room
}  // namespace txenv
