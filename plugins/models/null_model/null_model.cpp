// The model of a model-free agent: it learns nothing and predicts nothing,
// so a planner that learns from the real experience (q_learning without
// Dyna updates) composes with it, and no time goes into learning a model.
#include <memory>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class NullModel final : public tx::Model {
 public:
  static tx::Info info() {
    return {"null_model", "1.0.0",
            "No model: update() keeps nothing and every query is unknown (sample() has no "
            "prediction, distribution() no outcomes), in O(1). For model-free agents: "
            "q_learning learns from the real experiences it observes and plans nothing on this "
            "model (its dyna_updates must be 0 with it). No parameters.",
            {}};
  }
  explicit NullModel(const tx::Context&) {}
  std::unique_ptr<tx::Model> clone() const override { return std::make_unique<NullModel>(*this); }
  void update(const std::vector<tx::Experience>&) override {}
  bool sample(const double*, const uint32_t*, uint32_t, uint32_t, tx::Rng&, double*, double&,
              bool&) const override {
    return false;
  }
  bool distribution(const double*, const uint32_t*, uint32_t, uint32_t, std::vector<double>& out) const override {
    out.clear();
    return true;  // offered: no outcomes, i.e. unknown
  }
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(NullModel)
