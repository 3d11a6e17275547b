#include "model_accuracy.hpp"

#include "model_probability.hpp"

#include <algorithm>
#include <cmath>

#include "texplore/sdk/rng.hpp"

namespace texplore::detail {

ModelAccuracy::ModelAccuracy(const Config& config, uint32_t trial, const tx::EnvRef& env, const tx::ModelRef& model,
                             uint32_t num_features)
    : every_(config.experiment.accuracy_every), n_(num_features) {
  if (!every_) return;
  use_probability_ = model.probability() != nullptr;  // else distribution(): compose() checked one exists
  // The same state-actions for every run of a sweep: the stream depends on
  // the experiment's seed and the trial index only.
  tx::Rng rng(config.experiment.seed ^ 0x6d6f64656c616363ull, 1000003ull * trial + 68);
  const uint32_t actions = static_cast<uint32_t>(env.spec().num_actions());
  const size_t width = n_ + 3;
  std::vector<double> outcomes;
  samples_.resize(config.experiment.accuracy_samples);
  for (Sample& s : samples_) {
    s.state.assign(n_, 0.0);
    s.action = rng.index(actions);
    uint32_t count = 0;
    env.sample_transitions(rng, s.action, n_, s.state.data(), outcomes, count);
    for (uint32_t k = 0; k < count; ++k) {
      const double* o = &outcomes[k * width];
      size_t j = 0;
      while (j < s.next.size() && !same_state(s.next[j].data(), o + 3, n_)) ++j;
      if (j == s.next.size()) {
        s.next.emplace_back(o + 3, o + 3 + n_);
        s.p.push_back(0.0);
      }
      s.p[j] += o[0];
    }
  }
}

double ModelAccuracy::distance(const tx::ModelRef& model, const Sample& s, std::vector<double>& buf) const {
  double overlap = 0;
  if (use_probability_) {
    for (size_t k = 0; k < s.next.size(); ++k) {
      double q = 0;
      if (!model.next_state_probability(s.state.data(), nullptr, 0, s.action, s.next[k].data(), q)) return 1.0;
      overlap += std::min(s.p[k], q);
    }
    return std::clamp(1.0 - overlap, 0.0, 1.0);
  }
  // One distribution call for all the true outcomes.
  uint32_t count = 0;
  if (!model.distribution(s.state.data(), nullptr, 0, s.action, n_, buf, count) || count == 0) return 1.0;
  const size_t width = n_ + 3;
  for (size_t k = 0; k < s.next.size(); ++k) {
    double q = 0;
    for (uint32_t j = 0; j < count; ++j)
      if (same_state(&buf[j * width + 3], s.next[k].data(), n_)) q += buf[j * width];
    overlap += std::min(s.p[k], q);
  }
  return std::clamp(1.0 - overlap, 0.0, 1.0);
}

double ModelAccuracy::measure(const tx::ModelRef& model) const {
  std::vector<double> buf;
  double total = 0;
  for (const Sample& s : samples_) total += distance(model, s, buf);
  return samples_.empty() ? 0.0 : total / static_cast<double>(samples_.size());
}

}  // namespace texplore::detail
