// Cart-Pole Balancing (book Section 5.2.2, Table 5.4/B.4; docs/domains/cart_pole.md).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../common/seed_experience.hpp"
#include "cart_pole_physics.hpp"
#include "texplore/sdk.hpp"

namespace {

using cart_pole::kMaxCartVel;
using cart_pole::kPi;
using cart_pole::kThetaLimit;
using cart_pole::kXLimit;
using cart_pole::Physics;
using cart_pole::State;

class CartPole : public tx::Env {
 public:
  explicit CartPole(const tx::Context& ctx)
      : stochastic_(ctx.params().get_bool("stochastic")),
        code_fail_reward_(ctx.params().get_string("fail_reward") == "code"),
        physics_(Physics::read(ctx.params())),
        seeds_(ctx.params().get_string("seeds")),
        seed_(ctx.seed()),
        clock_(tx::read_max_steps(ctx.params())) {
    const tx::Params& p = ctx.params();
    const std::vector<double> s = tx::read_real_start(
        p, 4, "expected [CART-POS, CART-VEL, POLE-POS, POLE-VEL] or [] for the default start");
    if (!s.empty()) {
      if (std::fabs(s[0]) > kXLimit) p.fail("start", "|CART-POS| must be at most 2.4 (beyond is a failure)");
      if (std::fabs(s[1]) > kMaxCartVel) p.fail("start", "CART-VEL must lie in [-3, 3]");
      if (std::fabs(s[2]) > kThetaLimit)
        p.fail("start", "|POLE-POS| must be at most 12 degrees (0.2094 rad; beyond is a failure)");
      if (std::fabs(s[3]) > kPi) p.fail("start", "POLE-VEL must lie in [-pi, pi]");
      fixed_start_ = true;
      start_ = {s[0], s[1], s[2], s[3]};
    }
    double obs[4];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    tx::Info i{
        "cart_pole", "1.0.0",
        "Cart-Pole Balancing (book Section 5.2.2, Table 5.4/B.4; "
        "docs/domains/cart_pole.md): CART-POS, "
        "CART-VEL, POLE-POS (rad), POLE-VEL, continuous; LEFT = -10 N, RIGHT = +10 N; g = 9.8, "
        "cart 1.0 kg, pole 0.1 kg, half-length 0.5 m; Euler step tau = 0.02 s (50 Hz) in the "
        "code's order (x and theta advance with the old velocities); theta wrapped into "
        "[-pi, pi), CART-VEL clipped to [-3, 3], POLE-VEL to [-pi, pi]. Failure (terminal): "
        "|theta| > 12 degrees or |x| > 2.4. Reward +1 per step; the 1000-step limit truncates "
        "(not terminal). Where the book is silent the code is followed: force noise "
        "10 U[-0.5, 0.5) N and the random start (x, x' ~ U[-0.5, 0.5), theta, theta' ~ "
        "U[-0.0625, 0.0625)) when `stochastic: true` (the default; `false` = no noise and the "
        "all-zero start), discount 0.99. [DISAGREE] The failing step pays +1 as the book says "
        "(`fail_reward: code` pays 0 as the code does). [DISAGREE] No seeds, as the book says "
        "(`seeds: code` gives the code's 4, which go through the env's own transition with its "
        "noise, drawn from a stream of the object's seed). action_rate_hz 50 (1 / tau). "
        "The physical constants are parameters with the book's values as defaults (gravity, "
        "cart_mass, pole_mass, pole_half_length, force, tau); the force noise stays 'force "
        "U[-0.5, 0.5)' and the failure limits stay 12 degrees and 2.4 m.",
        {tx::param::boolean("stochastic", "true",
                            "Force noise 10 U[-0.5, 0.5) N added to the push and a random start "
                            "state (the code runner's default; the book mentions neither). "
                            "false = deterministic dynamics from the all-zero start."),
         tx::param::string("fail_reward", "book",
                           "Reward of the failing step: book = +1 (\"+1 each step until the "
                           "episode terminates\"); code = 0.")
             .one_of("book|code"),
         tx::param::string("seeds", "book",
                           "book = none (\"this task does not have a goal state\"); none = none; "
                           "code = the code's 4: (-2.4, -0.1, 0, 0) LEFT and (2.4, 0.2, 0.1, 0.2) "
                           "RIGHT (both fail), (0.4, 0.3, 0.2, 0.3) LEFT and (-0.3, 0.05, -0.2, "
                           "-0.4) RIGHT.")
             .one_of("book|code|none"),
         tx::max_steps_param("1000",
                                "Episode time limit in steps (book: 1000 steps of balancing); "
                                "reaching it truncates the episode. 0 = no limit."),
         tx::real_start_param("Fixed start state [CART-POS (m), CART-VEL (m/s), POLE-POS (rad), "
                                 "POLE-VEL (rad/s)] (not failed: |x| <= 2.4, |theta| <= 12 deg) "
                                 "instead of the default start; [] = default.")}};
    const std::vector<tx::ParamDef> physics = Physics::params();
    i.params.insert(i.params.begin() + 1, physics.begin(), physics.end());
    return i;
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    s.features = {{"CART-POS", -2.5, 2.5, false},
                  {"CART-VEL", -kMaxCartVel, kMaxCartVel, false},
                  {"POLE-POS", -kThetaLimit, kThetaLimit, false},
                  {"POLE-VEL", -kPi, kPi, false}};
    s.actions = {"LEFT", "RIGHT"};
    s.reward_min = 0;
    s.reward_max = 1;
    s.discount = 0.99;  // not stated in the book; the code's default
    s.action_rate_hz = 1.0 / physics_.tau;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    if (fixed_start_) {
      s_ = start_;
    } else if (stochastic_) {
      s_.x = rng_.uniform(-0.5, 0.5);
      s_.x_dot = rng_.uniform(-0.5, 0.5);
      s_.theta = rng_.uniform(-0.0625, 0.0625);
      s_.theta_dot = rng_.uniform(-0.0625, 0.0625);
    } else {
      s_ = State{};
    }
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("cart_pole");
    tx::StepResult r = apply(s_, action, rng_);
    clock_.count(r);
    write(observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds_ != "code") return {};
    tx::Rng rng = txenv::seed_rng(seed_);
    return {make_seed({-2.4, -0.1, 0, 0}, 0, rng), make_seed({2.4, 0.2, 0.1, 0.2}, 1, rng),
            make_seed({0.4, 0.3, 0.2, 0.3}, 0, rng), make_seed({-0.3, 0.05, -0.2, -0.4}, 1, rng)};
  }

 private:
  // One Euler step of docs/domains/cart_pole.md.
  tx::StepResult apply(State& s, uint32_t action, tx::Rng& rng) const {
    double f = action == 1 ? physics_.force : -physics_.force;
    if (stochastic_) f += physics_.force * rng.uniform(-0.5, 0.5);
    const bool failed = physics_.step(s, f);
    tx::StepResult r;
    r.terminated = failed;
    r.reward = r.terminated && code_fail_reward_ ? 0 : 1;
    return r;
  }

  tx::Experience make_seed(State s, uint32_t action, tx::Rng& rng) const {
    return txenv::experience_through(
        s, action,
        [](const State& c) { return std::vector<double>{c.x, c.x_dot, c.theta, c.theta_dot}; },
        [&](State& c) { return apply(c, action, rng); });
  }

  void write(double* o) const {
    o[0] = s_.x;
    o[1] = s_.x_dot;
    o[2] = s_.theta;
    o[3] = s_.theta_dot;
  }

  bool stochastic_, code_fail_reward_;
  Physics physics_;
  std::string seeds_;
  uint64_t seed_;
  tx::EpisodeClock clock_;
  bool fixed_start_ = false;
  State start_;
  tx::Rng rng_;
  State s_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(CartPole)
