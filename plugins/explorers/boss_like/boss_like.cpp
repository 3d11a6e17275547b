// The BOSS-like comparison of book Sec. 5.1.1 (Alg. 5.2, after Asmuth et al.
// 2009): the planner plans over every member of the model's ensemble as its
// own set of the actions, so each state-action takes its value from the most
// optimistic member (Eqs. 10-12); greedy action choice on the merged values.
#include "texplore/sdk.hpp"

namespace {

class BossLike final : public tx::Explorer {
 public:
  explicit BossLike(const tx::Context&) {}

  static tx::Info info() {
    return {"boss_like", "1.0.0",
            "BOSS-like exploration (book Sec. 5.1.1, Alg. 5.2, after Asmuth et al. 2009): the forest's "
            "m trees stand for m sampled models, and the planner plans over an augmented MDP with m x "
            "|A| actions, planning action p using action p mod |A| of member p / |A| (Alg. 5.2 prints "
            "ROUND(a/m) and a mod m; with m models of |A| actions the model index is p / |A|). "
            "Values back up through max over every member's actions, so Q(s, a) = max_i Q_i(s, a) "
            "with Q_i(s, a) = R_i(s, a) + gamma sum_s' P_i(s' | s, a) max_a' Q(s', a') (Eqs. 10-11). "
            "The explorer asks the host for the optimistic view of the model "
            "(org.texplore.explorer.model_view, kind optimistic): the host creates the planners for "
            "the m x |A| actions, lets every planning call sample member p / |A| alone (a model without "
            "members, org.texplore.model.members, is refused at check time), merges the values by max "
            "over members (Eq. 10) and this explorer takes argmax_a Q(s, a) with random ties (Eq. 12). "
            "The history a planner simulates holds planning actions, read as actions mod |A| by the "
            "model, while the agent's real history holds actions; with k > 0 the root's "
            "state-history is therefore planned apart from the simulated ones [CHOICE]. No "
            "parameters: the book's settings are those of the model (5 trees, w = 0.6, f = 0.2).",
            {}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }
  uint32_t model_view() const override { return TX_MODEL_VIEW_OPTIMISTIC; }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(BossLike)
