// Sensor Goal and Arbitrary Goal (book Section 6.3.2, Tables 6.4 / B.11 /
// B.12): a grid with a new random goal cell every episode. Not in the
// original code; the details are the [CHOICE]s of docs/domains/sensor_goal.md
// and docs/domains/arbitrary_goal.md.
// Header-only, SDK headers only; the two plugin folders instantiate it.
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
namespace goal_grid {

enum class Variant { sensor, arbitrary };

// Book action order (Tables B.11/B.12): EAST, WEST, NORTH, SOUTH.
constexpr grid::Dir kActions[4] = {grid::EAST, grid::WEST, grid::NORTH, grid::SOUTH};
constexpr double kStepReward = -1.0, kGoalReward = 2.0;
constexpr int kDefaultSize = 11;  // width and height's schema default ("11" below)

inline std::vector<tx::ParamDef> family_params(Variant v) {
  std::vector<tx::ParamDef> p = {
      tx::param::int32("width", "11",
                         "Number of columns (X = 0..width-1). The book's text says 11 x 12 but "
                         "its 58,564 state-actions imply 11 x 11 [DISAGREE; CHOICE 11].")
          .range(2, 64),
      tx::param::int32("height", "11", "Number of rows (Y = 0..height-1, Y = 0 is south).")
          .range(2, 64),
      tx::param::boolean("stochastic", "true",
                         "Movement noise: 0.8 intended, 0.1 each perpendicular (Section 6.3.2). "
                         "false = every move as intended."),
      tx::max_steps_param("1000",
                      "Episode cap in steps; reaching it truncates. 0 = no cap. Table 6.5 "
                      "values near -976 suggest 1000 [CHOICE]."),
      tx::param::string_list(
          "layout", "[]",
          "The grid drawn as one string per row, north row (the highest Y) first: '.' floor, "
          "'#' wall cell, 'G' a floor cell the goal may be drawn on (the goal is uniform over "
          "them, or over every floor cell when there are none); the start is uniform over the "
          "floor cells other than the goal. Sets the grid's size (width and height, if given, "
          "must agree with it). [] = width x height without walls."),
  };
  if (v == Variant::arbitrary)
    p.push_back(tx::param::integer("mapping_seed", "-1",
                                   "Seed of the fixed random one-to-one map from GOAL-ID to goal "
                                   "cell, drawn once at construction. -1 = derive it from the "
                                   "object's seed.")
                    .at_least(-1));
  return p;
}

class Family : public tx::Env {
 public:
  Family(const tx::Context& ctx, Variant v, const char* name)
      : variant_(v), name_(name),
        width_(ctx.params().get<int32_t>("width")),
        height_(ctx.params().get<int32_t>("height")),
        stochastic_(ctx.params().get_bool("stochastic")),
        clock_(tx::read_max_steps(ctx.params())),
        walls_(height_, width_) {
    read_layout(ctx.params());
    if (v == Variant::arbitrary) {
      // The fixed map pi: GOAL-ID -> cell (a Fisher-Yates shuffle), so the id
      // names the task without telling where its goal is.
      const long long ms = ctx.params().get_int("mapping_seed");
      tx::Rng m(ms < 0 ? ctx.seed() : static_cast<uint64_t>(ms), 2);
      const int n = static_cast<int>(goal_cells_.size());
      pi_.resize(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) pi_[static_cast<size_t>(i)] = i;
      for (int i = n - 1; i > 0; --i)
        std::swap(pi_[static_cast<size_t>(i)], pi_[static_cast<size_t>(m.uniform_int(0, i))]);
    }
    std::vector<double> obs(spec().num_features());
    reset(ctx.seed(), obs.data());
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_, name_);
    s.features = {{"X", 0, double(width_ - 1), true}, {"Y", 0, double(height_ - 1), true}};
    if (variant_ == Variant::sensor) {
      s.features.push_back({"SENSE-N", 0, double(height_ - 1), true});
      s.features.push_back({"SENSE-E", 0, double(width_ - 1), true});
      s.features.push_back({"SENSE-S", 0, double(height_ - 1), true});
      s.features.push_back({"SENSE-W", 0, double(width_ - 1), true});
    } else {
      s.features.push_back({"GOAL-ID", 0, double(goal_cells_.size() - 1), true});
    }
    s.actions = {"EAST", "WEST", "NORTH", "SOUTH"};
    s.reward_min = kStepReward;
    s.reward_max = kGoalReward;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    const int goals = static_cast<int>(goal_cells_.size());
    int goal;  // index into floor_
    if (variant_ == Variant::arbitrary) {
      goal_id_ = static_cast<int>(rng_.uniform_int(0, goals - 1));
      goal = goal_cells_[static_cast<size_t>(pi_[static_cast<size_t>(goal_id_)])];
    } else {
      goal = goal_cells_[static_cast<size_t>(rng_.uniform_int(0, goals - 1))];
    }
    gy_ = floor_[static_cast<size_t>(goal)].first;
    gx_ = floor_[static_cast<size_t>(goal)].second;
    // Uniform over the other floor cells.
    int start = static_cast<int>(rng_.uniform_int(0, static_cast<long long>(floor_.size()) - 2));
    if (start >= goal) ++start;
    y_ = floor_[static_cast<size_t>(start)].first;
    x_ = floor_[static_cast<size_t>(start)].second;
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step(name_.c_str());
    grid::Dir d = kActions[action];
    if (stochastic_) d = grid::noisy(d, rng_);
    walls_.move(y_, x_, d);
    tx::StepResult r = goal_step(y_ == gy_ && x_ == gx_, kGoalReward, kStepReward);
    clock_.count(r);
    write(observation);
    return r;
  }

