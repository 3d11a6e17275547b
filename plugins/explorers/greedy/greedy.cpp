// Greedy action choice: argmax of the planner's action values with ties broken
// uniformly at random. With a TEXPLORE model this is TEXPLORE's own
// exploration: acting greedily w.r.t. the aggregate forest model (Eq. 16)
// explores wherever some trees predict high value (Sec. 4.2).
#include "texplore/sdk.hpp"

namespace {

class Greedy final : public tx::Explorer {
 public:
  explicit Greedy(const tx::Context&) {}
  static tx::Info info() {
    return {"greedy", "1.0.0",
            "Chooses argmax_a Q(s, a) with ties broken uniformly at random and adds no planning "
            "bonus. TEXPLORE's default: exploration comes from planning on the aggregate random "
            "forest model (book Eq. 16), not from the explorer.",
            {}};
  }
  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Greedy)
