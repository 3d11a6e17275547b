// TEXPLORE-VANIR (book Sec. 6.2, Alg. 6.2): intrinsic rewards for the
// state-actions where the forest's trees disagree (Eq. 20) and for those
// unlike any the model was trained on (Eq. 22), planned into every simulated
// step with or instead of the task reward; greedy action choice.
#include <string>

#include "texplore/sdk.hpp"

namespace {

class Vanir final : public tx::Explorer {
 public:
  explicit Vanir(const tx::Context& ctx)
      : v_(ctx.params().get_real("v")),
        n_(ctx.params().get_real("n")),
        u_(ctx.params().get_real("u")),
        m_(ctx.params().get<uint32_t>("m")),
        ends_(ctx.params().get_bool("unvisited_ends")),
        task_(ctx.params().get_string("task_reward") == "add") {
    if (!task_ && v_ == 0 && n_ == 0 && u_ == 0)
      ctx.params().fail("task_reward",
                        "'replace' with v, n and u all 0 leaves nothing to plan on (every reward would be 0); "
                        "give a coefficient or keep the task reward (add)");
  }

  static tx::Info info() {
    return {"vanir", "1.0.0",
            "TEXPLORE-VANIR (book Sec. 6.2, Alg. 6.2 line 29): every simulated step the planner takes "
            "earns the intrinsic reward v D(s, a) + n delta(s, a) + u [visits(s, a) < m], with the "
            "task reward added (task_reward: add) or in its place (replace); the action is "
            "argmax_a Q(s, a) with random ties. D is the VARIANCE reward's disagreement of Eq. 19 "
            "(KL divergences between every ordered pair of the forest's members, summed over the "
            "state features), delta the NOVELTY reward's Eq. 21 (the L1 distance, features "
            "normalised to [0, 1], to the nearest state the model was trained on with the same "
            "action), both the model's statistics; u is the UNVISITED reward of Sec. 6.3.2 for a "
            "state-action the model has no training example of (its visits statistic is 0; m = 1), "
            "or with unvisited_ends and m > 1 the R-MAX-style reward of Sec. 6.2.2's comparisons (a "
            "terminal reward u for state-actions with fewer than m visits: the simulated trajectory "
            "ends there, as at R-MAX's absorbing state; preset experiments/presets/rmax_reward.yaml). The "
            "rewards reach the planner as a planning reward (org.texplore.explorer.planning_reward) "
            "that declares the statistics it reads, so a model that does not report them is "
            "refused at check time; with the task reward added it is also offered as the ABI 1.0 "
            "planning_bonus. Book settings: v = 1, n = 5 (Sec. 6.2.2, Light World, first without "
            "the task reward, then with it); v = 5, n = 5 (Sec. 6.4); the Sec. 6.3.2 comparisons "
            "(v, n, u) = (5, 0, 0) VARIANCE only, (0, 5, 0) NOVELTY only, (0, 0, 5) UNVISITED only, "
            "(5, 5, 0) LOW V-N, (80, 80, 0) HIGH V-N are the presets experiments/presets/vanir_*.yaml. "
            "All zero with the task reward added is TEXPLORE's greedy exploration; all zero with "
            "task_reward: replace is refused.",
            {tx::param::real("v", "1",
                             "Coefficient v of the VARIANCE reward v D(s, a) (Eq. 20); negative avoids "
                             "state-actions the trees disagree on. Book: 1 (Sec. 6.2.2), 5 (Sec. 6.4).")
                 .range(-1e9, 1e9),
             tx::param::real("n", "5",
                             "Coefficient n of the NOVELTY reward n delta(s, a) (Eq. 22), per unit of "
                             "normalised L1 distance. Book: 5.")
                 .range(-1e9, 1e9),
             tx::param::real("u", "0",
                             "Reward u for a state-action the model has never been trained on (the "
                             "UNVISITED strategy of Sec. 6.3.2). Book: 5 in UNVISITED only, else 0.")
                 .range(-1e9, 1e9),
             tx::param::uint32("m", "1",
                                "u is earned while the model's visits statistic of (s, a) is below m "
                                "(exact training examples of it); 1 = never seen. R-MAX's m for the "
                                "R-MAX-style reward; not given in the book for it.")
                 .range(1, 4294967295.0),
             tx::param::boolean("unvisited_ends", "false",
                                "The simulated trajectory ends at a state-action earning u, so u is its "
                                "whole remaining value (R-MAX's terminal reward, Sec. 6.2.2)."),
             tx::param::string("task_reward", "add",
                               "add: plan on the task reward plus the intrinsic rewards; replace: on the "
                               "intrinsic rewards alone (Sec. 6.2.2's phase without external reward).")
                 .one_of("add|replace")}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }

  // A planner that knows only planning_bonus adds it to the task reward,
  // which is right only when the task reward is kept.
  // Nor can a bonus end the trajectory.
  bool has_planning_bonus() const override { return task_ && !ends_ && (v_ != 0 || n_ != 0 || u_ != 0); }
  double planning_bonus(const tx::ModelStats& stats) const override { return intrinsic(stats); }

  tx::PlanningReward planning_reward(const tx::PlanningStep& step) const override {
    tx::PlanningReward r{task_ ? 1.0 : 0.0, step.stats ? intrinsic(*step.stats) : 0.0};
    r.ends = ends_ && u_ != 0 && step.stats && unvisited(*step.stats);
    return r;
  }
  uint32_t stats_needed() const override {
    return (v_ != 0 ? TX_STATS_DISAGREEMENT : 0u) | (n_ != 0 ? TX_STATS_NOVELTY : 0u) |
           (u_ != 0 ? TX_STATS_VISITS : 0u);
  }

 private:
  double intrinsic(const tx::ModelStats& s) const {
    return v_ * s.disagreement + n_ * s.novelty + (unvisited(s) ? u_ : 0.0);
  }
  bool unvisited(const tx::ModelStats& s) const { return s.visits < m_; }

  double v_, n_, u_;
  uint32_t m_;
  bool ends_;
  bool task_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Vanir)
