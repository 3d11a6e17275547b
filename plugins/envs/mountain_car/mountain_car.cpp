// Mountain Car (book Sections 5.2.2 and 5.4.2, Table 5.3/B.3; docs/domains/mountain_car.md).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../common/goal_step.hpp"
#include "../common/seed_experience.hpp"
#include "mountain_car_physics.hpp"
#include "texplore/sdk.hpp"

namespace {

struct Car {
  double p = -0.5, v = 0;
};

class MountainCar : public tx::Env {
 public:
  explicit MountainCar(const tx::Context& ctx)
      : stochastic_(ctx.params().get_bool("stochastic")),
        physics_(mountain_car::Physics::read(ctx.params())),
        code_order_(ctx.params().get_string("action_order") == "code"),
        seeds_(ctx.params().get_string("seeds")),
        seed_(ctx.seed()),
        clock_(tx::read_max_steps(ctx.params())) {
    const tx::Params& p = ctx.params();
    const std::vector<double> start =
        tx::read_real_start(p, 2, "expected [POSITION, VELOCITY] or [] for the random start");
    if (!start.empty()) {
      if (start[0] < physics_.min_position || start[0] >= physics_.goal_position)
        p.fail("start", "POSITION must lie in [min_position, goal_position) = [" +
                            std::to_string(physics_.min_position) + ", " + std::to_string(physics_.goal_position) +
                            ") (the goal is terminal)");
      if (std::fabs(start[1]) > physics_.max_speed)
        p.fail("start", "VELOCITY must lie in [-max_speed, max_speed] = [-" + std::to_string(physics_.max_speed) +
                            ", " + std::to_string(physics_.max_speed) + "]");
      fixed_start_ = true;
      start_.p = start[0];
      start_.v = start[1];
    }
    double obs[2];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    tx::Info i{
        "mountain_car", "1.0.0",
        "Mountain Car (book Sections 5.2.2/5.4.2, Table 5.3/B.3; "
        "docs/domains/mountain_car.md): POSITION in "
        "[-1.2, 0.6], VELOCITY in [-0.07, 0.07], both continuous; push f = -1, +1 or 0; "
        "v' = clip(v + 0.001 f - 0.0025 cos(3p), +-0.07); p' = p + v; at the left wall "
        "(unclipped p' < -1.2 with v' < 0) v' = 0; p' clipped to [-1.2, 0.6]. Reward -1 per "
        "step, 0 on the step reaching p >= 0.6 (terminal). Where the book is silent the 2015 "
        "code is followed [CHOICE]: the position update uses "
        "the OLD velocity (`position_update: new_velocity` gives HEAD's / Sutton and Barto's "
        "form), every reset draws p ~ U[-1.2, 0.59), v ~ U[-0.07, 0.07) also without noise "
        "(HEAD's deterministic start is `start: [0, 0]`), force noise U[-0.5, 0.5) is added "
        "to f (`stochastic: false` removes it), discount 0.99 and the 1000-step cap. "
        "[DISAGREE] Action order: the book's LEFT, RIGHT, NONE by default; `action_order: "
        "code` gives the code's LEFT, NONE, RIGHT. [DISAGREE] Seeds: the book's one goal seed "
        "by default ((0.58, 0.03) RIGHT, reaching the goal: r = 0, terminal); `seeds: code` "
        "adds the code's three random-state seeds, one per action. Seeds go through the "
        "env's own transition (with its noise, drawn from a stream of the object's seed), as "
        "in the code. action_rate_hz 10 (the code's default rate; the book's Section 5.4.2 "
        "also ran 25 and 100 Hz). The constants are parameters (force, gravity, "
        "min_position, goal_position, max_speed) with the book's values as defaults; with "
        "others, the random start is p ~ U[min_position, min(0.59, goal_position - 0.01)), "
        "the bounds of POSITION and VELOCITY follow, and the goal seed stays at (0.58, 0.03).",
        {tx::param::boolean("stochastic", "true",
                            "Add uniform noise U[-0.5, 0.5) to the push f each step (the code "
                            "runner's default; the book does not mention noise). false = the "
                            "deterministic domain."),
         tx::param::string("action_order", "book",
                           "book: 0 = LEFT, 1 = RIGHT, 2 = NONE (Table B.3); code: 0 = LEFT, "
                           "1 = NONE, 2 = RIGHT.")
             .one_of("book|code"),
         tx::param::string("seeds", "book",
                           "book: one seed of the car reaching the goal, from (0.58, 0.03) with "
                           "RIGHT; code: that seed plus one seed per action (LEFT, NONE, RIGHT) "
                           "from a random state (p ~ U[-1.2, 0.6), v ~ U[-0.07, 0.07)), r = -1; "
                           "none: no seeds.")
             .one_of("book|code|none"),
         tx::max_steps_param("1000",
                                "Episode cap in steps (the code's MAXSTEPS; the book states none); "
                                "reaching it truncates the episode. 0 = no cap."),
         tx::real_start_param("Fixed start state [POSITION, VELOCITY] (POSITION in [-1.2, 0.6), "
                                 "VELOCITY in [-0.07, 0.07]) instead of the random start; "
                                 "default [] = random. [0, 0] is the code HEAD's deterministic "
                                 "start.")}};
    const std::vector<tx::ParamDef> physics = mountain_car::Physics::params();
    i.params.insert(i.params.begin() + 1, physics.begin(), physics.end());
    return i;
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    s.features = {{"POSITION", physics_.min_position, physics_.goal_position, false},
                  {"VELOCITY", -physics_.max_speed, physics_.max_speed, false}};
    s.actions = code_order_ ? std::vector<std::string>{"LEFT", "NONE", "RIGHT"}
                            : std::vector<std::string>{"LEFT", "RIGHT", "NONE"};
    s.reward_min = -1;
    s.reward_max = 0;
    s.discount = 0.99;  // not stated in the book; the code's default
    s.action_rate_hz = 10;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    if (fixed_start_) {
      car_ = start_;
    } else {
      // 2015 code: always random, whatever the noise setting (docs/domains/mountain_car.md).
      car_.p = rng_.uniform(physics_.min_position, std::min(0.59, physics_.goal_position - 0.01));
      car_.v = rng_.uniform(-physics_.max_speed, physics_.max_speed);
    }
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("mountain_car");
    tx::StepResult r = apply(car_, push(action), rng_);
    clock_.count(r);
    write(observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds_ == "none") return {};
    tx::Rng rng = txenv::seed_rng(seed_);
    std::vector<tx::Experience> out;
    out.push_back(make_seed({0.58, 0.03}, index_of(+1), rng));
    if (seeds_ == "code") {
      for (int f : {-1, 0, 1}) {
        Car c;
        c.p = rng.uniform(physics_.min_position, physics_.goal_position);
        c.v = rng.uniform(-physics_.max_speed, physics_.max_speed);
        out.push_back(make_seed(c, index_of(f), rng));
      }
    }
    return out;
  }

