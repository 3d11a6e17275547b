// Four Rooms (book Table 2.2 sizes it only: 100 states, 4 actions). Facts:
// docs/domains/four_rooms.md (the code's FourRooms with negReward = true).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../common/goal_step.hpp"
#include "../common/grid.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace grid = txenv::grid;

constexpr int kSize = 11;
constexpr int kGoalRow = 1, kGoalCol = 10;

// The 11 x 11 map of docs/domains/four_rooms.md (ROW 0 = south). '#' cells are walled
// off on every side, so the doorways become 1-cell corridors.
grid::Walls four_rooms_walls() {
  grid::Walls w(kSize, kSize);
  for (int r = 0; r < kSize; ++r)
    if (r != 1 && r != 8) w.block_cell(r, 5);  // doorways (1,5), (8,5)
  for (int c = 0; c < 5; ++c)
    if (c != 1) w.block_cell(5, c);            // doorway (5,1)
  for (int c = 6; c < kSize; ++c)
    if (c != 8) w.block_cell(4, c);            // doorway (4,8)
  return w;
}

class FourRooms : public tx::Env {
 public:
  explicit FourRooms(const tx::Context& ctx)
      : drawn_(grid::read_drawn_grid(ctx.params(), "layout", "GS")),
        walls_(drawn_.rows ? drawn_.walls() : four_rooms_walls()),
        stochastic_(ctx.params().get_bool("stochastic")),
        clock_(tx::read_max_steps(ctx.params())) {
    if (drawn_.rows) {
      const tx::Params& p = ctx.params();
      if (drawn_.marked[0].size() != 1)
        p.fail("layout", "needs exactly one goal cell 'G', found " + std::to_string(drawn_.marked[0].size()));
      goal_ = drawn_.marked[0][0];
      starts_ = drawn_.marked[1].empty() ? drawn_.floor_cells("GS", "G") : drawn_.marked[1];
      if (starts_.empty()) p.fail("layout", "has no floor cell to start on");
    }
    double obs[2];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {"four_rooms", "1.0.0",
            "Four Rooms as in the original code (FourRooms, negReward = true); the book only "
            "sizes it (Table 2.2: 100 states, 4 actions). An 11 x 11 grid (ROW 0 = south) with "
            "rooms rows 0-4 x cols 0-4, rows 6-10 x cols 0-4, rows 0-3 x cols 6-10 and rows 5-10 "
            "x cols 6-10, joined by 1-cell doorways (1,5), (8,5), (5,1) and (4,8); 104 reachable "
            "cells (the book's 100 is approximate). -1 per step, 0 on entering the goal (1,10), "
            "terminal. Moves 0.8 intended, 0.1 each perpendicular; walls and the boundary block. "
            "Start uniform in the upper-left room (ROW 6-10, COL 0-4). No seeds. Actions in the "
            "code's order N, S, E, W (the book lists none). Discount 0.99 (not stated in the "
            "book; the code's default). The code's wall-distance features and shaped reward "
            "variants are not offered (the book uses none of them).",
            {
                tx::param::boolean("stochastic", "true",
                                   "Movement noise: 0.8 intended, 0.1 each perpendicular. false "
                                   "= every move as intended."),
                tx::max_steps_param("1000",
                                       "Episode cap in steps; reaching it truncates. 0 = no cap."),
                tx::param::string_list(
                    "layout", "[]",
                    "The grid drawn as one string per row, north row first: '.' floor, '#' wall "
                    "cell, 'G' the goal, 'S' a start cell (the start is uniform over them, or "
                    "over every floor cell when there are none). Reported bounds: ROW [0, rows - "
                    "1], COL [0, cols - 1]. [] = the code's 11 x 11 map."),
            }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    const int rows = drawn_.rows ? drawn_.rows : kSize, cols = drawn_.rows ? drawn_.cols : kSize;
    s.features = {{"ROW", 0, static_cast<double>(rows - 1), true}, {"COL", 0, static_cast<double>(cols - 1), true}};
    s.actions = {"NORTH", "SOUTH", "EAST", "WEST"};
    s.reward_min = -1;
    s.reward_max = 0;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    if (drawn_.rows) {
      const auto& cell = starts_[rng_.index(static_cast<uint32_t>(starts_.size()))];
      row_ = cell.first;
      col_ = cell.second;
    } else {
      row_ = static_cast<int>(rng_.uniform_int(6, 10));
      col_ = static_cast<int>(rng_.uniform_int(0, 4));
    }
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("four_rooms");
    grid::Dir d = static_cast<grid::Dir>(action);
    if (stochastic_) d = grid::noisy(d, rng_);
    walls_.move(row_, col_, d);
    tx::StepResult r = txenv::goal_step(row_ == goal_.first && col_ == goal_.second, 0, -1);
    clock_.count(r);
    write(observation);
    return r;
  }

 private:
  void write(double* o) const {
    o[0] = row_;
    o[1] = col_;
  }

  grid::DrawnGrid drawn_;  // rows = 0: the code's map
  grid::Walls walls_;
  std::pair<int, int> goal_{kGoalRow, kGoalCol};
  std::vector<std::pair<int, int>> starts_;
  bool stochastic_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int row_ = 6, col_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(FourRooms)
