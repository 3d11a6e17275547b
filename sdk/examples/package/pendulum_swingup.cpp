// pendulum_swingup: swinging a torque-limited pendulum up and holding it
// upright (Doya 2000; the dynamics of OpenAI Gym's Pendulum), with three
// discrete torques, as a package's environment plugin.
#include <algorithm>
#include <cmath>

#include "texplore/sdk.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 10, kMass = 1, kLength = 1, kDt = 0.05, kMaxSpeed = 8, kMaxTorque = 2;

double wrap(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

class PendulumSwingup final : public tx::Env {
 public:
  static tx::Info info() {
    return {
        "pendulum_swingup",
        "1.0.0",
        "Pendulum swing-up (Doya 2000; the dynamics of OpenAI Gym's Pendulum): a pendulum of "
        "mass 1 and length 1 under g = 10, torques -2, 0, +2. Features THETA (rad, wrapped to "
        "[-pi, pi], 0 = upright) and DTHETA (rad/s, clipped to [-8, 8]). Each step (0.05 s): "
        "DTHETA += (3 g / (2 l) sin THETA + 3 u / (m l^2)) dt, then THETA += DTHETA dt. Reward "
        "-(THETA^2 + 0.1 DTHETA^2 + 0.001 u^2), so in [-16.27, 0]; never terminal, truncated after "
        "max_steps. Start: THETA uniform on [-pi, pi], DTHETA on [-1, 1].",
        {tx::max_steps_param("200", "Steps after which an episode is truncated; 0 = never (steps).")},
    };
  }

  explicit PendulumSwingup(const tx::Context& ctx) : clock_(tx::read_max_steps(ctx.params())) {}

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;
    s.features = {{"THETA", -kPi, kPi, false}, {"DTHETA", -kMaxSpeed, kMaxSpeed, false}};
    s.actions = {"TORQUE-", "NONE", "TORQUE+"};
    s.reward_min = -(kPi * kPi + 0.1 * kMaxSpeed * kMaxSpeed + 0.001 * kMaxTorque * kMaxTorque);
    s.reward_max = 0;
    s.discount = 0.99;
    s.episodic = true;
    s.max_steps = clock_.cap();
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    theta_ = rng_.uniform(-kPi, kPi);
    speed_ = rng_.uniform(-1, 1);
    clock_.start();
    observation[0] = theta_;
    observation[1] = speed_;
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    const double u = (static_cast<double>(action) - 1.0) * kMaxTorque;
    tx::StepResult r;
    r.reward = -(theta_ * theta_ + 0.1 * speed_ * speed_ + 0.001 * u * u);
    speed_ = std::clamp(
        speed_ + (3 * kG / (2 * kLength) * std::sin(theta_) + 3.0 / (kMass * kLength * kLength) * u) * kDt,
        -kMaxSpeed, kMaxSpeed);
    theta_ = wrap(theta_ + speed_ * kDt);
    clock_.count(r);
    observation[0] = theta_;
    observation[1] = speed_;
    return r;
  }

 private:
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  double theta_ = 0, speed_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(PendulumSwingup)
