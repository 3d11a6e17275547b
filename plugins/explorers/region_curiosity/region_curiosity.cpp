// The book's two intrinsic-reward comparisons for TEXPLORE-VANIR (Sec.
// 6.2.2, Figs. 6.8-6.9), after R-IAC (Baranes and Oudeyer 2009): the state
// space is split into random regions at the start, each region keeps the
// curve of the model's errors on the real experiences in it (told by the
// host before the model learns each one, abi.h's
// TX_EXPLORER_EXT_PREDICTION_ERROR), and every simulated step the planner
// takes from a state earns its region's
//   Competence Progress: |mean error of the older window - of the newest|,
//   Prediction Error:    mean error of the newest window,
// times `scale`, with the task reward added or in its place. The action is
// greedy on the values so planned.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "error_curve.hpp"
#include "random_regions.hpp"
#include "texplore/sdk.hpp"

namespace {

using region_curiosity::ErrorCurve;
using region_curiosity::RandomRegions;

class RegionCuriosity final : public tx::Explorer {
 public:
  explicit RegionCuriosity(const tx::Context& ctx)
      : progress_(ctx.params().get_string("reward") == "competence_progress"),
        scale_(ctx.params().get_real("scale")),
        task_(ctx.params().get_string("task_reward") == "add"),
        regions_(make_regions(ctx)) {
    if (!task_ && scale_ == 0)
      ctx.params().fail("task_reward",
                        "'replace' with scale 0 leaves nothing to plan on (every reward would be 0); give a "
                        "scale or keep the task reward (add)");
    const uint32_t window = ctx.params().get<uint32_t>("window");
    curves_.assign(regions_.size(), ErrorCurve(window));
    values_ = std::make_unique<std::atomic<double>[]>(regions_.size());
    for (uint32_t r = 0; r < regions_.size(); ++r) values_[r].store(value_of(curves_[r]));
  }

  // A copy has its own curves, as they are now.
  RegionCuriosity(const RegionCuriosity& o)
      : progress_(o.progress_), scale_(o.scale_), task_(o.task_), regions_(o.regions_), curves_(o.curves_) {
    values_ = std::make_unique<std::atomic<double>[]>(regions_.size());
    for (uint32_t r = 0; r < regions_.size(); ++r) values_[r].store(o.values_[r].load());
  }

  static tx::Info info() {
    return {"region_curiosity", "1.0.0",
            "The Competence Progress and Prediction Error comparisons of book Sec. 6.2.2 (Figs. 6.8-6.9), "
            "after R-IAC (Baranes and Oudeyer 2009): the state space is cut into `regions` random regions "
            "at the start (a random region is cut along a random feature it spans at a uniform point, "
            "until there are `regions`; integer features between whole values), each region keeps the "
            "curve of the model's errors 1 - P_model(s' | s, a) on the real experiences whose state lies "
            "in it, measured before the model learns each (the host's "
            "org.texplore.explorer.prediction_error; a model offering neither next-state probabilities "
            "nor its distribution is refused at check time), and every simulated step the planner takes "
            "from a state earns scale times its region's value: competence_progress = |mean error of the "
            "window before the newest - mean of the newest `window`| (R-IAC's slope, in absolute value), "
            "prediction_error = mean error of the newest `window`. A curve starts with two windows of "
            "error 1 (a model that knows nothing there) [CHOICE: not given]. The task reward is added "
            "(task_reward: add) or replaced (replace, the book's phase without external reward); the "
            "action is argmax_a Q(s, a), random ties. Presets: experiments/presets/competence_progress.yaml "
            "and prediction_error.yaml. The book gives neither the region count nor the window.",
            {tx::param::string("reward", "competence_progress",
                               "What a region earns: competence_progress (the change of its mean error "
                               "between the last two windows) or prediction_error (its mean error over the "
                               "last window).")
                 .one_of("competence_progress|prediction_error"),
             tx::param::uint32("regions", "16",
                                "How many random regions the state space is cut into (fewer when the "
                                "features cannot be cut that often). Not given in the book [CHOICE].")
                 .range(1, 1000000),
             tx::param::uint32("window", "10",
                                "Errors per window of a region's curve. Not given in the book [CHOICE].")
                 .range(1, 1000000),
             tx::param::real("scale", "1", "Multiplies a region's value into the planning reward.")
                 .range(-1e9, 1e9),
             tx::param::string("task_reward", "add",
                               "add: plan on the task reward plus the region's value; replace: on the "
                               "region's value alone.")
                 .one_of("add|replace")}};
  }

  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    return tx::argmax_random_tie(values, n, rng);
  }

  tx::PlanningReward planning_reward(const tx::PlanningStep& step) const override {
    return {task_ ? 1.0 : 0.0, scale_ * values_[regions_.of(step.state)].load(std::memory_order_relaxed)};
  }

  void observe_prediction_error(const tx::Experience& e, double error) override {
    const uint32_t r = regions_.of(e.state.data());
    curves_[r].add(error);
    values_[r].store(value_of(curves_[r]), std::memory_order_relaxed);
  }

 private:
  static RandomRegions make_regions(const tx::Context& ctx) {
    tx::Rng rng(ctx.seed(), 0x726567696f6eULL);
    try {
      return RandomRegions(ctx.env().features, ctx.params().get<uint32_t>("regions"), rng);
    } catch (const tx::InvalidArgument& e) {
      ctx.params().fail("regions", e.what());
    }
  }
  double value_of(const ErrorCurve& c) const { return progress_ ? c.progress() : c.recent(); }

  bool progress_;
  double scale_;
  bool task_;
  RandomRegions regions_;
  std::vector<ErrorCurve> curves_;                 // [act] only
  std::unique_ptr<std::atomic<double>[]> values_;  // written [act], read by planners
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(RegionCuriosity)
