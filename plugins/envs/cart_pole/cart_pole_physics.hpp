// Cart-Pole's dynamics (docs/domains/cart_pole.md), with the book's constants
// as the defaults of parameters. Shared by the env and the study model that
// plans on the true dynamics (experiments/tools/cart_pole_dynamics), so the
// two cannot drift apart.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "texplore/sdk.hpp"

namespace cart_pole {

constexpr double kPi = 3.14159265358979323846;
constexpr double kThetaLimit = 12 * 0.01745329;  // 12 degrees, the code's constant
constexpr double kXLimit = 2.4;
constexpr double kMaxCartVel = 3.0;

struct State {
  double x = 0, x_dot = 0, theta = 0, theta_dot = 0;
};

struct Physics {
  double gravity = 9.8, cart_mass = 1.0, pole_mass = 0.1, half_length = 0.5, force = 10, tau = 0.02;

  static std::vector<tx::ParamDef> params() {
    return {tx::param::real("gravity", "9.8", "Gravity in m/s^2 (the book's 9.8).").range(0, 1000),
            tx::param::real("cart_mass", "1.0", "The cart's mass in kg (the book's 1.0).").range(1e-6, 1e6),
            tx::param::real("pole_mass", "0.1", "The pole's mass in kg (the book's 0.1).").range(1e-6, 1e6),
            tx::param::real("pole_half_length", "0.5",
                            "Half the pole's length in m (the book's 0.5: a 1 m pole).")
                .range(1e-6, 1e3),
            tx::param::real("force", "10", "The push of LEFT / RIGHT in N (the book's 10).").range(0, 1e6),
            tx::param::real("tau", "0.02",
                            "The Euler step in s (the book's 0.02: 50 Hz); the env's action rate is 1 / tau.")
                .range(1e-6, 10)};
  }
  static Physics read(const tx::Params& p) {
    return {p.get_real("gravity"), p.get_real("cart_mass"), p.get_real("pole_mass"),
            p.get_real("pole_half_length"), p.get_real("force"), p.get_real("tau")};
  }

  double total_mass() const { return cart_mass + pole_mass; }

  // One Euler step with push f (noise already added), in the code's order
  // (x and theta advance with the old velocities); true when it failed.
  bool step(State& s, double f) const {
    const double m = total_mass();
    const double sin_t = std::sin(s.theta), cos_t = std::cos(s.theta);
    const double tmp = (f + pole_mass * half_length * s.theta_dot * s.theta_dot * sin_t) / m;
    const double theta_acc =
        (gravity * sin_t - cos_t * tmp) / (half_length * (4.0 / 3.0 - pole_mass * cos_t * cos_t / m));
    const double x_acc = tmp - pole_mass * half_length * theta_acc * cos_t / m;
    s.x += tau * s.x_dot;
    s.x_dot += tau * x_acc;
    s.theta += tau * s.theta_dot;
    s.theta_dot += tau * theta_acc;
    while (s.theta >= kPi) s.theta -= 2 * kPi;
    while (s.theta < -kPi) s.theta += 2 * kPi;
    s.x_dot = std::clamp(s.x_dot, -kMaxCartVel, kMaxCartVel);
    s.theta_dot = std::clamp(s.theta_dot, -kPi, kPi);
    return std::fabs(s.theta) > kThetaLimit || std::fabs(s.x) > kXLimit;
  }
};

}  // namespace cart_pole
