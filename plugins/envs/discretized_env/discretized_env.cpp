// Wraps any environment plugin and reports its observations discretized:
// "Discrete TEXPLORE requires the domain be discretized entirely" (book
// Sec. 4.3), as for the discrete methods of Sec. 5.2.2 (50 values per
// feature on Mountain Car, 10 on Cart-Pole). The wrapped world still runs on
// its real-valued state; only what the agent sees is binned.
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class DiscretizedEnv final : public tx::Env {
 public:
  explicit DiscretizedEnv(const tx::Context& ctx)
      : inner_(ctx.create_plugin(TX_KIND_ENV, "env", tx::derive_seed(ctx.seed(), 1))),
        as_index_(ctx.params().get_string("report") == "index") {
    const tx::EnvSpec inner = tx::EnvRef(inner_).spec();
    try {
      disc_ = tx::Discretizer(inner.features, ctx.params().get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      ctx.params().fail("nbins", e.what());
    }
    spec_ = inner;
    spec_.name = "discretized(" + inner.name + ")";
    spec_.has_realtime = false;
    for (size_t i = 0; i < spec_.features.size(); ++i) {
      tx::Feature& f = spec_.features[i];
      if (as_index_) {
        f.min = 0;
        f.max = disc_.cells(i) - 1;
        f.is_integer = true;
      } else {
        f.min = disc_.value(i, 0);
        f.max = disc_.value(i, disc_.cells(i) - 1);
      }
    }
    raw_.resize(inner.features.size());
  }

  static tx::Info info() {
    return {"discretized_env", "1.0.0",
            "Any environment plugin with its observations discretized, for the discrete methods "
            "of the book (Discrete TEXPLORE, tabular R-MAX and Q-learning on continuous domains, "
            "Sec. 4.3 and 5.2.2). Each feature is cut into nbins equal bins over the wrapped "
            "env's reported [min, max] (integer features with few values keep their values); "
            "the agent sees the bin index (report: index, integer features 0..nbins-1) or the "
            "bin centre (report: center). Dynamics, rewards, termination and the episode cap are "
            "the wrapped env's; seed experiences are discretized the same way. No real-time mode.",
            {tx::param::node("env", nullptr,
                             "The wrapped environment: a plugin name or {name: ..., params: {...}}."),
             tx::param::int_list("nbins", "[50]",
                                 "Bins per feature: one value for all features or one per feature "
                                 "(book: 50 for Mountain Car, 10 for Cart-Pole).")
                 .at_least(0),
             tx::param::string("report", "index", "What the agent sees: the bin index or its centre.")
                 .one_of("index|center")}};
  }

  tx::EnvSpec spec() const override { return spec_; }

  void reset(uint64_t seed, double* observation) override {
    tx::EnvRef(inner_).reset(seed, raw_.data());
    map(raw_.data(), observation);
  }
  tx::StepResult step(uint32_t action, double* observation) override {
    const tx::StepResult r = tx::EnvRef(inner_).step(action, raw_.data());
    map(raw_.data(), observation);
    return r;
  }
  std::vector<tx::Experience> seed_experiences() override {
    auto seeds = tx::EnvRef(inner_).seed_experiences(static_cast<uint32_t>(raw_.size()));
    for (auto& e : seeds) {
      map(e.state.data(), e.state.data());
      map(e.next_state.data(), e.next_state.data());
    }
    return seeds;
  }

 private:
  void map(const double* in, double* out) const {
    for (size_t i = 0; i < raw_.size(); ++i) {
      const uint32_t c = disc_.cell(i, in[i]);
      out[i] = as_index_ ? c : disc_.value(i, c);
    }
  }

  tx::Object inner_;  // copied deeply with this env
  bool as_index_;
  tx::Discretizer disc_;
  tx::EnvSpec spec_;
  std::vector<double> raw_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(DiscretizedEnv)
