// The Trap Room family of the book's Section 5.5 (Table 5.6 / B.6): Trap
// Room, No Trap Room and Independent Feature Trap Room. Not in the original
// code; the 7 x 9 layout is a [CHOICE] (docs/domains/trap_room.md), built so that
// every fact the book states holds. Header-only, SDK headers only; each of
// the three plugin folders instantiates one variant.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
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

inline std::vector<tx::ParamDef> family_params(Variant variant) {
  std::vector<tx::ParamDef> params = {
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
        clock_(tx::read_max_steps(ctx.params())) {
    if (variant_ != Variant::no_trap) penalty_on_leaving_ = ctx.params().get_string("trap_penalty") == "leaving";
    double obs[2];
    reset(ctx.seed(), obs);
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_, name_);
    s.features = {{"ROW", 0, kRows - 1, true}, {"COL", 0, kCols - 1, true}};
    s.actions = {"NORTH", "EAST", "SOUTH", "WEST"};
    s.reward_min = variant_ == Variant::no_trap ? kStepReward : kTrapReward;
    s.reward_max = kGoalReward;
    s.discount = 0.998;  // Section 5.5
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    row_ = kStartRow;
    col_ = kStartCol;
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
    if (row_ + dr >= 0 && row_ + dr < kRows) row_ += dr;
    if (col_ + dc >= 0 && col_ + dc < kCols) col_ += dc;
    tx::StepResult r;
    if (row_ == kGoalRow && col_ == kGoalCol) {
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
    // The book's one seed: reaching the goal (intended outcome, no slip).
    tx::Experience e;
    e.state = {static_cast<double>(kGoalRow), static_cast<double>(kGoalCol - 1)};
    e.action = 1;  // EAST
    e.next_state = {static_cast<double>(kGoalRow), static_cast<double>(kGoalCol)};
    e.reward = kGoalReward;
    e.terminal = true;
    return {e};
  }

  bool is_trap(int r, int c) const {
    if (variant_ == Variant::no_trap) return false;
    for (int i = 0; i < 2; ++i)
      if (r == kTrapRows[i] && c == kTrapCols[i]) return true;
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
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int row_ = kStartRow, col_ = kStartCol;
};

}  // namespace trap_room
}  // namespace txenv
