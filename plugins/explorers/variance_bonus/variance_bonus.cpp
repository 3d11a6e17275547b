// VARIANCE-BONUS (book Sec. 5.1.1, Eq. 17): an intrinsic reward for the
// state-actions where the forest's trees disagree, added to every simulated
// step the planner takes, and greedy action choice on the values it plans.
#include "texplore/sdk.hpp"

namespace {

class VarianceBonus final : public tx::Explorer {
 public:
  explicit VarianceBonus(const tx::Context& ctx)
      : v_(ctx.params().get_real("v")),
        variance_(ctx.params().get_string("measure") == "variance"),
        features_(ctx.env().num_features()) {}

  static tx::Info info() {
    return {"variance_bonus", "1.0.0",
            "VARIANCE-BONUS exploration (book Sec. 5.1.1, Eq. 17, after PILCO): every simulated step "
            "the planner takes earns the task reward plus v times a measure of how much the model's "
            "members disagree about (s, a), and the action is argmax_a Q(s, a) with random ties. "
            "v > 0 drives the agent to the state-actions its trees disagree on, v < 0 keeps it away, "
            "v = 0 is greedy. measure: disagreement (default) is D(s, a) of Eq. 19, the KL "
            "divergences between every ordered pair of members' predictions summed over the state "
            "features (the model's disagreement statistic); variance is Eq. 17 as printed, the "
            "members' prediction variance summed over the state features and divided by n + 1 (n "
            "state features), without Eq. 17's reward-variance term, which the model's statistics do "
            "not include. The bonus reaches planners both as a planning reward "
            "(org.texplore.explorer.planning_reward, which declares the statistic, so a model that "
            "does not report it is refused at check time) and as the ABI 1.0 planning_bonus. Book: v "
            "= 1 and v = 10 (Sec. 5.1.1), v = 10 (Sec. 5.1.2), with TEXPLORE's forest of 5 trees.",
            {tx::param::real("v", "1",
                             "Coefficient v of the bonus (unitless, in reward per unit of the measure); "
                             "negative avoids uncertain state-actions. Book: 1 and 10.")
                 .range(-1e9, 1e9),
             tx::param::string("measure", "disagreement",
                               "What v multiplies: disagreement (Eq. 19's D(s, a), the model's "
                               "disagreement statistic) or variance (Eq. 17's summed prediction variance "
                               "over n + 1).")
                 .one_of("disagreement|variance")}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }

  bool has_planning_bonus() const override { return v_ != 0; }
  double planning_bonus(const tx::ModelStats& stats) const override { return bonus(stats); }

  tx::PlanningReward planning_reward(const tx::PlanningStep& step) const override {
    return {1.0, step.stats ? bonus(*step.stats) : 0.0};
  }
  uint32_t stats_needed() const override {
    if (v_ == 0) return 0;
    return variance_ ? TX_STATS_VARIANCE : TX_STATS_DISAGREEMENT;
  }

 private:
  double bonus(const tx::ModelStats& s) const {
    return variance_ ? v_ * s.variance / (features_ + 1.0) : v_ * s.disagreement;
  }

  double v_;
  bool variance_;
  uint32_t features_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(VarianceBonus)