 private:
  // Push value of an action index in the configured order.
  double push(uint32_t action) const {
    static constexpr double kBook[3] = {-1, 1, 0}, kCode[3] = {-1, 0, 1};
    return code_order_ ? kCode[action] : kBook[action];
  }
  uint32_t index_of(int f) const {
    for (uint32_t a = 0; a < 3; ++a)
      if (push(a) == f) return a;
    return 0;
  }

  // One step of docs/domains/mountain_car.md, in the code's order of operations.
  tx::StepResult apply(Car& c, double f, tx::Rng& rng) const {
    if (stochastic_) f += rng.uniform(-0.5, 0.5);
    return txenv::goal_step(physics_.step(c.p, c.v, f), 0, -1);
  }

  tx::Experience make_seed(Car c, uint32_t action, tx::Rng& rng) const {
    return txenv::experience_through(
        c, action, [](const Car& car) { return std::vector<double>{car.p, car.v}; },
        [&](Car& car) { return apply(car, push(action), rng); });
  }

  void write(double* o) const {
    o[0] = car_.p;
    o[1] = car_.v;
  }

  bool stochastic_;
  mountain_car::Physics physics_;
  bool code_order_;
  std::string seeds_;
  uint64_t seed_;
  tx::EpisodeClock clock_;
  bool fixed_start_ = false;
  Car start_;
  tx::Rng rng_;
  Car car_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(MountainCar)
