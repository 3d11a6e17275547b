// Cart-Pole's true dynamics as a model: a study tool, not a learner, like
// mountain_car_dynamics. Planning on it tells the planner's share of a
// learning curve's gap from the model learner's (docs/results.md, Cart-Pole).
// The equations are the env's own (cart_pole_physics.hpp, shared with the
// env, with the same parameters): +1 per step, the failing step terminal
// (+1 as the book says, 0 with fail_reward: code). Built into the
// study-plugins folder: load it with
// --plugin-path build/lib/texplore/study-plugins.
#include <memory>
#include <string>
#include <vector>

#include "../../../plugins/envs/cart_pole/cart_pole_physics.hpp"
#include "texplore/sdk.hpp"

namespace {

class CartPoleDynamics final : public tx::Model {
 public:
  static tx::Info info() {
    tx::Info i{"cart_pole_dynamics", "1.0.0",
               "Study tool: Cart-Pole's true transition and reward as a model, for planning on a "
               "perfect model. update() keeps nothing; sample() steps the equations of the cart_pole "
               "env from (s, a), drawing the force noise force U[-0.5, 0.5) from the caller's stream "
               "when stochastic. Its parameters must match the env's (stochastic, fail_reward and "
               "the physics); the env must have Cart-Pole's 4 features and 2 actions.",
               {tx::param::boolean("stochastic", "true", "Add force U[-0.5, 0.5) to the push, as the env does by default."),
                tx::param::string("fail_reward", "book", "Reward of the failing step: book = +1, code = 0.")
                    .one_of("book|code")}};
    const std::vector<tx::ParamDef> physics = cart_pole::Physics::params();
    i.params.insert(i.params.end(), physics.begin(), physics.end());
    return i;
  }

  explicit CartPoleDynamics(const tx::Context& ctx)
      : stochastic_(ctx.params().get_bool("stochastic")),
        code_fail_reward_(ctx.params().get_string("fail_reward") == "code"),
        physics_(cart_pole::Physics::read(ctx.params())) {
    const tx::EnvSpec& env = ctx.env();
    if (env.num_features() != 4 || env.num_actions() != 2)
      throw tx::InvalidArgument(ctx.instance_name() + ": the environment '" + env.name + "' has " +
                                std::to_string(env.num_features()) + " features and " +
                                std::to_string(env.num_actions()) +
                                " actions; Cart-Pole's dynamics need its 4 features and 2 actions");
  }
  std::unique_ptr<tx::Model> clone() const override { return std::make_unique<CartPoleDynamics>(*this); }

  void update(const std::vector<tx::Experience>&) override {}

  bool sample(const double* s, const uint32_t*, uint32_t, uint32_t a, tx::Rng& rng, double* next,
              double& reward, bool& terminal) const override {
    double f = a == 1 ? physics_.force : -physics_.force;
    if (stochastic_) f += physics_.force * rng.uniform(-0.5, 0.5);
    cart_pole::State st{s[0], s[1], s[2], s[3]};
    terminal = physics_.step(st, f);
    reward = terminal && code_fail_reward_ ? 0.0 : 1.0;
    next[0] = st.x;
    next[1] = st.x_dot;
    next[2] = st.theta;
    next[3] = st.theta_dot;
    return true;
  }

 private:
  bool stochastic_, code_fail_reward_;
  cart_pole::Physics physics_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(CartPoleDynamics)
