// Mountain Car's dynamics (docs/domains/mountain_car.md), with the book's
// constants as the defaults of parameters, so that variants need no
// recompiling. Shared by the env and the study model that plans on the true
// dynamics (experiments/tools/mountain_car_dynamics), so the two cannot
// drift apart.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace mountain_car {

struct Physics {
  double force = 0.001;          // velocity change per unit of push
  double gravity = 0.0025;       // the hill's pull: - gravity cos(3 p)
  double min_position = -1.2;    // the inelastic left wall
  double goal_position = 0.6;    // reaching it ends the episode
  double max_speed = 0.07;       // |v| is clipped to it
  bool new_velocity = false;     // p' = p + v' (else p + v, the 2015 code)

  static std::vector<tx::ParamDef> params() {
    return {tx::param::string("position_update", "old_velocity",
                              "old_velocity: p' = p + v (2015 code, the default); new_velocity: "
                              "p' = p + v' (code HEAD, Sutton and Barto).")
                .one_of("old_velocity|new_velocity"),
            tx::param::real("force", "0.001",
                            "Velocity change per unit of push (the book's 0.001): v' = v + force f "
                            "- gravity cos(3p).")
                .range(0, 1),
            tx::param::real("gravity", "0.0025", "The hill's pull on the velocity (the book's 0.0025).")
                .range(0, 1),
            tx::param::real("min_position", "-1.2", "The left wall's POSITION (the book's -1.2)."),
            tx::param::real("goal_position", "0.6",
                            "The goal's POSITION (the book's 0.6): the step reaching it pays 0 and "
                            "ends the episode."),
            tx::param::real("max_speed", "0.07", "|VELOCITY| is clipped to this (the book's 0.07).")
                .range(1e-9, 10)};
  }

  static Physics read(const tx::Params& p) {
    Physics ph;
    ph.new_velocity = p.get_string("position_update") == "new_velocity";
    ph.force = p.get_real("force");
    ph.gravity = p.get_real("gravity");
    ph.min_position = p.get_real("min_position");
    ph.goal_position = p.get_real("goal_position");
    ph.max_speed = p.get_real("max_speed");
    if (!(ph.goal_position > ph.min_position))
      p.fail("goal_position", "must lie right of min_position (" + std::to_string(ph.min_position) + ")");
    return ph;
  }

  // One step from (p, v) with push f (noise already added), in the 2015
  // code's order of operations; true when the goal is reached.
  bool step(double& p, double& v, double f) const {
    const double v2 = std::clamp(v + force * f - gravity * std::cos(3 * p), -max_speed, max_speed);
    double p2 = p + (new_velocity ? v2 : v);
    double v3 = v2;
    if (p2 < min_position && v3 < 0) v3 = 0;  // inelastic left wall
    p = std::clamp(p2, min_position, goal_position);
    v = v3;
    return p >= goal_position;
  }
};

}  // namespace mountain_car
