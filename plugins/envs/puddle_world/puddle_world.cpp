// Puddle World (Sutton 1996). The book only sizes it (Tables 2.1 / 2.2:
// about 400 discrete states, 4 actions) and the original code has none; the
// dynamics are the usual literature ones [CHOICE] (docs/domains/puddle_world.md).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "texplore/sdk.hpp"

namespace {

constexpr double kStep = 0.05;
constexpr double kPuddleRadius = 0.1;
constexpr double kPuddlePenalty = 400.0;
constexpr double kGoalSum = 1.9;  // terminal when x + y >= 1.9
struct Segment { double x0, y0, x1, y1; };
constexpr Segment kPuddles[2] = {{0.10, 0.75, 0.45, 0.75}, {0.45, 0.40, 0.45, 0.80}};
// Action order NORTH, EAST, SOUTH, WEST [CHOICE: the book lists none].
constexpr double kDx[4] = {0, kStep, 0, -kStep};
constexpr double kDy[4] = {kStep, 0, -kStep, 0};

double distance_to(const Segment& s, double x, double y) {
  const double vx = s.x1 - s.x0, vy = s.y1 - s.y0;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((x - s.x0) * vx + (y - s.y0) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = x - (s.x0 + t * vx), dy = y - (s.y0 + t * vy);
  return std::sqrt(dx * dx + dy * dy);
}

class PuddleWorld : public tx::Env {
 public:
  explicit PuddleWorld(const tx::Context& ctx)
      : noise_(ctx.params().get_bool("stochastic") ? ctx.params().get_real("noise_sd") : 0.0),
        clock_(tx::read_max_steps(ctx.params())) {
    double obs[2];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "puddle_world", "1.0.0",
        "Puddle World (Sutton 1996); the book only sizes it (Tables 2.1/2.2) and the original "
        "code has none, so the dynamics are the usual literature ones [CHOICE]. "
        "State (x, y) in [0, 1]^2, continuous. Actions move 0.05 NORTH, EAST, SOUTH or WEST "
        "(order [CHOICE]) plus Gaussian noise (sd 0.01) per coordinate, clipped to the unit "
        "square. Reward -1 per step minus 400 (0.1 - d) for each puddle whose segment, "
        "(0.10, 0.75)-(0.45, 0.75) or (0.45, 0.40)-(0.45, 0.80), lies at distance d < 0.1 from "
        "the new position; the penalties of the two puddles add where they overlap and the "
        "reward is taken at the position after the move [CHOICE]. Terminal when x + y >= 1.9 "
        "(that step pays -1 as well). Start uniform over the non-goal states. For tabular "
        "methods the book's sizing discretises 20 x 20 (the agent's job). No seeds, cap 1000, "
        "discount 0.99 (not stated).",
        {
            tx::param::boolean("stochastic", "true",
                               "Add Gaussian noise of sd noise_sd to each coordinate of every "
                               "move; false = exact 0.05 moves."),
            tx::param::real("noise_sd", "0.01",
                            "Standard deviation of the per-coordinate move noise, in units of "
                            "the unit square.")
                .range(0, 1),
            tx::max_steps_param("1000", "Episode cap in steps; reaching it truncates. 0 = no cap."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    s.features = {{"X", 0, 1, false}, {"Y", 0, 1, false}};
    s.actions = {"NORTH", "EAST", "SOUTH", "WEST"};
    // Worst case: on both segments at once (at (0.45, 0.75)), -1 - 2 * 40.
    s.reward_min = -1 - 2 * kPuddlePenalty * kPuddleRadius;
    s.reward_max = -1;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    do {
      x_ = rng_.uniform();
      y_ = rng_.uniform();
    } while (x_ + y_ >= kGoalSum);
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("puddle_world");
    double nx = x_ + kDx[action], ny = y_ + kDy[action];
    if (noise_ > 0) {
      nx += rng_.normal(0, noise_);
      ny += rng_.normal(0, noise_);
    }
    x_ = std::clamp(nx, 0.0, 1.0);
    y_ = std::clamp(ny, 0.0, 1.0);
    tx::StepResult r;
    r.reward = reward_at(x_, y_);
    r.terminated = x_ + y_ >= kGoalSum;
    clock_.count(r);
    write(observation);
    return r;
  }

  static double reward_at(double x, double y) {
    double r = -1;
    for (const Segment& s : kPuddles) {
      const double d = distance_to(s, x, y);
      if (d < kPuddleRadius) r -= kPuddlePenalty * (kPuddleRadius - d);
    }
    return r;
  }

 private:
  void write(double* o) const {
    o[0] = x_;
    o[1] = y_;
  }

  double noise_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  double x_ = 0, y_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(PuddleWorld)
