// acrobot: the two-link underactuated swing-up of Sutton and Barto (1998,
// Sec. 11.3; DeJong and Spong 1994), as a package's environment plugin.
// The dynamics are the book's equations, integrated with Euler steps of
// 0.05 s, four per action.
#include <algorithm>
#include <cmath>

#include "texplore/sdk.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kM1 = 1, kM2 = 1, kL1 = 1, kLc1 = 0.5, kLc2 = 0.5, kI1 = 1, kI2 = 1, kG = 9.8;
constexpr double kMaxVel1 = 4 * kPi, kMaxVel2 = 9 * kPi;

double wrap(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

class Acrobot final : public tx::Env {
 public:
  static tx::Info info() {
    return {
        "acrobot",
        "1.0.0",
        "Acrobot (Sutton and Barto 1998, Sec. 11.3): two links of mass 1 and length 1 "
        "(centres of mass at 0.5, moments of inertia 1, g = 9.8) hanging from a fixed joint, a "
        "torque of -1, 0 or +1 on the second joint only. Features THETA1, THETA2 (rad, wrapped "
        "to [-pi, pi]; 0 hangs straight down), DTHETA1 in [-4 pi, 4 pi], DTHETA2 in [-9 pi, 9 pi] "
        "(rad/s, clipped). Each action lasts 0.2 s: four Euler steps of 0.05 s of the book's "
        "equations. Reward -1 per step; the episode ends (terminal, reward 0 on that step) when "
        "the tip rises above the first joint by more than one link length, "
        "-cos(THETA1) - cos(THETA1 + THETA2) > 1. Start: all zero, as the book, plus uniform noise "
        "of +-start_noise on each feature. Discount 1 in the book; 0.99 here so that planners "
        "with a horizon converge [CHOICE].",
        {
            tx::param::real("start_noise", "0",
                            "Half-width of the uniform noise added to each start feature (rad, rad/s).")
                .range(0, 1),
            tx::max_steps_param("500", "Steps after which an episode is truncated; 0 = never (steps)."),
        },
    };
  }

  explicit Acrobot(const tx::Context& ctx)
      : noise_(ctx.params().get_real("start_noise")), clock_(tx::read_max_steps(ctx.params())) {}

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;
    s.features = {{"THETA1", -kPi, kPi, false},
                  {"THETA2", -kPi, kPi, false},
                  {"DTHETA1", -kMaxVel1, kMaxVel1, false},
                  {"DTHETA2", -kMaxVel2, kMaxVel2, false}};
    s.actions = {"TORQUE-", "NONE", "TORQUE+"};
    s.reward_min = -1;
    s.reward_max = 0;
    s.discount = 0.99;
    s.episodic = true;
    s.max_steps = clock_.cap();
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    for (double& x : s_) x = noise_ > 0 ? rng_.uniform(-noise_, noise_) : 0.0;
    clock_.start();
    std::copy(s_, s_ + 4, observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    const double torque = static_cast<double>(action) - 1.0;
    for (int k = 0; k < 4; ++k) euler(torque, 0.05);
    tx::StepResult r;
    r.reward = -1;
    if (-std::cos(s_[0]) - std::cos(s_[0] + s_[1]) > 1.0) {
      r.reward = 0;
      r.terminated = true;
    }
    clock_.count(r);
    std::copy(s_, s_ + 4, observation);
    return r;
  }

 private:
  void euler(double torque, double dt) {
    const double t1 = s_[0], t2 = s_[1], v1 = s_[2], v2 = s_[3];
    const double d1 = kM1 * kLc1 * kLc1 + kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * std::cos(t2)) + kI1 + kI2;
    const double d2 = kM2 * (kLc2 * kLc2 + kL1 * kLc2 * std::cos(t2)) + kI2;
    const double phi2 = kM2 * kLc2 * kG * std::cos(t1 + t2 - kPi / 2);
    const double phi1 = -kM2 * kL1 * kLc2 * v2 * v2 * std::sin(t2) - 2 * kM2 * kL1 * kLc2 * v2 * v1 * std::sin(t2) +
                        (kM1 * kLc1 + kM2 * kL1) * kG * std::cos(t1 - kPi / 2) + phi2;
    const double a2 = (torque + d2 / d1 * phi1 - kM2 * kL1 * kLc2 * v1 * v1 * std::sin(t2) - phi2) /
                      (kM2 * kLc2 * kLc2 + kI2 - d2 * d2 / d1);
    const double a1 = -(d2 * a2 + phi1) / d1;
    s_[2] = std::clamp(v1 + dt * a1, -kMaxVel1, kMaxVel1);
    s_[3] = std::clamp(v2 + dt * a2, -kMaxVel2, kMaxVel2);
    s_[0] = wrap(t1 + dt * s_[2]);
    s_[1] = wrap(t2 + dt * s_[3]);
  }

  double noise_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  double s_[4] = {0, 0, 0, 0};
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Acrobot)
