// The Bayesian DP-like comparison of book Sec. 5.1.1 (Alg. 5.1, after Strens
// 2000): one member of the model's ensemble, drawn at random, is the model
// planned on for a whole episode; greedy action choice on its values.
#include <cstdint>

#include "texplore/sdk.hpp"

namespace {

class BayesianDpLike final : public tx::Explorer {
 public:
  explicit BayesianDpLike(const tx::Context& ctx) : rng_(ctx.seed(), 0x62647021ull) { draw_ = rng_.next(); }

  static tx::Info info() {
    return {"bayesian_dp_like", "1.0.0",
            "Bayesian DP-like exploration (book Sec. 5.1.1, Alg. 5.1, after Strens 2000): the forest's "
            "trees stand for models sampled from a posterior, and one of them, tree_curr, is drawn "
            "uniformly at random for each episode and used as the whole model for that episode. The "
            "explorer asks the host for that member's view of the model "
            "(org.texplore.explorer.model_view, kind member), so every planning call of the episode "
            "plans on member curr of every learner alone (a model without members, "
            "org.texplore.model.members, is refused at check time), and takes argmax_a Q(s, a) with "
            "random ties. curr is drawn from the explorer's own random stream at creation and after "
            "every episode end (the host then tells the planners that their model changed); with m "
            "members it is floor(m x U) for a uniform 64-bit draw U. The planner's values carry over "
            "from one member to the next, lowered in confidence by the planner's reset. No "
            "parameters: the book's settings are those of the model (5 trees, w = 0.6, f = 0.2).",
            {}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }
  uint32_t model_view() const override { return TX_MODEL_VIEW_MEMBER; }
  uint32_t view_member(uint32_t members) const override {
    return static_cast<uint32_t>((static_cast<__uint128_t>(draw_) * members) >> 64);
  }
  // Alg. 5.1: a new tree_curr for the next episode.
  void episode_end(double) override { draw_ = rng_.next(); }

 private:
  tx::Rng rng_;
  uint64_t draw_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(BayesianDpLike)
