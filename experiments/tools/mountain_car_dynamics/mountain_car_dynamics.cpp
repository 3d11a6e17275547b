// Mountain Car's true dynamics as a model: a study tool, not a learner.
// Planning on it answers how well a planner does when the model is perfect,
// which separates the planner's share of a learning curve's gap to the
// optimum from the model learner's (docs/results.md, Mountain Car study).
// The equations are the env's own (mountain_car_physics.hpp, shared with the
// env, with the same parameters): -1 per step and 0 on the step that reaches
// the goal (terminal). Built into the study-plugins
// folder, outside the built-in one: load it with
// --plugin-path build/lib/texplore/study-plugins.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../../../plugins/envs/mountain_car/mountain_car_physics.hpp"
#include "texplore/sdk.hpp"

namespace {

class MountainCarDynamics final : public tx::Model {
 public:
  static tx::Info info() {
    tx::Info i{"mountain_car_dynamics", "1.0.0",
            "Study tool: Mountain Car's true transition and reward as a model, for planning on "
            "a perfect model. update() keeps nothing; sample() steps the equations of the "
            "mountain_car env from (s, a), drawing the push noise U[-0.5, 0.5) from the "
            "caller's stream when stochastic; distribution() is offered when stochastic is false "
            "(one outcome). Its parameters must match the env's (stochastic, action_order and "
            "the physics); the env must have Mountain Car's 2 features and 3 actions.",
            {tx::param::boolean("stochastic", "true",
                                "Add U[-0.5, 0.5) to the push, as the env does by default."),
             tx::param::string("action_order", "book",
                               "book: 0 = LEFT, 1 = RIGHT, 2 = NONE; code: 0 = LEFT, 1 = NONE, 2 = RIGHT.")
                 .one_of("book|code")}};
    const std::vector<tx::ParamDef> physics = mountain_car::Physics::params();
    i.params.insert(i.params.end(), physics.begin(), physics.end());
    return i;
  }

  explicit MountainCarDynamics(const tx::Context& ctx)
      : stochastic_(ctx.params().get_bool("stochastic")),
        physics_(mountain_car::Physics::read(ctx.params())),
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
    next[0] = s[0];
    next[1] = s[1];
    terminal = physics_.step(next[0], next[1], f);
    reward = terminal ? 0.0 : -1.0;
  }

  bool stochastic_;
  mountain_car::Physics physics_;
  bool code_order_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(MountainCarDynamics)