 private:
  // floor_ lists the walkable cells (Y, X), south row first and west to east
  // in a row, so the open grid's cell i is (i / width, i % width) and its
  // draws are those of the grid without a layout.
  void read_layout(const tx::Params& p) {
    const grid::DrawnGrid drawn = grid::read_drawn_grid(p, "layout", "G");
    if (drawn.rows == 0) {
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) floor_.push_back({y, x});
      for (int i = 0; i < width_ * height_; ++i) goal_cells_.push_back(i);
      return;
    }
    // Value-based, not has(): a resolved configuration writes every default out.
    if (width_ != kDefaultSize && width_ != drawn.cols)
      p.fail("width", std::to_string(width_) + " disagrees with the layout's " + std::to_string(drawn.cols) +
                          " columns (the layout sets the size)");
    if (height_ != kDefaultSize && height_ != drawn.rows)
      p.fail("height", std::to_string(height_) + " disagrees with the layout's " + std::to_string(drawn.rows) +
                           " rows (the layout sets the size)");
    height_ = drawn.rows;
    width_ = drawn.cols;
    walls_ = drawn.walls();
    floor_ = drawn.floor_cells("G", "");
    if (floor_.size() < 2) p.fail("layout", "needs at least two floor cells (a goal and a start)");
    for (size_t i = 0; i < floor_.size(); ++i) {
      bool marked = false;
      for (const auto& g : drawn.marked[0]) marked = marked || g == floor_[i];
      if (marked || drawn.marked[0].empty()) goal_cells_.push_back(static_cast<int>(i));
    }
  }

  void write(double* o) const {
    o[0] = x_;
    o[1] = y_;
    if (variant_ == Variant::sensor) {
      // The goal offset split into non-negative parts: all 0 at the goal.
      o[2] = gy_ > y_ ? gy_ - y_ : 0;
      o[3] = gx_ > x_ ? gx_ - x_ : 0;
      o[4] = y_ > gy_ ? y_ - gy_ : 0;
      o[5] = x_ > gx_ ? x_ - gx_ : 0;
    } else {
      o[2] = goal_id_;
    }
  }

  Variant variant_;
  std::string name_;
  int width_, height_;
  bool stochastic_;
  tx::EpisodeClock clock_;
  grid::Walls walls_;
  std::vector<std::pair<int, int>> floor_;  // (Y, X)
  std::vector<int> goal_cells_;              // indices into floor_
  std::vector<int> pi_;                      // GOAL-ID -> index into goal_cells_
  tx::Rng rng_;
  int x_ = 0, y_ = 0, gx_ = 0, gy_ = 0, goal_id_ = 0;
};

}  // namespace goal_grid
}  // namespace txenv
