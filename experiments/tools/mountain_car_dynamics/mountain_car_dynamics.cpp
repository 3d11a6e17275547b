// Mountain Car's true dynamics as a model: a study tool, not a learner.
// Planning on it answers how well a planner does when the model is perfect,
// which separates the planner's share of a learning curve's gap to the
// optimum from the model learner's (docs/results.md, Mountain Car study).
// The equations are the env's (docs/domains/mountain_car.md, the 2015 code's
// form): v' = clip(v + 0.001 f - 0.0025 cos(3p), +-0.07), p' = p + v (old
// velocity; new_velocity: p + v'), an inelastic left wall, -1 per step and 0
// on the step that reaches p >= 0.6 (terminal). Built into the study-plugins
// folder, outside the built-in one: load it with
// --plugin-path build/lib/texplore/study-plugins.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

constexpr double kMinPos = -1.2, kMaxPos = 0.6, kMaxVel = 0.07;

class MountainCarDynamics final : public tx::Model {
 public:
  static tx::Info info() {
    return {"mountain_car_dynamics", "1.0.0",
            "Study tool: Mountain Car's true transition and reward as a model, for planning on "
            "a perfect model. update() keeps nothing; sample() steps the equations of the "
            "mountain_car env from (s, a), drawing the push noise U[-0.5, 0.5) from the "
            "caller's stream when stochastic; distribution() is offered when stochastic is false "
            "(one outcome). Its parameters must match the "
            "env's (stochastic, position_update, action_order); the env must have Mountain "
            "Car's 2 features and 3 actions.",
            {tx::param::boolean("stochastic", "true",
                                "Add U[-0.5, 0.5) to the push, as the env does by default."),
             tx::param::string("position_update", "old_velocity",
                               "old_velocity: p' = p + v (the env's default); new_velocity: p' = p + v'.")
                 .one_of("old_velocity|new_velocity"),
             tx::param::string("action_order", "book",
                               "book: 0 = LEFT, 1 = RIGHT, 2 = NONE; code: 0 = LEFT, 1 = NONE, 2 = RIGHT.")
                 .one_of("book|code")}};
  }

  explicit MountainCarDynamics(const tx::Context& ctx)
      : stochastic_(ctx.params().get_bool("stochastic")),
        new_velocity_(ctx.params().get_string("position_update") == "new_velocity"),
        code_order_(ctx.params().get_string("action_order") == "code") {
    const tx::EnvSpec& env = ctx.env();
    if (env.num_features() != 2 || env.num_actions() != 3)
      throw tx::InvalidArgument(ctx.instance_name() + ": the environment '" + env.name + "' has " +
                                std::to_string(env.num_features()) + " features and " +
                                std::to_string(env.num_actions()) +
                                " actions; Mountain Car's dynamics need POSITION, VELOCITY and 3 actions");
  }
  std::unique_ptr<tx::Model> clone() const override { return std::make_unique<MountainCarDynamics>(*this); }

  void update(const std::vector<tx::Experience>&) override {}

  bool sample(const double* s, const uint32_t*, uint32_t, uint32_t a, tx::Rng& rng, double* next,
              double& reward, bool& terminal) const override {
    double f = push(a);
    if (stochastic_) f += rng.uniform(-0.5, 0.5);
    step(s, f, next, reward, terminal);
    return true;
  }

  bool distribution(const double* s, const uint32_t*, uint32_t, uint32_t a,
                    std::vector<double>& out) const override {
    if (stochastic_) return false;  // a continuum of outcomes: planners sample instead
    double next[2], r = 0;
    bool term = false;
    step(s, push(a), next, r, term);
    out.insert(out.end(), {1.0, r, term ? 1.0 : 0.0, next[0], next[1]});
    return true;
  }

 private:
  double push(uint32_t a) const {
    static constexpr double kBook[3] = {-1, 1, 0}, kCode[3] = {-1, 0, 1};
    return code_order_ ? kCode[a] : kBook[a];
  }
  void step(const double* s, double f, double* next, double& reward, bool& terminal) const {
    double v = std::clamp(s[1] + 0.001 * f - 0.0025 * std::cos(3 * s[0]), -kMaxVel, kMaxVel);
    double p = s[0] + (new_velocity_ ? v : s[1]);
    if (p < kMinPos && v < 0) v = 0;
    next[0] = std::clamp(p, kMinPos, kMaxPos);
    next[1] = v;
    terminal = next[0] >= kMaxPos;
    reward = terminal ? 0.0 : -1.0;
  }

  bool stochastic_, new_velocity_, code_order_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(MountainCarDynamics)
