// epsilon-greedy action choice (Sutton and Barto 1998), the book's
// comparison in Secs. 5.1.1 and 5.1.2 (epsilon = 0.1).
#include <algorithm>

#include "texplore/sdk.hpp"

namespace {

class EpsilonGreedy final : public tx::Explorer {
 public:
  explicit EpsilonGreedy(const tx::Context& ctx)
      : epsilon_(ctx.params().get_real("epsilon")),
        decay_(ctx.params().get_real("decay")),
        min_epsilon_(ctx.params().get_real("min_epsilon")) {
    if (min_epsilon_ > epsilon_) ctx.params().fail("min_epsilon", "must not exceed epsilon");
  }
  static tx::Info info() {
    return {"epsilon_greedy", "1.0.0",
            "With probability epsilon a uniformly random action, else argmax_a Q(s, a) with ties "
            "broken at random. epsilon is multiplied by `decay` after every episode, down to "
            "min_epsilon. The book's comparisons use epsilon = 0.1 without decay.",
            {tx::param::real("epsilon", "0.1", "Probability of a uniformly random action.").range(0, 1),
             tx::param::real("decay", "1", "Factor applied to epsilon after each episode.").range(0, 1),
             tx::param::real("min_epsilon", "0", "Lower bound for the decayed epsilon.").range(0, 1)}};
  }
  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    if (rng.bernoulli(epsilon_)) return rng.index(n);
    return tx::argmax_random_tie(values, n, rng);
  }
  void episode_end(double) override { epsilon_ = std::max(min_epsilon_, epsilon_ * decay_); }

 private:
  double epsilon_, decay_, min_epsilon_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(EpsilonGreedy)
